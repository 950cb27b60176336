/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "PlanRefinement.h"

#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/util/Exception.h>

#include <chrono>
#include <cmath>

namespace kef
{
    std::vector<OptionSpec> planRefineOptionSpecs()
    {
        return {
            {"refine", "", "refine the planner's path (kef refine: metric shortcuts, then the discrete geodesic)"},
            {"refine-time", "SECONDS", "time budget of --refine (at most 1000000)", false, "1", timeSeconds()},
            {"refine-candidates", "K",
             "--refine refines up to K distinct paths (the planner's new best solutions, its final one, the straight "
             "line when valid, with --model the field's repaired flow) in the one budget and keeps the best: other "
             "homotopy classes than the final path's",
             false, "1", integerIn(1, 1000)},
        };
    }

    double planRefineTime(const ParsedArgs &args)
    {
        return args.real("refine-time");
    }

    unsigned int planRefineCandidates(const ParsedArgs &args)
    {
        return args.count("refine-candidates");
    }

    std::unique_ptr<ompl_kef::planners::CandidateRefinement> planCandidates(
        const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
        const ompl_kef::robots::RobotModelConstPtr &robot)
    {
        const unsigned int k = planRefineCandidates(args);
        if (!args.has("refine") || k <= 1)
        {
            return nullptr;
        }
        ompl_kef::planners::CandidateRefinementOptions options;
        options.maxCandidates = k;
        options.timeLimit = planRefineTime(args);
        return std::make_unique<ompl_kef::planners::CandidateRefinement>(si, robot, options);
    }

    namespace
    {
        /** --refine-candidates: \p path and the straight line offered to \p candidates, the best refined path
            written back to \p path; the planner's path as the report's initial lengths. */
        void refineCandidates(const ompl::base::SpaceInformationPtr &si,
                              const ompl_kef::robots::RobotModelConstPtr &robot, ompl::geometric::PathGeometric &path,
                              ompl_kef::planners::CandidateRefinement &candidates,
                              const ompl_kef::field::PairwiseEnergyField *field, PlanRefinement &r)
        {
            namespace op = ompl_kef::planners;
            const auto t0 = std::chrono::steady_clock::now();
            const ompl_kef::robots::JointPath planned = ompl_kef::base::jointPath(path, robot->dimension());
            candidates.addFinalAndAlternatives(planned, planned.front(), planned.back(), field);
            ompl_kef::robots::JointPath best;
            r.usedCandidates = true;
            r.candidates = candidates.refine(best);
            if (r.candidates.best == op::CandidateRefinementReport::npos)
            {
                const auto &c = r.candidates.candidates;
                r.error = c.empty() ? std::string("no candidate") : c.front().error;
                return;
            }
            r.applied = true;
            r.report = r.candidates.candidates[r.candidates.best].refinement;
            auto data = robot->createData();
            r.report.initialMetricLength = ompl_kef::robots::pathMetricLength(*robot, *data, planned);
            r.report.initialEuclideanLength = ompl_kef::robots::pathEuclideanLength(planned);
            r.report.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            path = ompl_kef::base::geometricPath(si, best, robot->dimension());
        }
    }  // namespace

    PlanRefinement refinePlannedPath(const ParsedArgs &args, const ompl::base::SpaceInformationPtr &si,
                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                     ompl::geometric::PathGeometric &path,
                                     ompl_kef::planners::CandidateRefinement *candidates, bool exact,
                                     const ompl_kef::field::PairwiseEnergyField *field)
    {
        PlanRefinement r;
        const double seconds = planRefineTime(args);
        r.requested = args.has("refine");
        if (!r.requested)
        {
            return r;
        }
        if (candidates != nullptr && exact)
        {
            try
            {
                refineCandidates(si, robot, path, *candidates, field, r);
            }
            catch (const ompl_kef::util::Exception &e)
            {
                r.error = e.what();  // as the single refiner's errors: the plan stands, unrefined
            }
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
        if (refinement.usedCandidates)
        {
            const auto &c = refinement.candidates;
            std::vector<std::vector<double>> lengths;
            for (const auto &k : c.candidates)
            {
                lengths.push_back({k.initialMetricLength, k.metricLength});
            }
            const bool none = c.best == ompl_kef::planners::CandidateRefinementReport::npos;
            json.add("refine_candidates", static_cast<unsigned long>(c.candidates.size()))
                .add("refine_candidates_offered", static_cast<unsigned long>(c.offered))
                .add("refine_candidate_lengths", lengths)
                .add("refine_best_candidate", none ? -1 : static_cast<int>(c.best))
                .add("refine_best_source", none ? std::string() : toString(c.candidates[c.best].source))
                .add("refine_best_is_final", !none && !c.bestNotFinal);
        }
    }

    void addCandidateRows(const PlanRefinement &refinement, Report &report)
    {
        if (!refinement.usedCandidates)
        {
            return;
        }
        const auto &c = refinement.candidates;
        std::string kept = std::to_string(c.candidates.size()) + " of " + std::to_string(c.offered) + " offered";
        if (c.best != ompl_kef::planners::CandidateRefinementReport::npos)
        {
            kept += "; best #" + std::to_string(c.best) + " (" + toString(c.candidates[c.best].source) + "), " +
                    (c.bestNotFinal ? "not the final solution" : "the final solution");
        }
        std::string lengths;
        for (const auto &k : c.candidates)
        {
            lengths += (lengths.empty() ? "" : ", ") + numberText(k.initialMetricLength, 6) + " -> " +
                       numberText(k.metricLength, 6);
        }
        report.row("refine candidates", kept).row("candidate lengths", lengths);
    }
}  // namespace kef
