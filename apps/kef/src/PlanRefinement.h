/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_PLAN_REFINEMENT_H
#define OMPL_KEF_KEF_PLAN_REFINEMENT_H

#include <ompl_kef/planners/CandidateRefinement.h>
#include <ompl_kef/planners/MetricPathRefiner.h>

#include <memory>
#include <string>
#include <vector>

#include "ArgParser.h"
#include "Json.h"
#include "Report.h"

namespace kef
{
    /** \brief The `--refine`, `--refine-time` and `--refine-candidates` options of `kef plan`. */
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
        /** \brief Whether several candidates were refined (--refine-candidates K > 1 on an exact solution); then
            \p report is the best one's, with the planner's path as its initial lengths and the whole time. */
        bool usedCandidates{false};
        /** \brief What the candidate refinement did (when usedCandidates). */
        ompl_kef::planners::CandidateRefinementReport candidates{};
    };

    /** \brief The --refine-time budget in \p args: seconds in (0, MAX_TIME_SECONDS]. `kef plan` checks it before
        planning, so that a bad value is reported at once, --refine or not.
        \throws UsageError naming --refine-time. */
    double planRefineTime(const ParsedArgs &args);

    /** \brief The --refine-candidates K in \p args (1..1000; checked before planning, as planRefineTime()).
        \throws UsageError naming --refine-candidates. */
    unsigned int planRefineCandidates(const ParsedArgs &args);

    /** \brief The collector of the run's candidate paths for --refine --refine-candidates K > 1 (null otherwise):
        give it the planner's new best solutions during the solve (addCandidate(), INTERMEDIATE), then pass it to
        refinePlannedPath(). Making it draws no random numbers. \throws UsageError on a bad option. */
    std::unique_ptr<ompl_kef::planners::CandidateRefinement> planCandidates(
        const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
        const ompl_kef::robots::RobotModelConstPtr &robot);

    /** \brief With --refine in \p args, refines \p path in place within --refine-time seconds: with \p candidates
        (planCandidates(); used only when \p exact) the final path, the straight line from its first to its last
        state when valid, the repaired flow of \p field when there is one
        (planners::CandidateRefinement::addFieldFlow()) and the collected intermediate solutions are refined and the
        best is returned (the report's time includes the flow's); otherwise the final path alone
        (MetricPathRefiner). \throws UsageError on a bad --refine-time. */
    PlanRefinement refinePlannedPath(const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                     ompl::geometric::PathGeometric &path,
                                     ompl_kef::planners::CandidateRefinement *candidates = nullptr, bool exact = false,
                                     const ompl_kef::field::PairwiseEnergyField *field = nullptr);

    /** \brief Adds "refined", "planner_metric_length", "planner_euclidean_length", "refine_time_s",
        "refine_shortcuts", "refine_iterations" (and "refine_error") to \p json when --refine was given; with
        candidates also "refine_candidates" (kept), "refine_candidates_offered", "refine_candidate_lengths" ([before,
        after] of each kept one, in refinement order, the final solution first), "refine_best_candidate" (its index
        there; -1: none), "refine_best_source" and "refine_best_is_final". */
    void addRefinementJson(const PlanRefinement &refinement, JsonObject &json);

    /** \brief With candidates, the table rows "refine candidates" (kept, offered, the best and whether it is the
        final solution) and "candidate lengths" (before -> after, in refinement order). */
    void addCandidateRows(const PlanRefinement &refinement, Report &report);
}  // namespace kef

#endif
