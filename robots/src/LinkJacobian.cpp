/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/KinematicTreeAlgorithms.h>
#include <ompl_kef/robots/LinkJacobian.h>
#include <ompl_kef/robots/PoseError.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            void checkJacobianArguments(const RobotModel &model, const RobotData &data, int link,
                                        const Eigen::Ref<const Eigen::VectorXd> &q)
            {
                model.checkData(data);
                const std::size_t links = model.linkNames().size();
                if (link < 0 || static_cast<std::size_t>(link) >= links)
                {
                    throw util::Exception("robot '" + model.name() + "'",
                                          "Jacobian of link index " + std::to_string(link) +
                                              " out of range; expected 0 to " + std::to_string(long(links) - 1));
                }
                if (q.size() != static_cast<Eigen::Index>(model.dimension()) || !q.allFinite())
                {
                    throw util::Exception("robot '" + model.name() + "'",
                                          "Jacobian at a configuration of " + std::to_string(q.size()) +
                                              " entries (finite expected) for " + std::to_string(model.dimension()) +
                                              " joints");
                }
            }

            /** Central differences of the frame of \p link (a model without an analytic Jacobian). */
            void differenceJacobian(const RobotModel &model, RobotData &data, int link,
                                    const Eigen::Ref<const Eigen::VectorXd> &q, LinkJacobian &J)
            {
                const auto l = static_cast<std::size_t>(link);
                Eigen::VectorXd qh = q;
                for (Eigen::Index k = 0; k < q.size(); ++k)
                {
                    qh[k] = q[k] + JACOBIAN_DIFFERENCE_STEP;
                    const Eigen::Isometry3d plus = computeLinkFrames(model, data, qh)[l];
                    qh[k] = q[k] - JACOBIAN_DIFFERENCE_STEP;
                    const Eigen::Isometry3d minus = computeLinkFrames(model, data, qh)[l];
                    qh[k] = q[k];
                    J.col(k).head<3>() = (plus.translation() - minus.translation()) / (2.0 * JACOBIAN_DIFFERENCE_STEP);
                    J.col(k).tail<3>() =
                        rotationVector(plus.linear() * minus.linear().transpose()) / (2.0 * JACOBIAN_DIFFERENCE_STEP);
                }
                computeLinkFrames(model, data, q);
            }
        }  // namespace

        void computeGeometricJacobian(const RobotModel &model, RobotData &data, int link,
                                      const Eigen::Ref<const Eigen::VectorXd> &q, LinkJacobian &J)
        {
            checkJacobianArguments(model, data, link, q);
            J.resize(6, model.dimension());
            const auto *tree = dynamic_cast<const KinematicTree *>(&model);
            auto *treeData = dynamic_cast<KinematicTreeData *>(&data);
            if (tree != nullptr && treeData != nullptr)
            {
                computeLinkFrames(model, data, q);
                computeForwardKinematics(*tree, *treeData, q);
                computeLinkJacobian(*tree, *treeData, link, J);
                return;
            }
            differenceJacobian(model, data, link, q, J);
        }
    }  // namespace robots
}  // namespace ompl_kef
