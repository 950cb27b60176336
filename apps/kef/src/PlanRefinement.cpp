/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "PlanRefinement.h"

#include <ompl_kef/util/Exception.h>

#include <cmath>

namespace kef
{
    std::vector<OptionSpec> planRefineOptionSpecs()
    {
        return {
            {"refine", "", "refine the planner's path (kef refine: metric shortcuts, then the discrete geodesic)"},
            {"refine-time", "SECONDS", "time budget of --refine (at most 1000000)", false, "1", timeSeconds()},
        };
    }

    double planRefineTime(const ParsedArgs &args)
    {
        return args.real("refine-time");
    }

    PlanRefinement refinePlannedPath(const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                     ompl::geometric::PathGeometric &path)
    {
        PlanRefinement r;
        const double seconds = planRefineTime(args);
        r.requested = args.has("refine");
        if (!r.requested)
        {
            return r;
        }
        ompl_kef::planners::MetricPathRefinerOptions options;
        options.timeLimit = seconds;
        ompl_kef::planners::MetricPathRefiner refiner(si, robot, options);
        try
        {
            r.report = refiner.refine(path);
            r.applied = true;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            r.error = e.what();
        }
        return r;
    }

    void addRefinementJson(const PlanRefinement &refinement, JsonObject &json)
    {
        if (!refinement.requested)
        {
            return;
        }
        const double nan = std::nan("");
        const auto &r = refinement.report;
        json.add("refined", refinement.applied)
            .add("planner_metric_length", refinement.applied ? r.initialMetricLength : nan)
            .add("planner_euclidean_length", refinement.applied ? r.initialEuclideanLength : nan)
            .add("refine_time_s", refinement.applied ? r.time : nan)
            .add("refine_shortcuts", r.shortcuts)
            .add("refine_iterations", r.iterations);
        if (!refinement.applied)
        {
            json.add("refine_error", refinement.error);
        }
    }
}  // namespace kef
