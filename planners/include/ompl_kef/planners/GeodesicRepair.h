/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_GEODESIC_REPAIR_H
#define OMPL_KEF_PLANNERS_GEODESIC_REPAIR_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_kef/field/GeodesicPath.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/RobotModel.h>

#include <memory>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief What followGeodesics() found: the path it selected (from the start; null only without a
            candidate), whether it reaches the goal (exact) and whether that took RRT-Connect bridges (repaired). */
        struct FollowedGeodesic
        {
            std::shared_ptr<ompl::geometric::PathGeometric> path;
            bool exact{false};
            bool repaired{false};
        };

        /** \brief Walks each of \p candidates (geodesics from the joints of \p start towards \p goal, e.g. a field's
            flows) segment by segment with the motion validator of \p si and keeps the shortest (metric length of
            \p robot) that reaches the goal with only valid motions. When none does and \p repair is set, each
            blocked stretch of a candidate that reached the goal is bridged by RRT-Connect from the last valid state
            before it to the first valid point of the candidate after it (at most \p repairTime seconds a bridge,
            then as long again to simplify it; at most 8 bridges a candidate), and the shortest repaired candidate
            that reaches the goal is kept. Without an exact path, the first candidate's valid prefix is returned
            (exact false). \p ptc ends bridging early. The state space's states must be joint vectors
            (base::stateVector()). This is the KEF planner's solution (planners::KEF). */
        FollowedGeodesic followGeodesics(const ompl::base::SpaceInformationPtr &si, const robots::RobotModel &robot,
                                         const ompl::base::State *start, const ompl::base::GoalState &goal,
                                         const std::vector<field::GeodesicPath> &candidates,
                                         const ompl::base::PlannerTerminationCondition &ptc, bool repair,
                                         double repairTime);

        /** \brief The candidates the KEF planner follows for a pairwise field: the gradient flow of
            U(q, \p target) from \p start and, with \p twoWay, the flow of U(q, \p start) from \p target, reversed,
            when it reached \p start (neural::twoWayGradientFlow()).
            \throws ompl_kef::util::Exception from the flow (e.g. a wrong dimension). */
        std::vector<field::GeodesicPath> pairwiseFlowCandidates(const field::PairwiseEnergyField &field,
                                                                const robots::RobotModel &robot,
                                                                const Eigen::VectorXd &start,
                                                                const Eigen::VectorXd &target, bool twoWay);
    }  // namespace planners
}  // namespace ompl_kef

#endif
