/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>

namespace ompl_kef
{
    namespace base
    {
        JointPathLengthObjective::JointPathLengthObjective(const ompl::base::SpaceInformationPtr &si, bool useHeuristic)
            : JointPathLengthObjective(si, riemannianSpaceRobot(si, "JointPathLengthObjective"), nullptr, useHeuristic)
        {
        }

        JointPathLengthObjective::JointPathLengthObjective(const ompl::base::SpaceInformationPtr &si,
                                                           robots::RobotModelConstPtr robot, JointStateMapPtr map,
                                                           bool useHeuristic)
            : ompl::base::OptimizationObjective(si),
              joints_(si, std::move(robot), std::move(map), "JointPathLengthObjective"),
              useHeuristic_(useHeuristic)
        {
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
            return ompl::base::Cost(joints_.jointDistance(s1, s2));
        }

        ompl::base::Cost JointPathLengthObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                       const ompl::base::State *s2) const
        {
            return useHeuristic_ ? motionCost(s1, s2) : identityCost();
        }

        ompl::base::InformedSamplerPtr JointPathLengthObjective::allocInformedStateSampler(
            const ompl::base::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls) const
        {
            return std::make_shared<ompl::base::RejectionInfSampler>(probDefn,
                                                                     std::min(maxNumberCalls, MAX_INFORMED_DRAWS));
        }
    }  // namespace base
}  // namespace ompl_kef
