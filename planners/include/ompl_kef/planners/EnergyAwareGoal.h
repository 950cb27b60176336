/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_ENERGY_AWARE_GOAL_H
#define OMPL_KEF_PLANNERS_ENERGY_AWARE_GOAL_H

#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/PoseError.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Settings of chooseEnergyAwareGoal(). */
        struct EnergyAwareGoalOptions
        {
            /** \brief How many IK solutions of the target a caller should gather as candidates (>= 1); the
                function itself flows every candidate it is given. */
            std::size_t candidates{8};
            /** \brief A configuration satisfies the pose when its position error is at most this (m), > 0. */
            double positionTolerance{1e-4};
            /** \brief ... and its orientation error (robots::computePoseError(), with the free axis) at most this
                (rad), > 0. */
            double orientationTolerance{1e-3};
            /** \brief Most accepted steps of the flow from one candidate. */
            unsigned int maxFlowSteps{60};
            /** \brief Joint-space length of the first trial step of the flow (rad or m), > 0; after an accepted
                step the next trial is twice as long (at most maxStep), after a rejected one half as long. */
            double initialStep{0.2};
            /** \brief Longest trial step (rad or m), >= initialStep. */
            double maxStep{0.5};
            /** \brief The flow from a candidate ends when the trial step is shorter than this (rad or m), > 0. */
            double minStep{2e-3};
            /** \brief ... or when an accepted step lowered the objective by less than this fraction of it, >= 0. */
            double relativeDecrease{1e-4};
            /** \brief Levenberg-Marquardt iterations of the correction back onto the pose after each step, >= 1. */
            unsigned int correctionIterations{20};
            /** \brief Flowed candidates, best objective first, whose discrete geodesic from the start is computed
                (>= 1); the least geodesic length wins. */
            std::size_t geodesicChecks{3};
            /** \brief Also compute the geodesic to the unflowed candidate of least objective, so that the goal
                chosen is never farther (by the discrete geodesic) than that IK solution. */
            bool checkBestUnflowed{true};
            /** \brief Most accepted steps of the last stage: the goal chosen moved along the pose's self-motion
                downhill in the length of its discrete geodesic from the start (0: no such stage). */
            unsigned int geodesicRefinementSteps{10};
            /** \brief Also flow one candidate of its own: the configuration reached from the start by steps of least
                kinetic energy towards the pose (robots::minimumEnergyJointVelocity() of the error twist), corrected
                onto it; it competes like the others (EnergyAwareGoal::fromStartSeed). */
            bool seedFromStart{true};
            /** \brief Options of the discrete geodesics (robots::minimizeDiscreteGeodesic(), collisions ignored). */
            robots::DiscreteGeodesicOptions geodesic{};
        };

        /** \brief What chooseEnergyAwareGoal() chose. */
        struct EnergyAwareGoal
        {
            /** \brief The goal configuration: within the tolerances of the target pose, inside the joint bounds,
                accepted by the validity function. */
            Eigen::VectorXd goal;
            /** \brief Index, in the candidates given, of the candidate the goal was flowed from (or is); the number
                of candidates given when the goal comes from the start seed (fromStartSeed). */
            std::size_t candidateIndex{0};
            /** \brief Whether the goal was flowed from the start seed (EnergyAwareGoalOptions::seedFromStart), not
                from a candidate given. */
            bool fromStartSeed{false};
            /** \brief The start seed corrected onto the pose (before its flow); empty without one (option off, or
                a singularity on its way). Unusable seeds are dropped like unusable candidates. */
            Eigen::VectorXd startSeed;
            /** \brief The geodesic length to the flowed start seed, +infinity where not computed. */
            double startSeedGeodesicLength{std::numeric_limits<double>::infinity()};
            /** \brief The objective at the goal: U(goal, start) of the field, or with no field the metric length of
                the straight segment start -> goal (robots::segmentMetricLength()). */
            double fieldValue{0.0};
            /** \brief Metric length of the discrete geodesic from the start to the goal (collisions ignored). */
            double geodesicLength{0.0};
            /** \brief One entry per candidate given: the geodesic length from the start to its flowed
                configuration, +infinity where it was not computed (not among the geodesicChecks best, or the
                candidate was unusable: off the pose after a correction, outside the bounds or invalid). */
            std::vector<double> candidateGeodesicLengths;
            /** \brief One entry per candidate: the objective at the candidate (after the correction onto the pose),
                +infinity for an unusable one. */
            std::vector<double> candidateInitialValues;
            /** \brief One entry per candidate: the objective at the end of its flow, +infinity for an unusable one. */
            std::vector<double> candidateFlowedValues;
            /** \brief Whether the goal is a flowed configuration (false: the unflowed candidate won). */
            bool flowed{true};
            /** \brief Whether the last stage (EnergyAwareGoalOptions::geodesicRefinementSteps) moved the goal. */
            bool geodesicRefined{false};
            /** \brief Position error (m) and orientation error (rad) of the goal. */
            robots::PoseError poseError{};
            /** \brief Accepted flow steps over all candidates. */
            unsigned int flowSteps{0};
            /** \brief Seconds spent (wall clock). */
            double time{0.0};
        };

        /** \brief Energy-aware inverse kinematics (Sec. IV of the KEF paper): among the configurations that put
            link \p link at \p target, the one nearest to \p start in kinetic energy. Minimises the objective
            f(q) = U(q, start) of \p field (gradient with respect to q, the first argument) subject to
            pose(q) = target, from each candidate: a projected gradient flow, each step along
            -(I - A^+ A) grad f with A the task Jacobian (the position rows and the angular rows of the geometric
            Jacobian, the latter made perpendicular to the free axis R a when there is one) and the rows of the
            joints held at a bound the descent would leave, then corrected back onto the pose by Levenberg-Marquardt
            (robots::solveInverseKinematics() from the stepped configuration, no restarts), inside the bounds;
            a step is accepted when the corrected configuration is valid and lowers f (Armijo). With \p field
            null, f(q) is the metric length of the straight segment start -> q instead (its gradient by
            Gauss-Legendre quadrature of the derivative of the length integrand). With seedFromStart, one more
            candidate is the configuration that steps of least kinetic energy from the start reach on the pose.
            Then the discrete geodesic (collisions ignored) from \p start to the best geodesicChecks flowed
            candidates (and the best unflowed one, see EnergyAwareGoalOptions::checkBestUnflowed) decides. Last,
            the goal chosen is moved along the self-motion downhill in the length of its discrete geodesic (the end
            point's energy gradient projected as above, the path relaxed again after each step), and the moved goal
            is kept when the discrete geodesic to it from the straight line is shorter. Deterministic; thread-safe
            for a const robot and field (one RobotData is made per call).
            \param[in] validity whether a configuration is allowed (collision-free); empty: all are
            \throws ompl_kef::util::Exception naming the problem for: no candidates; a start or candidate of the
            wrong size or not finite; a start outside the bounds; a link index out of range; a target that
            robots::makeLinkPose() refuses; a field of another dimension; options out of range; no candidate
            usable (none on the pose after a correction, inside the bounds and valid). */
        EnergyAwareGoal chooseEnergyAwareGoal(const robots::RobotModel &robot, int link, const robots::LinkPose &target,
                                              robots::FreeAxis freeAxis, const Eigen::VectorXd &start,
                                              const std::vector<Eigen::VectorXd> &candidates,
                                              const field::PairwiseEnergyField *field,
                                              const std::function<bool(const Eigen::VectorXd &)> &validity,
                                              const EnergyAwareGoalOptions &options);
    }  // namespace planners
}  // namespace ompl_kef

#endif
