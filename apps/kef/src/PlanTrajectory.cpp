/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "PlanTrajectory.h"

#include <ompl_kef/base/JointMotionValidity.h>

#include <optional>
#include <string>

#include "TrajectoryOutput.h"

namespace kef
{
    namespace tj = ompl_kef::trajectory;

    std::vector<OptionSpec> planTrajectoryOptionSpecs()
    {
        std::vector<OptionSpec> specs = {
            {"trajectory", "MODE",
             "time the path (after --refine): time-optimal (TOPP-RA, rest to rest) or constant-energy; adds the "
             "kef time figures to the output"},
            {"trajectory-out", "FILE", "with --trajectory: write the trajectory as kef time --out does"},
        };
        const std::vector<OptionSpec> timing = timingOptionSpecs();
        specs.insert(specs.end(), timing.begin(), timing.end());
        return specs;
    }

    PlanTiming planTimingFromArgs(const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot)
    {
        PlanTiming timing;
        timing.requested = args.has("trajectory");
        refuseOptionsThatDoNotApply(args, {"trajectory-out", "duration", "limits", "gravity", "rate"}, timing.requested,
                                    "applies with --trajectory MODE; expected --trajectory too");
        if (!timing.requested)
        {
            return timing;
        }
        timing.request = timingRequestFromArgs(args, "trajectory");
        timing.timer = std::make_unique<tj::PathTimer>(robot, timingLimitsFromArgs(args, *robot, args.value("robot")));
        checkRequestForOptions(*timing.timer, timing.request, args, "trajectory");
        return timing;
    }

    std::string timePlannedPath(const ParsedArgs &args, const PlanTiming &timing,
                                const ompl::base::SpaceInformationPtr &si, const ompl_kef::robots::JointPath &waypoints,
                                Report &report)
    {
        tj::PathTimer timer = *timing.timer;
        // Samples of the curve 0.05 rad apart at most; the motion validator checks between them at its resolution.
        timer.setMotionValidity(ompl_kef::base::jointMotionValidity(si, *timer.robot()));
        report.line("");
        std::optional<tj::TimedPath> timed;
        try
        {
            timed.emplace(timePathForOptions(timer, waypoints, timing.request, args, "trajectory"));
        }
        catch (const UsageError &e)
        {
            report.add("trajectory_error", std::string(e.what()), "trajectory", std::string("none: ") + e.what());
            return e.what();
        }
        addTrajectoryFigures(report, timing.request.mode, *timed);
        report.add("smoothing", tj::toString(timed->smoothing), "smoothing", tj::toString(timed->smoothing));
        if (args.has("trajectory-out"))
        {
            writeTrajectoryFile("trajectory-out", args.value("trajectory-out"), *timed, *timer.robot(), timing.request);
            report.row("trajectory", args.value("trajectory-out"));
        }
        return "";
    }
}  // namespace kef
