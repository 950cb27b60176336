/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/robots/PathCsv.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "KefRunner.h"

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::string writeFieldTestFile(const std::string &name, const std::string &text)
    {
        return kef_test::writeTempFile("kef_field_" + name, text);
    }

}  // namespace

TEST(KefField, JsonHasTheIssueKeysAndTheReferenceValues)
{
    const std::string queries = writeFieldTestFile("queries.csv", "# two goals\n2.5,2.0\n1.5,-2.0\n");
    const KefRun r = kefRun({"field", "--robot", "planar2", "--source", "-0.5,-0.8", "--grid", "201", "--query",
                             queries, "--geodesic", "2.5,2.0", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    EXPECT_EQ(r.out.front(), '{');
    for (const char *key : {"\"grid\": [201, 201]", "\"nodes\": 40401", "\"solve_time_s\": ",
                            "\"queries\": [{\"q\": "
                            "[2.5, 2], \"U\": ",
                            "\"geodesic\": {\"goal\": [2.5, 2], \"U\": ", "\"metric_length\": ",
                            "\"straight_metric_length\": ", "\"points\": "})
    {
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
    }
    const double U = kef_test::jsonNumber(r.out, "U");
    EXPECT_NEAR(U / 12.8803, 1.0, 5e-4);
    EXPECT_NEAR(kef_test::jsonNumber(r.out, "metric_length") / U, 1.0, 1e-3);
    EXPECT_NEAR(kef_test::jsonNumber(r.out, "straight_metric_length"), 16.8497, 1e-4);
    const std::regex second(R"(\{"q": \[1.5, -2\], "U": ([-0-9.e+]+)\})");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, second)) << r.out;
    EXPECT_NEAR(std::stod(m[1]) / 5.6250, 1.0, 5e-4);
}

TEST(KefField, WritesTheFieldAndThePath)
{
    const std::string field = testing::TempDir() + "kef_field_out.csv";
    const std::string path = testing::TempDir() + "kef_field_path.csv";
    const KefRun r = kefRun({"field", "--robot", "planar2", "--source=-0.5,-0.8", "--grid", "41,31", "--order", "1",
                             "--factor", "none", "--geodesic", "1.5,-2.0", "--out", field, "--path-out", path});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("geodesic metric length"), std::string::npos) << r.out;
    std::ifstream in(field);
    std::string line;
    std::size_t rows = 0, comments = 0;
    bool sawHeader = false;
    while (std::getline(in, line))
    {
        if (line.rfind("#", 0) == 0)
        {
            ++comments;
        }
        else if (!sawHeader)
        {
            EXPECT_EQ(line, "q0,q1,U,v0,v1,forbidden");
            sawHeader = true;
        }
        else
        {
            ++rows;
            EXPECT_EQ(std::count(line.begin(), line.end(), ','), 5) << line;
        }
    }
    EXPECT_EQ(rows, 41u * 31u);
    EXPECT_GE(comments, 5u);
    const auto p = ompl_kef::robots::readPathCsv(path, 2);
    ASSERT_GE(p.points.size(), 10u);
    EXPECT_EQ(p.points.front(), Eigen::Vector2d(1.5, -2.0));
    EXPECT_EQ(p.points.back(), Eigen::Vector2d(-0.5, -0.8));
}

TEST(KefField, SceneObstaclesRaiseTheValueBehindThem)
{
    const std::string scene = writeFieldTestFile("scene.yaml",
                                                 "cspace_obstacles:\n"
                                                 "  - {type: box, lower: [0.5, -3.2], upper: [0.9, 1.5]}\n");
    const std::vector<std::string> base = {"field",      "--robot",  "planar2", "--source=-0.5,-0.8", "--grid", "101",
                                           "--geodesic", "2.5,-1.0", "--json"};
    const KefRun free = kefRun(base);
    std::vector<std::string> withScene = base;
    withScene.insert(withScene.end(), {"--scene", scene});
    const KefRun blocked = kefRun(withScene);
    ASSERT_EQ(free.status, 0) << free.err;
    ASSERT_EQ(blocked.status, 0) << blocked.err;
    EXPECT_EQ(kef_test::jsonNumber(free.out, "forbidden_nodes"), 0.0);
    EXPECT_GT(kef_test::jsonNumber(blocked.out, "forbidden_nodes"), 100.0);
    EXPECT_GT(kef_test::jsonNumber(blocked.out, "U"), kef_test::jsonNumber(free.out, "U") + 0.1);
    EXPECT_NEAR(kef_test::jsonNumber(blocked.out, "metric_length") / kef_test::jsonNumber(blocked.out, "U"), 1.0, 1e-2);
}

TEST(KefField, BadInputIsOneLineAndStatus2)
{
    const std::string scene =
        writeFieldTestFile("ball.yaml", "cspace_obstacles:\n  - {type: ball, center: [1, 0.5], radius: 0.6}\n");
    const std::vector<std::string> base = {"field", "--robot", "planar2"};
    auto with = [&](std::vector<std::string> extra)
    {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    kef_test::expectUsageError(with({"--source", "5,0"}), "outside the joint box");
    kef_test::expectUsageError(with({"--source", "0"}), "expected 2");
    kef_test::expectUsageError(with({"--source", "0,0", "--grid", "1"}), "--grid");
    kef_test::expectUsageError(with({"--source", "0,0", "--grid", "10,x"}), "--grid");
    kef_test::expectUsageError(with({"--source", "0,0", "--grid", "10,10,10"}), "--grid");
    // Empty entries, spaces and signs are refused, not dropped or skipped.
    for (const std::string grid : {"201,", "101,101,", ",101", "101,,101", ""})
    {
        kef_test::expectUsageError(with({"--source", "0,0", "--grid", grid}),
                                   "--grid: empty entry in '" + grid + "'; expected node counts separated by commas");
    }
    for (const std::string grid : {" 101", "101 ", "+101", "-101", "1e2", "0x65"})
    {
        kef_test::expectUsageError(with({"--source", "0,0", "--grid", "21," + grid}),
                                   "--grid: '" + grid + "' is not a node count; expected an integer in 2..100000000");
    }
    kef_test::expectUsageError(with({"--source", "0,0", "--order", "3"}), "--order");
    kef_test::expectUsageError(with({"--source", "0,0", "--factor", "some"}), "--factor");
    kef_test::expectUsageError(with({"--source", "0,0", "--grid", "40000"}), "MiB");  // refused before allocating
    kef_test::expectUsageError(with({"--source", "1,0.5", "--scene", scene}),
                               "is in collision: inside a C-space obstacle");
    kef_test::expectUsageError(with({"--source", "0,0", "--scene", scene, "--geodesic", "1.1,0.5"}),
                               "is in collision: inside a C-space obstacle");
    kef_test::expectUsageError(with({"--source", "0,0", "--geodesic", "9,0"}), "outside the joint box");
    kef_test::expectUsageError(with({"--source", "0,0", "--grid", "21", "--path-out", testing::TempDir() + "p.csv"}),
                               "--path-out needs --geodesic");
    // Reported before the solve, and before --out is written.
    const std::string fieldOut = testing::TempDir() + "kef_field_not_written.csv";
    std::filesystem::remove(fieldOut);
    kef_test::expectUsageError(
        with({"--source", "0,0", "--grid", "401", "--out", fieldOut, "--path-out", testing::TempDir() + "p.csv"}),
        "--path-out needs --geodesic");
    EXPECT_FALSE(std::filesystem::exists(fieldOut));
    // The same file for both: the path was written over the field.
    kef_test::expectUsageError(
        with({"--source", "0,0", "--grid", "21", "--geodesic", "1,1", "--out", fieldOut, "--path-out", fieldOut}),
        "--path-out '" + fieldOut + "': the file of --out; expected another");
    EXPECT_FALSE(std::filesystem::exists(fieldOut));
    kef_test::expectUsageError(with({"--source", "0,0", "--scene", testing::TempDir() + "missing.yaml"}),
                               "missing.yaml");
    kef_test::expectUsageError(with({"--source", "0,0", "--query", testing::TempDir() + "missing.csv"}), "missing.csv");
    const std::string outside = writeFieldTestFile("outside.csv", "0.5,0.5\n# beyond joint 2's limit\n0.5,9\n");
    kef_test::expectUsageError(
        with({"--source", "0,0", "--grid", "21", "--query", outside}),
        "--query: '" + outside + "' line 3: (0.5,9) is outside the joint box of robot 'planar2'");
    kef_test::expectUsageError({"field", "--robot", "planar7", "--source", "0,0"}, "planar7");
    const KefRun help = kefRun({"field", "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--source"), std::string::npos);
}

TEST(KefField, ThreeJointsOfAUrdfRobot)
{
    const std::string joints = "panda_joint2,panda_joint4,panda_joint6";
    const KefRun r = kefRun({"field", "--robot", "franka", "--joints", joints, "--source=0.3,-1.5,1.5", "--grid", "31",
                             "--geodesic", "1.5,-2.5,0.5", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"grid\": [31, 31, 31]"), std::string::npos) << r.out;
    EXPECT_EQ(kef_test::jsonNumber(r.out, "nodes"), 29791.0);
    EXPECT_LE(kef_test::jsonNumber(r.out, "bytes_per_node"), 64.0);
    const double U = kef_test::jsonNumber(r.out, "U"), length = kef_test::jsonNumber(r.out, "metric_length");
    EXPECT_NEAR(length / U, 1.0, 3e-2);
    // Against an independent method, the discrete geodesic of kef refine (2.1963; U 2.2024 on this grid), and
    // well below the straight segment (2.3798).
    const std::string pair = writeFieldTestFile("franka3_pair.csv", "0.3,-1.5,1.5\n1.5,-2.5,0.5\n");
    const KefRun ref =
        kefRun({"refine", "--robot", "franka", "--joints", joints, "--path", pair, "--metric-only", "--json"});
    ASSERT_EQ(ref.status, 0) << ref.err;
    EXPECT_NEAR(U / kef_test::jsonNumber(ref.out, "metric_length"), 1.0, 0.02);
    EXPECT_LT(U, 0.95 * kef_test::jsonNumber(r.out, "straight_metric_length"));
    kef_test::expectUsageError({"field", "--robot", "franka", "--source", "0,0,0,0,0,0,0"}, "2 or 3");
}
