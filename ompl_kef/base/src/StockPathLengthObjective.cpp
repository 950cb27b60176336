/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StockPathLengthObjective.h>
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
            /** The RealVectorStateSpace of \p si, refused (naming \p owner) when it is none or wraps a joint. */
            const ompl::base::RealVectorStateSpace *stockJointSpace(const ompl::base::SpaceInformationPtr &si,
                                                                    const std::string &owner)
            {
                if (!si)
                {
                    throw util::Exception(owner, "null space information; expected one");
                }
                const auto *space = dynamic_cast<const ompl::base::RealVectorStateSpace *>(si->getStateSpace().get());
                if (space == nullptr)
                {
                    throw util::Exception(owner, "state space '" + si->getStateSpace()->getName() +
                                                     "' is not a RealVectorStateSpace; expected one of the joints");
                }
                if (const auto *riemannian = dynamic_cast<const RiemannianStateSpace *>(space))
                {
                    const robots::RobotModel &robot = riemannian->robot();
                    for (unsigned int i = 0; i < robot.dimension(); ++i)
                    {
                        if (robot.isContinuous(i))
                        {
                            throw util::Exception(owner, "joint '" + robot.jointNames()[i] +
                                                             "' is continuous; expected bounded joints only (a "
                                                             "RealVectorStateSpace does not wrap them)");
                        }
                    }
                }
                return space;
            }
        }  // namespace

        StockPathLengthObjective::StockPathLengthObjective(const ompl::base::SpaceInformationPtr &si)
            : ompl::base::PathLengthOptimizationObjective(si), space_(stockJointSpace(si, "StockPathLengthObjective"))
        {
            setCostToGoHeuristic([this](const ompl::base::State *state, const ompl::base::Goal *goal)
                                 { return stockCostToGo(state, goal); });
        }

        ompl::base::Cost StockPathLengthObjective::motionCost(const ompl::base::State *s1,
                                                              const ompl::base::State *s2) const
        {
            const double d = space_->ompl::base::RealVectorStateSpace::distance(s1, s2);
            return ompl::base::Cost(std::isnan(d) ? std::numeric_limits<double>::infinity() : d);
        }

        ompl::base::Cost StockPathLengthObjective::stockCostToGo(const ompl::base::State *state,
                                                                 const ompl::base::Goal *goal) const
        {
            // OMPL's goalRegionCostToGo: max(0, distanceGoal - threshold), where a GoalState's and a GoalStates'
            // distanceGoal() is si->distance() to the (nearest) goal state.
            double d = std::numeric_limits<double>::infinity();
            if (const auto *gs = dynamic_cast<const ompl::base::GoalState *>(goal))
            {
                d = motionCost(state, gs->getState()).value();
            }
            else if (const auto *gss = dynamic_cast<const ompl::base::GoalStates *>(goal))
            {
                for (std::size_t i = 0; i < gss->getStateCount(); ++i)
                {
                    d = std::min(d, motionCost(state, gss->getState(i)).value());
                }
            }
            else
            {
                return ompl::base::goalRegionCostToGo(state, goal);
            }
            const double threshold = goal->as<ompl::base::GoalRegion>()->getThreshold();
            return ompl::base::Cost(std::max(d - threshold, 0.0));
        }
    }  // namespace base
}  // namespace ompl_kef
