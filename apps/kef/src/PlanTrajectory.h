/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_PLAN_TRAJECTORY_H
#define OMPL_KEF_KEF_PLAN_TRAJECTORY_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/trajectory/PathTimer.h>

#include <memory>
#include <vector>

#include "ArgParser.h"
#include "Report.h"

namespace kef
{
    /** \brief The `--trajectory MODE`, `--trajectory-out FILE` and timing options of `kef plan`. */
    std::vector<OptionSpec> planTrajectoryOptionSpecs();

    /** \brief What `kef plan --trajectory` times the solution with: the checked request and the timer, made before
        planning so that bad timing options are refused at once. */
    struct PlanTiming
    {
        /** \brief Whether --trajectory was given (the rest is unset otherwise). */
        bool requested{false};
        ompl_kef::trajectory::TimingRequest request;
        std::unique_ptr<ompl_kef::trajectory::PathTimer> timer;
    };

    /** \brief The timing of \p args for \p robot. Without --trajectory, the timing options are refused.
        \throws UsageError or ompl_kef::util::Exception naming the option: an unknown mode, a bad limits file,
        limits that cannot time the mode (PathTimer::checkRequest()). */
    PlanTiming planTimingFromArgs(const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot);

    /** \brief Times the planned \p waypoints (the planner's, or the refined, path before interpolation), checking the
        smoothed curve with \p si's motion validator; writes --trajectory-out and adds the figures and "smoothing" to
        \p report. \return empty, or why the path could not be timed (a duration too short for the limits, limits no
        duration meets, a path that leaves the valid corridor), then also in \p report as "trajectory_error".
        \throws UsageError for an unwritable --trajectory-out. */
    std::string timePlannedPath(const ParsedArgs &args, const PlanTiming &timing,
                                const ompl::base::SpaceInformationPtr &si, const ompl_kef::robots::JointPath &waypoints,
                                Report &report);
}  // namespace kef

#endif
