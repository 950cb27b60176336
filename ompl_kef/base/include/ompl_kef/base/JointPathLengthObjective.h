/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_JOINT_PATH_LENGTH_OBJECTIVE_H
#define OMPL_KEF_BASE_JOINT_PATH_LENGTH_OBJECTIVE_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl_kef/base/JointSpaceView.h>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(JointPathLengthObjective);

        /** \brief The length-optimal baseline: the cost of a path is its Euclidean joint-space length, the sum of
            |dq| (continuous joints the short way round). This is what OMPL's PathLengthOptimizationObjective
            measures on a plain RealVectorStateSpace; on a RiemannianStateSpace that objective would measure
            si->distance(), the metric length, so ompl_kef supplies this one for `--objective length`.
            motionCostHeuristic() is |dq| (exact for a segment) and the cost-to-go is |q - goal| (the nearest goal of a
            GoalStates, a PoseGoal's samples included: costToNearestGoalState(); zero for other goals), consistent
            with each other (see KineticEnergyInformedSampler.h for why that matters to BIT*).

            On any state space, given the robot (and a JointStateMap where the space is not a RealVectorStateSpace of
            its joints), it measures the joints the map reads. allocInformedStateSampler() is OMPL's default
            (rejection over the space) with at most MAX_INFORMED_DRAWS draws per call; a KineticEnergyInformedSampler
            made by hand serves this objective too. */
        class JointPathLengthObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief The objective on \p si, whose state space is a RiemannianStateSpace (its robot and its
                wrapping of continuous joints). \throws ompl_kef::util::Exception when the state space is not a
                RiemannianStateSpace. */
            explicit JointPathLengthObjective(const ompl::base::SpaceInformationPtr &si, bool useHeuristic = true);

            /** \brief The objective on any state space of \p si, whose states' joints of \p robot are read by
                \p map (null: defaultJointStateMap()).
                \throws ompl_kef::util::Exception as JointSpaceView. */
            JointPathLengthObjective(const ompl::base::SpaceInformationPtr &si, robots::RobotModelConstPtr robot,
                                     JointStateMapPtr map = nullptr, bool useHeuristic = true);

            /** \brief Identity. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;

            /** \brief |s2 - s1| in joint space. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief |s2 - s1| when the heuristic is on, else 0. */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;

            /** \brief At most this many draws per call of the informed sampler: the heuristic is exact, so once the
                straight line is the solution the informed set has measure zero, and a planner that asks for
                unlimited draws and checks its termination condition only between calls (AIT* asks for UINT_MAX) would
                otherwise never return. */
            static constexpr unsigned int MAX_INFORMED_DRAWS = 100000;

            /** \brief OMPL's RejectionInfSampler with min(\p maxNumberCalls, MAX_INFORMED_DRAWS) draws per call. A
                call that gives up returns false with its last draw in the state, which may lie outside the informed
                set (planners that ignore the return value then get one uninformed sample). */
            ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                     unsigned int maxNumberCalls) const override;

            /** \brief Whether the heuristic is on. */
            bool usesHeuristic() const { return useHeuristic_; }

            /** \brief The robot's joints in the states, as the objective measures them. */
            const JointSpaceView &joints() const { return joints_; }

        private:
            JointSpaceView joints_;
            bool useHeuristic_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
