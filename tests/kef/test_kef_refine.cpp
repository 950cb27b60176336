/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/robots/PathCsv.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "KefRunner.h"

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    /** The two-disc scene, written to a file of \p test's own: tests of one executable run at once under ctest -j
        and share its temporary folder. */
    std::string discScene(const std::string &test)
    {
        const std::string scene = testing::TempDir() + "kef_refine_discs_" + test + ".yaml";
        std::ofstream(scene) << "cspace_obstacles:\n"
                                "  - {type: ball, center: [1.0, 0.5], radius: 0.6}\n"
                                "  - {type: ball, center: [-1.5, 1.5], radius: 0.5}\n";
        return scene;
    }

}  // namespace

TEST(KefRefine, StraightLineToGeodesicJsonAndOut)
{
    const std::string in = kef_test::writeTempFile("kef_refine_line.csv", "-0.5,-0.8\n2.5,2.0\n");
    const std::string outFile = testing::TempDir() + "kef_refine_out.csv";
    const KefRun r = kefRun({"refine", "--robot", "planar2", "--path", in, "--out", outFile, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    EXPECT_EQ(r.out.front(), '{');
    for (const char *key :
         {"metric_length", "euclidean_length", "points", "valid", "input_metric_length", "time_s", "iterations"})
    {
        EXPECT_NE(r.out.find(std::string("\"") + key + "\":"), std::string::npos) << key;
    }
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos);
    EXPECT_NEAR(kef_test::jsonNumber(r.out, "input_metric_length"), 16.8497, 1e-3);
    const double refined = kef_test::jsonNumber(r.out, "metric_length");
    EXPECT_NEAR(refined / 12.8803, 1.0, 5e-3);
    // The written path scores the same through `kef energy`.
    const ompl_kef::robots::PathFile written = ompl_kef::robots::readPathCsv(outFile, 2);
    EXPECT_EQ(static_cast<double>(written.points.size()), kef_test::jsonNumber(r.out, "points"));
    const KefRun e = kefRun({"energy", "--robot", "planar2", "--path", outFile, "--json"});
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_NEAR(kef_test::jsonNumber(e.out, "metric_length"), refined, 1e-9 * refined);
}

TEST(KefRefine, SceneKeepsPathValid)
{
    const std::string in = kef_test::writeTempFile("kef_refine_around.csv", "-0.5,-0.8\n1.0,-0.3\n2.0,0.5\n2.5,2.0\n");
    const KefRun r =
        kefRun({"refine", "--robot", "planar2", "--path", in, "--scene", discScene("keeps_valid"), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    EXPECT_LE(kef_test::jsonNumber(r.out, "metric_length"), kef_test::jsonNumber(r.out, "input_metric_length"));
}

TEST(KefRefine, BadPathsAreOneLineAndStatusTwo)
{
    const std::string scene = discScene("bad_paths");
    const std::string joints = kef_test::writeTempFile("kef_refine_joints.csv", "0,0\n1,1,1\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", joints}, joints);
    const std::string nan = kef_test::writeTempFile("kef_refine_nan.csv", "0,0\nnan,1\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", nan}, "not finite");
    const std::string bounds = kef_test::writeTempFile("kef_refine_bounds.csv", "0,0\n9,1\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", bounds}, "outside its bounds");
    const std::string inside = kef_test::writeTempFile("kef_refine_inside.csv", "-0.5,-0.8\n1.0,0.5\n2.5,2.0\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", inside, "--scene", scene}, "collision");
    const std::string through = kef_test::writeTempFile("kef_refine_through.csv", "-0.5,-0.8\n2.5,2.0\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--scene", scene}, "motion 0-1");
    const std::string single = kef_test::writeTempFile("kef_refine_single.csv", "0,0\n");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", single}, single);
    kef_test::expectUsageError({"refine", "--robot", "planar2"}, "--path");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--time", "0"}, "--time");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--pairs-out", "x.csv"},
                               "--pairs-out: applies to --random-pairs only, not to --path");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--margin", "5"},
                               "--margin: applies to --random-pairs only");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--resolution", "1e-7"},
                               "--resolution 1e-7: expected a fraction of the joint-space extent in [1e-05, 1)");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--time", "1e10"},
                               "--time 1e10: expected a positive number of seconds, at most 1000000");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--random-pairs", "0"}, "--random-pairs");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--random-pairs", "2", "--margin", "4"}, "--margin");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--random-pairs", "2", "--path", through},
                               "--random-pairs");
    kef_test::expectUsageError({"refine", "--robot", "planar2", "--path", through, "--metric-only", "--scene", scene},
                               "--metric-only");
    EXPECT_EQ(kefRun({"refine", "--help"}).status, 0);
}

TEST(KefRefine, MetricOnlyMatchesRandomPairs)
{
    // --metric-only on a file holding one pair's straight line gives that pair's --random-pairs geodesic.
    const KefRun pairs = kefRun({"refine", "--robot", "planar2", "--random-pairs", "1", "--seed", "3", "--pairs-out",
                                 testing::TempDir() + "kef_refine_pairs.csv", "--json"});
    ASSERT_EQ(pairs.status, 0) << pairs.err;
    std::ifstream in(testing::TempDir() + "kef_refine_pairs.csv");
    std::string line;
    while (std::getline(in, line) && line[0] == '#')
    {
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');)
    {
        f.push_back(x);
    }
    ASSERT_EQ(f.size(), 7u);
    const std::string file =
        kef_test::writeTempFile("kef_refine_pair.csv", f[1] + "," + f[2] + "\n" + f[3] + "," + f[4] + "\n");
    const KefRun r = kefRun({"refine", "--robot", "planar2", "--path", file, "--metric-only", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"collision_checked\": false"), std::string::npos) << r.out;
    EXPECT_NEAR(kef_test::jsonNumber(r.out, "metric_length"), std::stod(f[6]), 1e-9 * std::stod(f[6]));
    EXPECT_NEAR(kef_test::jsonNumber(r.out, "input_metric_length"), std::stod(f[5]), 1e-9 * std::stod(f[5]));
}

TEST(KefRefine, RandomPairsGroundTruth)
{
    // planar2 pairs: the discrete geodesic is never longer than the straight line; fixed seed, same result.
    const std::vector<std::string> args = {"refine", "--robot", "planar2", "--random-pairs",
                                           "4",      "--seed",  "7",       "--json"};
    const KefRun a = kefRun(args);
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 1);
    // The first distribution is the ratio. These 4 pairs curve well away from the straight line (max 0.920,
    // median 0.871 measured); returning the straight line (ratio 1) fails here.
    EXPECT_LT(kef_test::jsonNumber(a.out, "max"), 0.95);
    EXPECT_LT(kef_test::jsonNumber(a.out, "median"), 0.90);
    EXPECT_EQ(kef_test::jsonNumber(a.out, "converged"), 4.0);
    const KefRun b = kefRun(args);
    EXPECT_EQ(kef_test::jsonNumber(a.out, "median"), kef_test::jsonNumber(b.out, "median"));
}

TEST(KefPlan, RefineReportsBothLengths)
{
    const KefRun r = kefRun({"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "2.5,2.0", "--planner",
                             "RRTstar", "--time", "0.2", "--refine", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"refined\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    const double planned = kef_test::jsonNumber(r.out, "planner_metric_length");
    const double refined = kef_test::jsonNumber(r.out, "metric_length");
    EXPECT_LE(refined, planned);
    EXPECT_NEAR(refined / 12.8803, 1.0, 5e-3);
}
