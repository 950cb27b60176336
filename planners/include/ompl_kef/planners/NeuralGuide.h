/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_NEURAL_GUIDE_H
#define OMPL_KEF_PLANNERS_NEURAL_GUIDE_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotModel.h>

#include <cstddef>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Options of setNeuralGuide(). */
        struct NeuralGuideOptions
        {
            /** \brief Share of the informed sampler's candidates drawn in the guide's tube, [0, 1); 0 sets no tube.
                Measured with the radius on franka_free (BIT*, energy, neural field, 1 s, 20 queries; see
                docs/benchmarks.md, "7-D: the field steers the planner"). */
            double fraction{0.25};
            /** \brief Tube radius in the robot's metric (base::GuideTube::METRIC), >= 0: 0.05 improves the early
                cost but ends higher (6.2% median gap on franka_free against 1.7% with 0.1 and 0.2). */
            double radius{0.1};
            /** \brief Also give the guide, when it is a valid path, as the informed sampler's first samples
                (base::FieldHeuristic::setSeedStates()). */
            bool seeds{true};
            /** \brief Joint-space spacing (rad) of the seed states along the path, > 0 (0.3 rad gives about 20 seeds on
                franka_free, which BIT*'s first batch takes in; the spacings measured: docs/benchmarks.md, "7-D: the
                field steers the planner"). */
            double seedSpacing{0.3};
            /** \brief Follow the flows from both ends (the KEF planner's `two_way_flow`). */
            bool twoWay{true};
            /** \brief Bridge blocked stretches by RRT-Connect (the KEF planner's `repair`). */
            bool repair{true};
            /** \brief Seconds per bridge (the KEF planner's `repair_time`), > 0. */
            double repairTime{0.1};
        };

        /** \brief What setNeuralGuide() set. */
        struct NeuralGuideResult
        {
            /** \brief Whether a guide was set (false when the flow failed outright). */
            bool set{false};
            /** \brief Whether the guide is a valid path from the start to the goal (seeds were set only then). */
            bool valid{false};
            /** \brief Whether blocked stretches of the flow were bridged. */
            bool repaired{false};
            /** \brief The number of seed states set. */
            std::size_t seeds{0};
            /** \brief The guide path (joint configurations, start to goal). */
            robots::JointPath path;
        };

        /** \brief Sets \p heuristic's guide (base::FieldHeuristic::setGuide()) to the path the KEF planner would
            return with its pairwise field between \p start and \p goal: the shorter valid two-way gradient-flow
            geodesic, else its blocked stretches bridged by RRT-Connect (followGeodesics(), with \p si's validity
            checker and motion validator), with a tube of metric radius options.radius; when no valid path comes
            out, the flow from the start itself (it knows no obstacles; the tube's draws that fall in collision are
            the planner's to reject). With options.seeds and a valid path, the path densified to options.seedSpacing
            becomes the heuristic's seed states (its end points excluded: the planner has them); otherwise the seed
            states are cleared. \p si's states must be joint vectors of \p robot (a RiemannianStateSpace).
            \throws ompl_kef::util::Exception when \p heuristic reads no pairwise field, on a dimension mismatch, or
            on options out of range. */
        NeuralGuideResult setNeuralGuide(base::FieldHeuristic &heuristic, const ompl::base::SpaceInformationPtr &si,
                                         const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                         const Eigen::VectorXd &goal, const NeuralGuideOptions &options = {});

        /** \brief The interior points of \p path (its end points excluded) at joint-space spacing at most
            \p spacing: a vertex of \p path is kept where the arc since the last kept point reaches \p spacing or
            where a segment longer than \p spacing begins, and such segments are cut into equal pieces no longer than
            \p spacing, so that the segments between consecutive points lie on \p path wherever it has long
            segments. \throws ompl_kef::util::Exception on a spacing that is not positive. */
        robots::JointPath densifiedPath(const robots::JointPath &path, double spacing);
    }  // namespace planners
}  // namespace ompl_kef

#endif
