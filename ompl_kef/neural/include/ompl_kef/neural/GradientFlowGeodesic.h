/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_GRADIENT_FLOW_GEODESIC_H
#define OMPL_KEF_NEURAL_GRADIENT_FLOW_GEODESIC_H

#include <ompl_kef/field/GeodesicPath.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/MetricLength.h>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief Step control of gradientFlowGeodesic(). */
        struct GradientFlowOptions
        {
            /** \brief Largest step, in metric length. */
            double maxStep{0.02};
            /** \brief Smallest step before the flow gives up. */
            double minStep{1e-7};
            /** \brief Stop when U(q, goal) or the joint-space distance to the goal falls below this. */
            double tolerance{1e-3};
            /** \brief Most steps (of each flow when fromBothEnds). */
            unsigned int maxSteps{20000};
            /** \brief Also follow the flow of U(q, start) from the goal back to the start, and return the shorter
                of the two paths in metric length (reversed when it is the goal's). U is symmetric, so both are
                backtrackings of the same field; where the field errs, the two err differently, and the shorter
                one is nearer the geodesic. Costs a second flow and the two metric lengths. */
            bool fromBothEnds{false};
        };

        /** \brief A geodesic from gradient flow, and how it ended. */
        struct GradientFlowResult
        {
            /** \brief start, the flow's points, and goal when reached. */
            robots::JointPath path;
            /** \brief Whether the flow came within the tolerance of the goal. */
            bool reached{false};
            /** \brief Accepted steps (of the flow returned). */
            unsigned int steps{0};
            /** \brief Whether the path is the flow from the goal, reversed (GradientFlowOptions::fromBothEnds). */
            bool fromGoal{false};
        };

        /** \brief The geodesic by gradient flow (Sec. III-A/B of the KEF paper, Fig. 3 and 4): from \p start
            follow V = -M^-1(q) grad_q U(q, goal), normalised to unit metric speed (Eq. (4)), with a step h
            (metric length) that is halved until U decreases by at least a quarter of its first-order decrease
            h |grad U|_{M^-1} (Armijo), and doubled (up to maxStep, and
            never beyond U) after a success; stops within the tolerance of \p goal and appends it.
            At a joint limit that the flow would leave, that joint is held and the others follow -M_FF^-1 grad_F U
            (the metric's projection onto the joint box), so the flow slides along the limit instead of stalling
            there; steps are clamped into the robot's bounds. Never throws on numerical failure: a flow that
            stalls returns reached = false with the path so far.
            With options.fromBothEnds the flow from \p goal to \p start runs too and the result is the shorter
            path (robots::pathMetricLength()) of those that reached their end, always ordered from \p start to
            \p goal; when neither reached, the flow from \p start.
            \throws ompl_kef::util::Exception when the dimensions of \p field, \p robot, \p start and \p goal differ. */
        GradientFlowResult gradientFlowGeodesic(const field::PairwiseEnergyField &field,
                                                const robots::RobotModel &robot, robots::RobotData &data,
                                                const Eigen::Ref<const Eigen::VectorXd> &start,
                                                const Eigen::Ref<const Eigen::VectorXd> &goal,
                                                const GradientFlowOptions &options = {});

        /** \brief Both flows of a two-way gradient flow: the flow from the start and the flow from the goal. */
        struct TwoWayGradientFlow
        {
            /** \brief The flow of U(q, goal) from the start. */
            GradientFlowResult fromStart;
            /** \brief The flow of U(q, start) from the goal, reversed (fromGoal is true): it ends at the goal, and
                begins at the start when it reached it. */
            GradientFlowResult fromGoal;
        };

        /** \brief The two flows that gradientFlowGeodesic() with GradientFlowOptions::fromBothEnds chooses from, for
            callers that choose by something else too (the KEF planner keeps the shorter one whose motions are
            valid). options.fromBothEnds is ignored. \throws as gradientFlowGeodesic(). */
        TwoWayGradientFlow twoWayGradientFlow(const field::PairwiseEnergyField &field, const robots::RobotModel &robot,
                                              robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                              const Eigen::Ref<const Eigen::VectorXd> &goal,
                                              const GradientFlowOptions &options = {});

        /** \brief A gradient flow as the common GeodesicPath of both flow integrators (Geodesic's backtracking
            gives the same type, backtrackGeodesic()): steps become acceptedSteps, fromGoal becomes reversed;
            startValue is not computed (NaN). */
        field::GeodesicPath toGeodesicPath(GradientFlowResult result);
    }  // namespace neural
}  // namespace ompl_kef

#endif
