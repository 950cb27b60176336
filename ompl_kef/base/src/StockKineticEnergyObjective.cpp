/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/JointSpaceView.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StockKineticEnergyObjective.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            const char *const STOCK_ENERGY_OWNER = "StockKineticEnergyObjective";

            /** \p robot, checked against \p si's space and \p points (see the constructor). */
            robots::RobotModelConstPtr checkedStockRobot(const ompl::base::SpaceInformationPtr &si,
                                                         robots::RobotModelConstPtr robot, unsigned int points)
            {
                if (!si)
                {
                    throw util::Exception(STOCK_ENERGY_OWNER, "null space information; expected one");
                }
                if (!robot)
                {
                    throw util::Exception(STOCK_ENERGY_OWNER, "null robot model; expected a robot");
                }
                const auto *space = dynamic_cast<const ompl::base::RealVectorStateSpace *>(si->getStateSpace().get());
                if (space == nullptr || space->getDimension() != robot->dimension())
                {
                    throw util::Exception(STOCK_ENERGY_OWNER, "state space '" + si->getStateSpace()->getName() +
                                                                  "' is not a RealVectorStateSpace of " +
                                                                  std::to_string(robot->dimension()) + " joints ('" +
                                                                  robot->name() + "'); expected one");
                }
                const bool wraps = dynamic_cast<const RiemannianStateSpace *>(space) != nullptr;
                for (unsigned int i = 0; wraps && i < robot->dimension(); ++i)
                {
                    if (robot->isContinuous(i))
                    {
                        throw util::Exception(STOCK_ENERGY_OWNER,
                                              "joint '" + robot->jointNames()[i] +
                                                  "' is continuous; expected bounded joints only (a "
                                                  "RealVectorStateSpace does not wrap them)");
                    }
                }
                if (points == 0)
                {
                    throw util::Exception(STOCK_ENERGY_OWNER, "0 quadrature points; expected at least 1");
                }
                return robot;
            }
        }  // namespace

        StockKineticEnergyObjective::StockKineticEnergyObjective(const ompl::base::SpaceInformationPtr &si,
                                                                 robots::RobotModelConstPtr robot, unsigned int points)
            : ompl::base::OptimizationObjective(si),
              pool_(checkedStockRobot(si, std::move(robot), points)),
              points_(points)
        {
            description_ = "Kinetic energy (midpoint rule, OMPL defaults)";
        }

        StockKineticEnergyObjective::StockKineticEnergyObjective(const ompl::base::SpaceInformationPtr &si,
                                                                 unsigned int points)
            : StockKineticEnergyObjective(si, riemannianSpaceRobot(si, STOCK_ENERGY_OWNER), points)
        {
        }

        ompl::base::Cost StockKineticEnergyObjective::stateCost(const ompl::base::State * /*s*/) const
        {
            return identityCost();
        }

        ompl::base::Cost StockKineticEnergyObjective::motionCost(const ompl::base::State *s1,
                                                                 const ompl::base::State *s2) const
        {
            const robots::RobotModel &robot = pool_.model();
            const unsigned int n = robot.dimension();
            const double *a = s1->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            const double *b = s2->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            RobotWorkspace &w = pool_.local();
            for (unsigned int i = 0; i < n; ++i)
            {
                w.b[i] = b[i] - a[i];
                if (!std::isfinite(a[i]) || !std::isfinite(w.b[i]))
                {
                    return infiniteCost();
                }
            }
            double sum = 0.0;
            for (unsigned int k = 0; k < points_; ++k)
            {
                const double t = (k + 0.5) / points_;
                for (unsigned int i = 0; i < n; ++i)
                {
                    w.a[i] = a[i] + t * w.b[i];
                }
                const Eigen::MatrixXd &m = robots::computeMassMatrix(robot, *w.data, w.a);
                double quadratic = 0.0;
                for (unsigned int i = 0; i < n; ++i)
                {
                    quadratic += w.b[i] * m.col(i).dot(w.b);
                }
                sum += std::sqrt(std::max(quadratic, 0.0));
            }
            return ompl::base::Cost(sum / points_);
        }
    }  // namespace base
}  // namespace ompl_kef
