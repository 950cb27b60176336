/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Refinement of one path against refinement of K candidate paths (planners::CandidateRefinement) on a suite's
// queries: one BIT* run per query (energy objective, admissible heuristic, as `kef plan` by default), its final
// solution refined alone (K = 1) and with its new best solutions and the straight line (K), each in the same
// budget; lengths over the suite's reference (the discrete geodesic relaxed from the straight line, 5 s; none when
// the straight line is invalid). Run by hand:
//   build/bin/bench_candidate_refinement [SUITE] [SECONDS] [REFINE_SECONDS] [K] [VERBOSE]
// e.g. build/bin/bench_candidate_refinement franka_table 1 1 4 (VERBOSE 1: each kept candidate on stderr; FIELD 1:
// the shipped neural model's repaired flow is a candidate too, planners::CandidateRefinement::addFieldFlow())

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/planners/CandidateRefinement.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Statistics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "BenchArguments.h"

namespace
{
    using ompl_kef::util::quantile;
    namespace op = ompl_kef::planners;

    struct QueryFigures
    {
        double reference{std::nan("")}, planner{std::nan("")}, one{std::nan("")}, many{std::nan("")};
        /** Seconds of the field's flow and its repair (0 without a field). */
        double flowSeconds{0.0};
        std::size_t kept{0};
        bool bestNotFinal{false};
    };

    double suiteReference(ompl_kef::catalogue::KefSetup &ks, const ompl_kef::catalogue::BenchmarkQuery &q)
    {
        op::MetricPathRefinerOptions ro;
        ro.timeLimit = 5.0;
        ro.shortcutAttempts = 0;
        ompl_kef::robots::JointPath line{q.start, q.goal};
        try
        {
            return op::MetricPathRefiner(ks.getSpaceInformation(), ks.robot(), ro).refine(line).metricLength;
        }
        catch (const ompl_kef::util::Exception &)
        {
            return std::nan("");  // the straight line is invalid
        }
    }

    QueryFigures runQuery(ompl_kef::catalogue::KefSetup &ks, const ompl_kef::catalogue::BenchmarkQuery &q,
                          double seconds, double refineSeconds, unsigned int k, bool verbose,
                          const ompl_kef::field::PairwiseEnergyField *field)
    {
        QueryFigures f;
        ks.setStartAndGoal(q.start, q.goal);
        ks.setPlannerName("BITstar");
        ks.setup();
        f.reference = suiteReference(ks, q);
        op::CandidateRefinementOptions o;
        o.timeLimit = refineSeconds;
        o.maxCandidates = 1;
        op::CandidateRefinement one(ks.getSpaceInformation(), ks.robot(), o);
        o.maxCandidates = k;
        op::CandidateRefinement many(ks.getSpaceInformation(), ks.robot(), o);
        ks.getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &states,
                const ompl::base::Cost &)
            {
                many.addCandidate(ompl_kef::catalogue::intermediateJointPath(states, q.start, q.goal),
                                  op::CandidateSource::INTERMEDIATE);
            });
        if (ks.solve(seconds) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            return f;
        }
        const ompl_kef::robots::JointPath final = ks.solutionJointPath();
        f.planner = ks.metricLength(final);
        one.addCandidate(final, op::CandidateSource::FINAL);
        many.addCandidate(final, op::CandidateSource::FINAL);
        many.addStraightLine(q.start, q.goal);
        if (field != nullptr)
        {
            const auto t0 = std::chrono::steady_clock::now();
            many.addFieldFlow(*field, q.start, q.goal);
            f.flowSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        ompl_kef::robots::JointPath best;
        const op::CandidateRefinementReport r1 = one.refine(best);
        const op::CandidateRefinementReport rk = many.refine(best);
        f.one = r1.best == r1.npos ? f.planner : r1.candidates[r1.best].metricLength;
        f.many = rk.best == rk.npos ? f.planner : rk.candidates[rk.best].metricLength;
        f.kept = rk.candidates.size();
        f.bestNotFinal = rk.bestNotFinal;
        if (verbose)
        {
            const auto text = [](const Eigen::VectorXd &v)
            {
                std::string s;
                for (Eigen::Index i = 0; i < v.size(); ++i)
                {
                    s += (i > 0 ? "," : "") + std::to_string(v[i]);
                }
                return s;
            };
            std::fprintf(stderr, "  start %s goal %s, flow %.3f s\n", text(q.start).c_str(), text(q.goal).c_str(),
                         f.flowSeconds);
        }
        for (std::size_t i = 0; verbose && i < rk.candidates.size(); ++i)
        {
            const op::CandidateReport &c = rk.candidates[i];
            std::fprintf(stderr, "  candidate %zu: %s (offered %zu%s) %.5f -> %.5f%s%s %s\n", i,
                         op::toString(c.source).c_str(), c.offered, c.final ? ", final" : "", c.initialMetricLength,
                         c.metricLength, c.refined ? "" : " not refined", c.polished ? " polished" : "",
                         c.error.c_str());
        }
        return f;
    }

    void printSummary(const std::vector<QueryFigures> &all, unsigned int k)
    {
        std::vector<double> one, many, ratio, oneBest, manyBest, flow;
        unsigned int notFinal = 0, solved = 0;
        for (const QueryFigures &f : all)
        {
            if (std::isnan(f.one))
            {
                continue;
            }
            ++solved;
            flow.push_back(f.flowSeconds);
            notFinal += f.bestNotFinal ? 1 : 0;
            ratio.push_back(f.many / f.one);
            // The best known length of the query: the shortest of the reference and the two refinements.
            const double known =
                std::isfinite(f.reference) ? std::min({f.reference, f.one, f.many}) : std::min(f.one, f.many);
            oneBest.push_back(f.one / known);
            manyBest.push_back(f.many / known);
            if (std::isfinite(f.reference))
            {
                one.push_back(f.one / f.reference);
                many.push_back(f.many / f.reference);
            }
        }
        std::printf("over the reference (%zu queries with one): K=1 median %.4f p90 %.4f; K=%u median %.4f p90 %.4f\n",
                    one.size(), quantile(one, 0.5), quantile(one, 0.9), k, quantile(many, 0.5), quantile(many, 0.9));
        std::printf(
            "over the best known (%zu queries): K=1 median %.4f p90 %.4f max %.4f; K=%u median %.4f p90 %.4f "
            "max %.4f\n",
            oneBest.size(), quantile(oneBest, 0.5), quantile(oneBest, 0.9), quantile(oneBest, 1.0), k,
            quantile(manyBest, 0.5), quantile(manyBest, 0.9), quantile(manyBest, 1.0));
        std::printf("field flow and repair: median %.3f s, max %.3f s\n", quantile(flow, 0.5), quantile(flow, 1.0));
        std::printf("K=%u / K=1 (%u solved queries): median %.4f min %.4f max %.4f; best not the final: %u of %u\n", k,
                    solved, quantile(ratio, 0.5), quantile(ratio, 0.0), quantile(ratio, 1.0), notFinal, solved);
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc > 7)
    {
        std::fprintf(stderr, "usage: %s [SUITE] [SECONDS] [REFINE_SECONDS] [K] [VERBOSE] [FIELD]\n", argv[0]);
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        const auto suite = ompl_kef::catalogue::benchmarkSuite(argc > 1 ? argv[1] : "franka_table");
        const double seconds = argc > 2 ? kef_bench::numberArgument(argv[2], "SECONDS", 1e-3, 1e6) : 1.0;
        const double refine = argc > 3 ? kef_bench::numberArgument(argv[3], "REFINE_SECONDS", 1e-3, 1e6) : 1.0;
        const auto k = static_cast<unsigned int>(argc > 4 ? kef_bench::numberArgument(argv[4], "K", 1, 1000, true) : 4);
        const bool verbose = argc > 5 && kef_bench::numberArgument(argv[5], "VERBOSE", 0, 1, true) > 0;
        std::shared_ptr<ompl_kef::field::PairwiseEnergyField> field;
        if (argc > 6 && kef_bench::numberArgument(argv[6], "FIELD", 0, 1, true) > 0)
        {
            field = ompl_kef::catalogue::loadNeuralModel(ompl_kef::catalogue::findNeuralModel(suite.robotName),
                                                         suite.robot->name(), suite.robot)
                        .field;
        }
        ompl::RNG::setSeed(1);
        ompl_kef::catalogue::KefSetup ks(suite.robot);
        ks.setStateValidityChecker(
            std::make_shared<ompl_kef::collision::CollisionValidityChecker>(ks.getSpaceInformation(), suite.collision));
        ks.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        std::vector<QueryFigures> all;
        std::printf("query reference planner K=1 K=%u kept best_not_final\n", k);
        for (std::size_t i = 0; i < suite.queries.size(); ++i)
        {
            if (suite.queries[i].goal.size() == 0)
            {
                continue;  // a pose goal
            }
            all.push_back(runQuery(ks, suite.queries[i], seconds, refine, k, verbose, field.get()));
            const QueryFigures &f = all.back();
            std::printf("%zu %.5f %.5f %.5f %.5f %zu %d\n", i, f.reference, f.planner, f.one, f.many, f.kept,
                        f.bestNotFinal ? 1 : 0);
            std::fflush(stdout);
        }
        printSummary(all, k);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 2;
    }
    return 0;
}
