/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_KINETIC_ENERGY_OBJECTIVE_H
#define OMPL_KEF_BASE_KINETIC_ENERGY_OBJECTIVE_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/JointSpaceView.h>
#include <ompl_kef/base/RiemannianStateSpace.h>

#include <string>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(KineticEnergyObjective);

        /** \brief Which estimate of the remaining cost the kinetic-energy objective gives the planners. */
        enum class HeuristicMode
        {
            /** \brief No heuristic: motionCostHeuristic() is 0 and no cost-to-go is set (OMPL's default). */
            NONE,
            /** \brief sqrt(lambda_min) |dq|, a lower bound of the metric length wherever the metric bounds'
                estimate of lambda_min holds (MetricBounds: a sampled search with a 2% margin), and so keeps the
                planners' optimality guarantees there. */
            ADMISSIBLE,
            /** \brief max(admissible bound, FieldHeuristic estimate): near-exact, obstacle-aware. */
            FIELD
        };

        /** \brief "none", "admissible" or "field". */
        std::string toString(HeuristicMode mode);

        /** \brief Parses "none", "admissible" or "field". \throws ompl_kef::util::Exception naming \p text. */
        HeuristicMode parseHeuristicMode(const std::string &text);

        /** \brief The cost-to-go of \p state to \p goal that ompl_kef's objectives set: \p objective's
            motionCostHeuristic(state, g) minimised over the goal's states (a GoalState's, a GoalStates' states,
            so also those that a GoalLazySamples such as PoseGoal holds at the call; identity while it holds none);
            identity for other goals (a region: nothing better is known). */
        ompl::base::Cost costToNearestGoalState(const ompl::base::OptimizationObjective &objective,
                                                const ompl::base::State *state, const ompl::base::Goal *goal);

        /** \brief The kinetic-energy objective: the cost of a path is its metric length on the manifold of the
            mass matrix M(q), the integral of sqrt(dq^T M(q) dq) (Eq. (1) of the KEF paper); its minimisers are the
            minimal-kinetic-energy paths (Eq. (2)). Modelled on OMPL's PathLengthOptimizationObjective.

            - motionCost(): the metric length of the straight segment, by the one quadrature of ompl_kef
              (robots::segmentMetricLength, relative tolerance 1e-4, one RobotData per thread, allocation-free).
            - stateCost(): identity.
            - motionCostHeuristic() and the cost-to-go (set with setCostToGoHeuristic()) follow the
              HeuristicMode. They are always the same function, so that every OMPL planner sees the same
              heuristic: BIT*, ABIT*, AIT* and FMT* read motionCostHeuristic(state, goal); RRT*, InformedRRT* and
              the informed samplers read costToGo().
            - allocInformedStateSampler(): KineticEnergyInformedSampler (direct prolate-hyperspheroid sampling).

            On any state space: given the robot (and, for a space that is not a RealVectorStateSpace of the robot's
            joints, a JointStateMap), the objective measures the joints the map reads, with metric bounds computed
            over the map's joint box; an application sets it on its own space with
            `pdef->setOptimizationObjective(std::make_shared<KineticEnergyObjective>(si, robot))`. On a
            RiemannianStateSpace of the robot (no map) it uses the space's distance and metric bounds. */
        class KineticEnergyObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief The objective on \p si, whose state space is a RiemannianStateSpace (its robot, its distance,
                its metric bounds), in mode \p mode (FIELD needs setFieldHeuristic()).
                \throws ompl_kef::util::Exception when the state space is not a RiemannianStateSpace. */
            explicit KineticEnergyObjective(const ompl::base::SpaceInformationPtr &si,
                                            HeuristicMode mode = HeuristicMode::ADMISSIBLE);

            /** \brief The objective of \p robot on any state space of \p si: its states' joints are read by
                \p map (null: defaultJointStateMap(), for a RealVectorStateSpace or RiemannianStateSpace of the
                robot's joints). The metric bounds are computed over the map's joint box with \p boundsOptions
                (about 0.1 s for 7 joints), except on a RiemannianStateSpace of \p robot with no map, where they
                are the space's. \throws ompl_kef::util::Exception on a null robot, a space that needs a map and
                got none, a map of another dimension, or from computeMetricBounds(). */
            KineticEnergyObjective(const ompl::base::SpaceInformationPtr &si, robots::RobotModelConstPtr robot,
                                   JointStateMapPtr map = nullptr, HeuristicMode mode = HeuristicMode::ADMISSIBLE,
                                   const MetricBoundsOptions &boundsOptions = {});

            /** \brief Identity: a path's cost is its metric length only. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;

            /** \brief The metric length of the straight segment from \p s1 to \p s2 (+infinity for non-finite
                states). Never throws or allocates. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief The heuristic of the current mode: 0 (NONE), sqrt(lambda_min) |dq| (ADMISSIBLE), or the
                larger of that and the field estimate (FIELD). */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;

            /** \brief A KineticEnergyInformedSampler. */
            ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                     unsigned int maxNumberCalls) const override;

            /** \brief Switches the heuristic mode (and the cost-to-go with it).
                \throws ompl_kef::util::Exception for FIELD without a field heuristic. */
            void setHeuristicMode(HeuristicMode mode);

            /** \brief The heuristic mode. */
            HeuristicMode heuristicMode() const { return mode_; }

            /** \brief Sets the field heuristic (its dimension must match) and switches to FIELD mode.
                \throws ompl_kef::util::Exception on a null heuristic or a dimension mismatch. */
            void setFieldHeuristic(FieldHeuristicPtr heuristic);

            /** \brief The field heuristic, if any. */
            const FieldHeuristicPtr &fieldHeuristic() const { return field_; }

            /** \brief sqrt(lambda_min) |dq| with lambda_min the metric bounds' eigenvalue lower bound: a lower bound
                of the metric length of any path from \p s1 to \p s2 inside the joint box. */
            double admissibleBound(const ompl::base::State *s1, const ompl::base::State *s2) const;

            /** \brief sqrt(lambda_min) of metricBounds(). */
            double sqrtLambdaMin() const;

            /** \brief The metric bounds: the RiemannianStateSpace's (they follow its setBounds()), else those
                computed at construction over the map's joint box. */
            const MetricBounds &metricBounds() const;

            /** \brief The robot's joints in the states, as the objective measures them. */
            const JointSpaceView &joints() const { return joints_; }

            /** \brief The RiemannianStateSpace. \throws ompl_kef::util::Exception when the objective measures
                through a JointStateMap instead (joints().riemannianSpace() is then null). */
            const RiemannianStateSpace &space() const;

        private:
            JointSpaceView joints_;
            MetricBounds ownBounds_;  // when joints_ measures through a map
            double ownSqrtLambdaMin_{0.0};
            HeuristicMode mode_{HeuristicMode::ADMISSIBLE};
            FieldHeuristicPtr field_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
