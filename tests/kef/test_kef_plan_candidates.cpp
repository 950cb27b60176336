/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// kef plan --refine --refine-candidates K: several candidate paths refined, the best kept.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../TestTimeScale.h"
#include "KefRunner.h"

namespace
{
    std::vector<std::string> candidatePlanArgs(std::vector<std::string> extra)
    {
        std::vector<std::string> a = {"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "2.5,2.0"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }

    /** The [before, after] rows of "refine_candidate_lengths" in \p json. */
    std::vector<std::pair<double, double>> candidateLengths(const std::string &json)
    {
        std::smatch m;
        std::vector<std::pair<double, double>> rows;
        if (!std::regex_search(json, m, std::regex(R"("refine_candidate_lengths": \[(.*?)\]\])")))
        {
            ADD_FAILURE() << "no refine_candidate_lengths in " << json;
            return rows;
        }
        const std::string body = m[1].str() + "]";
        const std::regex row(R"(\[([0-9.eE+-]+), ([0-9.eE+-]+)\])");
        for (auto it = std::sregex_iterator(body.begin(), body.end(), row); it != std::sregex_iterator(); ++it)
        {
            rows.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
        }
        return rows;
    }
}  // namespace

TEST(KefPlanCandidates, OptionIsCheckedBeforePlanning)
{
    kef_test::expectUsageError(candidatePlanArgs({"--refine", "--refine-candidates", "0"}), "--refine-candidates");
    kef_test::expectUsageError(candidatePlanArgs({"--refine", "--refine-candidates", "two"}), "--refine-candidates");
    kef_test::expectUsageError(candidatePlanArgs({"--refine-candidates", "3"}),
                               "--refine-candidates: applies with --refine");
    kef_test::expectUsageError(candidatePlanArgs({"--refine-candidates", "0"}), "--refine-candidates");
}

TEST(KefPlanCandidates, OneIsTheSingleRefinement)
{
    // FMT* plans once on its fixed sample set (it returns when done: --time only bounds it) and the refinement
    // converges well within 5 s: both runs are the same.
    const std::vector<std::string> common = {"--planner", "FMTstar",  "--time",        "20", "--seed",
                                             "7",         "--refine", "--refine-time", "5",  "--json"};
    std::vector<std::string> withOne = common;
    withOne.insert(withOne.end(), {"--refine-candidates", "1"});
    const kef_test::KefRun plain = kef_test::kefRun(candidatePlanArgs(common));
    const kef_test::KefRun one = kef_test::kefRun(candidatePlanArgs(withOne));
    ASSERT_EQ(plain.status, 0) << plain.err;
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_EQ(one.out.find("refine_candidates"), std::string::npos) << one.out;
    EXPECT_EQ(plain.out.find("refine_candidates"), std::string::npos) << plain.out;
    const double a = kef_test::jsonNumber(plain.out, "metric_length"),
                 b = kef_test::jsonNumber(one.out, "metric_length");
    EXPECT_NEAR(a, b, 1e-9 * a);
    EXPECT_EQ(kef_test::jsonNumber(plain.out, "planner_metric_length"),
              kef_test::jsonNumber(one.out, "planner_metric_length"));
}

TEST(KefPlanCandidates, ReportsTheCandidatesAndKeepsTheBest)
{
    const std::string scene = testing::TempDir() + "kef_plan_candidates_disc.yaml";
    std::ofstream(scene) << "cspace_obstacles:\n"
                            "  - {type: ball, center: [1.0, 0.5], radius: 0.6}\n";
    const kef_test::KefRun r = kef_test::kefRun(
        candidatePlanArgs({"--scene", scene, "--planner", "BITstar", "--time", kef_test::planTimeArgument(0.3),
                           "--refine", "--refine-candidates", "4", "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"refined\": true"), std::string::npos) << r.out;
    const double kept = kef_test::jsonNumber(r.out, "refine_candidates");
    EXPECT_GE(kept, 1.0);
    EXPECT_LE(kept, 4.0);
    EXPECT_GE(kef_test::jsonNumber(r.out, "refine_candidates_offered"), kept);
    const auto lengths = candidateLengths(r.out);
    ASSERT_EQ(static_cast<double>(lengths.size()), kept) << r.out;
    double shortest = lengths.front().second;
    for (const auto &[before, after] : lengths)
    {
        EXPECT_LE(after, before * (1.0 + 1e-12));
        shortest = std::min(shortest, after);
    }
    const double metric = kef_test::jsonNumber(r.out, "metric_length");
    EXPECT_NEAR(metric, shortest, 1e-6 * shortest);
    EXPECT_LE(metric, kef_test::jsonNumber(r.out, "planner_metric_length") * (1.0 + 1e-9));
    const double best = kef_test::jsonNumber(r.out, "refine_best_candidate");
    ASSERT_GE(best, 0.0);
    ASSERT_LT(best, kept);
    EXPECT_NEAR(lengths[static_cast<std::size_t>(best)].second, shortest, 1e-12 * shortest);
    // A best path whose source is the final solution is in the final solution's class.
    const bool bestIsFinal = r.out.find("\"refine_best_is_final\": true") != std::string::npos;
    if (r.out.find("\"refine_best_source\": \"final\"") != std::string::npos)
    {
        EXPECT_TRUE(bestIsFinal) << r.out;
    }
}

TEST(KefPlanCandidates, ModelOffersItsRepairedFlow)
{
    const std::string scene = testing::TempDir() + "kef_plan_candidates_flow_disc.yaml";
    std::ofstream(scene) << "cspace_obstacles:\n"
                            "  - {type: ball, center: [1.0, 0.5], radius: 0.6}\n";
    // FMT* reports no intermediate solution, and the disc blocks the straight line: the final path is offered, and
    // with --model the field's repaired flow beside it.
    const std::vector<std::string> common = {"--scene", scene,      "--planner",           "FMTstar", "--time",
                                             "20",      "--refine", "--refine-candidates", "3",       "--json"};
    std::vector<std::string> withModel = common;
    withModel.insert(withModel.end(), {"--model", "planar2"});
    const kef_test::KefRun plain = kef_test::kefRun(candidatePlanArgs(common));
    const kef_test::KefRun flow = kef_test::kefRun(candidatePlanArgs(withModel));
    ASSERT_EQ(plain.status, 0) << plain.err;
    ASSERT_EQ(flow.status, 0) << flow.err;
    EXPECT_EQ(kef_test::jsonNumber(plain.out, "refine_candidates_offered"), 1.0);
    EXPECT_EQ(kef_test::jsonNumber(flow.out, "refine_candidates_offered"), 2.0);
    EXPECT_NE(flow.out.find("\"valid\": true"), std::string::npos) << flow.out;
    EXPECT_LE(kef_test::jsonNumber(flow.out, "metric_length"),
              kef_test::jsonNumber(flow.out, "planner_metric_length") * (1.0 + 1e-9));
    // Without candidates the model would do nothing here.
    kef_test::expectUsageError(candidatePlanArgs({"--model", "planar2", "--refine", "--refine-candidates", "1"}),
                               "--model: used by --heuristic neural or --planner KEF only");
}
