/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace base
    {
        JointPathLengthObjective::JointPathLengthObjective(const ompl::base::SpaceInformationPtr &si, bool useHeuristic)
            : ompl::base::OptimizationObjective(si),
              space_(si ? dynamic_cast<const RiemannianStateSpace *>(si->getStateSpace().get()) : nullptr),
              useHeuristic_(useHeuristic)
        {
            if (space_ == nullptr)
            {
                throw util::Exception("JointPathLengthObjective",
                                      "the space information's state space is not a RiemannianStateSpace");
            }
            description_ = "Joint-space path length";
            if (useHeuristic_)
            {
                // To a goal state, or the nearest of a set of goal states (as KineticEnergyObjective); zero for
                // other goals.
                setCostToGoHeuristic([this](const ompl::base::State *state, const ompl::base::Goal *goal)
                                     { return costToNearestGoalState(*this, state, goal); });
            }
        }

        ompl::base::Cost JointPathLengthObjective::stateCost(const ompl::base::State * /*s*/) const
        {
            return identityCost();
        }

        ompl::base::Cost JointPathLengthObjective::motionCost(const ompl::base::State *s1,
                                                              const ompl::base::State *s2) const
        {
            return ompl::base::Cost(space_->euclideanDistance(s1, s2));
        }

        ompl::base::Cost JointPathLengthObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                       const ompl::base::State *s2) const
        {
            return useHeuristic_ ? motionCost(s1, s2) : identityCost();
        }
    }  // namespace base
}  // namespace ompl_kef
