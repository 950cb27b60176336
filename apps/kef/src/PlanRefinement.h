/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_PLAN_REFINEMENT_H
#define OMPL_KEF_KEF_PLAN_REFINEMENT_H

#include <ompl_kef/planners/MetricPathRefiner.h>

#include <string>
#include <vector>

#include "ArgParser.h"
#include "Json.h"

namespace kef
{
    /** \brief The `--refine` and `--refine-time` options of `kef plan`. */
    std::vector<OptionSpec> planRefineOptionSpecs();

    /** \brief What `kef plan --refine` did to the planner's path. */
    struct PlanRefinement
    {
        /** \brief Whether --refine was given. */
        bool requested{false};
        /** \brief Whether the refiner ran (it does not on a path it rejects, e.g. an approximate one that is
            invalid); then \p error says why. */
        bool applied{false};
        /** \brief The refiner's report. */
        ompl_kef::planners::MetricPathRefinerReport report{};
        /** \brief Why the refiner did not run. */
        std::string error;
    };

    /** \brief The --refine-time budget in \p args: seconds in (0, MAX_TIME_SECONDS]. `kef plan` checks it before
        planning, so that a bad value is reported at once, --refine or not.
        \throws UsageError naming --refine-time. */
    double planRefineTime(const ParsedArgs &args);

    /** \brief With --refine in \p args, refines \p path in place (MetricPathRefiner, --refine-time seconds).
        \throws UsageError on a bad --refine-time. */
    PlanRefinement refinePlannedPath(const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                     ompl::geometric::PathGeometric &path);

    /** \brief Adds "refined", "planner_metric_length", "planner_euclidean_length", "refine_time_s",
        "refine_shortcuts", "refine_iterations" (and "refine_error") to \p json when --refine was given. */
    void addRefinementJson(const PlanRefinement &refinement, JsonObject &json);
}  // namespace kef

#endif
