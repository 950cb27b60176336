/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/TaskSpaceMetric.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            /** Reciprocal condition number of J M^-1 J^T below which the pose counts as singular. */
            constexpr double TASK_SPACE_SINGULAR_RCOND = 1e-12;

            /** J (the rows of \p space), M^-1 J^T and the factorised J M^-1 J^T at q. */
            struct TaskSpaceFactors
            {
                Eigen::MatrixXd J;
                Eigen::MatrixXd MinvJt;
                Eigen::LDLT<Eigen::MatrixXd> A;
            };

            TaskSpaceFactors factorise(const RobotModel &model, RobotData &data, int link,
                                       const Eigen::Ref<const Eigen::VectorXd> &q, TaskSpace space)
            {
                LinkJacobian full;
                computeGeometricJacobian(model, data, link, q, full);
                TaskSpaceFactors f;
                f.J = full.topRows(taskSpaceDimension(space));
                const Eigen::LLT<Eigen::MatrixXd> M(computeMassMatrix(model, data, q));
                if (M.info() != Eigen::Success)
                {
                    throw util::Exception("robot '" + model.name() + "'",
                                          "task-space metric: the mass matrix is not positive definite");
                }
                f.MinvJt = M.solve(f.J.transpose());
                f.A.compute(f.J * f.MinvJt);
                if (f.A.info() != Eigen::Success || !f.A.isPositive() || !(f.A.rcond() > TASK_SPACE_SINGULAR_RCOND))
                {
                    throw util::Exception("robot '" + model.name() + "'",
                                          "task-space metric of link '" +
                                              model.linkNames()[static_cast<std::size_t>(link)] +
                                              "' at a kinematic singularity (J M^-1 J^T of rank below " +
                                              std::to_string(taskSpaceDimension(space)) + ")");
                }
                return f;
            }
        }  // namespace

        Eigen::MatrixXd computeTaskSpaceMetric(const RobotModel &model, RobotData &data, int link,
                                               const Eigen::Ref<const Eigen::VectorXd> &q, TaskSpace space)
        {
            const TaskSpaceFactors f = factorise(model, data, link, q, space);
            const int m = taskSpaceDimension(space);
            Eigen::MatrixXd lambda = f.A.solve(Eigen::MatrixXd::Identity(m, m));
            return 0.5 * (lambda + lambda.transpose());
        }

        Eigen::VectorXd minimumEnergyJointVelocity(const RobotModel &model, RobotData &data, int link,
                                                   const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &taskVelocity,
                                                   TaskSpace space)
        {
            if (taskVelocity.size() != taskSpaceDimension(space) || !taskVelocity.allFinite())
            {
                throw util::Exception("robot '" + model.name() + "'",
                                      "task-space velocity of " + std::to_string(taskVelocity.size()) +
                                          " entries; expected " + std::to_string(taskSpaceDimension(space)) +
                                          " finite entries");
            }
            const TaskSpaceFactors f = factorise(model, data, link, q, space);
            return f.MinvJt * f.A.solve(taskVelocity);
        }
    }  // namespace robots
}  // namespace ompl_kef
