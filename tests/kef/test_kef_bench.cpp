/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <regex>
#include <set>

#include "BenchDatabase.h"
#include "KefRunner.h"
#include "TestTimeScale.h"

using kef_test::KefRun;
using kef_test::kefRun;
using kef_test::sqlite;

TEST(KefBench, CollisionSuiteJson)
{
    const std::string scene = kef_test::writeTempFile(
        "kef_bench_scene.yaml", "obstacles:\n  - {type: sphere, radius: 1.0, position: [0, 3, 0]}\n");
    const KefRun r =
        kefRun({"bench", "collision", "--robot", "planar2", "--scene", scene, "--samples", "2000", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex shape(
        R"(^\{"suite": "collision", "robot": "planar2", "scene": "[^"]+", "samples": 2000, "seconds": [-0-9.e]+, )"
        R"("checks_per_s": [-0-9.e]+, "us_per_check": [-0-9.e]+, "colliding_fraction": ([-0-9.e]+)\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, shape)) << r.out;
    // A sphere of radius 1 at (0, 3) blocks a real share of planar2's configurations, not all of them.
    const double fraction = std::stod(m[1]);
    EXPECT_GT(fraction, 0.02);
    EXPECT_LT(fraction, 0.5);
}

TEST(KefBench, ListAndBadInput)
{
    const KefRun list = kefRun({"bench", "--list"});
    EXPECT_EQ(list.status, 0);
    EXPECT_EQ(list.out,
              "collision\nplanar2_free\nplanar2_obstacles\nplanar2_narrow\nfranka_free\nfranka_table\nfranka_shelf\n"
              "franka_tabletop\nfranka_pick\n");
    const KefRun unknown = kefRun({"bench", "nope"});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("unknown suite 'nope'"), std::string::npos) << unknown.err;
    EXPECT_EQ(kefRun({"bench", "collision"}).status, 2);  // no --robot
    EXPECT_EQ(kefRun({"bench", "collision", "--robot", "planar2", "--samples", "0"}).status, 2);
    EXPECT_EQ(kefRun({"bench", "--help"}).status, 0);
}

namespace
{
    /** The Planner Arena tables of \p db are there. */
    void expectPlannerArenaTables(const std::string &db)
    {
        std::set<std::string> tables;
        std::istringstream names(sqlite(db, "SELECT name FROM sqlite_master WHERE type='table'"));
        for (std::string line; std::getline(names, line);)
        {
            tables.insert(line);
        }
        for (const char *t : {"experiments", "plannerConfigs", "runs", "progress"})
        {
            EXPECT_EQ(tables.count(t), 1u) << t << " missing; tables: " << sqlite(db, ".tables");
        }
    }

    /** The KEF run of \p db: valid, and its metric length is the geodesic's (g = 12.8803 converged) within 0.2%. */
    void expectKefRunOnTheGeodesic(const std::string &db)
    {
        const std::string kef =
            sqlite(db,
                   "SELECT r.metric_length, r.valid, r.query, r.reference_metric_length FROM runs r "
                   "JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE '%KEF_energy_field'");
        double metric = 0, reference = 0;
        int valid = 0, query = -1;
        ASSERT_EQ(std::sscanf(kef.c_str(), "%lf|%d|%d|%lf", &metric, &valid, &query, &reference), 4) << kef;
        EXPECT_EQ(valid, 1);
        EXPECT_EQ(query, 0);
        EXPECT_NEAR(metric, 12.8803, 0.002 * 12.8803);
        EXPECT_NEAR(reference, 12.8803, 0.001 * 12.8803);
    }

    /** Refinement (an optional step after each run) never lengthens a path of \p db, and shortens RRT*'s; both
        runs were refined. */
    void expectRefinementNeverLengthens(const std::string &db)
    {
        std::istringstream refinedRows(
            sqlite(db,
                   "SELECT p.name, r.metric_length, r.refined_metric_length FROM runs r JOIN "
                   "plannerConfigs p ON r.plannerid = p.id"));
        int refinedRuns = 0;
        for (std::string line; std::getline(refinedRows, line);)
        {
            const auto a = line.find('|'), b = line.rfind('|');
            const double before = std::stod(line.substr(a + 1, b - a - 1)), after = std::stod(line.substr(b + 1));
            EXPECT_LE(after, before * (1 + 1e-9)) << line;
            if (line.find("RRTstar") != std::string::npos)
            {
                EXPECT_LT(after, before) << line;
            }
            ++refinedRuns;
        }
        EXPECT_EQ(refinedRuns, 2);
    }

    /** RRT*'s progress rows in \p db carry the metric length of its best path, never below the geodesic and never
        rising. */
    void expectRrtStarProgressNeverRises(const std::string &db)
    {
        const std::string progress =
            sqlite(db,
                   "SELECT g.best_metric_length FROM progress g JOIN runs r ON g.runid = r.id JOIN plannerConfigs p "
                   "ON r.plannerid = p.id WHERE p.name LIKE '%RRTstar%' AND g.best_metric_length IS NOT NULL "
                   "ORDER BY g.time");
        std::istringstream rows(progress);
        std::vector<double> best;
        for (std::string line; std::getline(rows, line);)
        {
            best.push_back(std::stod(line));
        }
        ASSERT_FALSE(best.empty()) << progress;
        for (std::size_t i = 0; i < best.size(); ++i)
        {
            EXPECT_GT(best[i], 12.8803 * 0.999);
            if (i > 0)
            {
                EXPECT_LE(best[i], best[i - 1] + 1e-9);
            }
        }
    }
}  // namespace

TEST(KefBench, PlanarSuiteWritesAPlannerArenaDatabase)
{
    if (std::system("sqlite3 -version > /dev/null 2>&1") != 0 ||
        !std::filesystem::exists("/usr/bin/ompl_benchmark_statistics"))
    {
        GTEST_SKIP() << "needs the sqlite3 CLI and ompl_benchmark_statistics (Debian: sqlite3, ompl-demos)";
    }
    const std::string dir = testing::TempDir() + "kef_bench_suite";
    std::filesystem::remove_all(dir);
    // Progress goes to std::cerr (as kef train's does): capture it.
    std::ostringstream progressLines;
    std::streambuf *cerrBuffer = std::cerr.rdbuf(progressLines.rdbuf());
    const KefRun r = kefRun({"bench", "planar2_free", "--runs", "1", "--time", "0.3", "--planners", "KEF,RRTstar",
                             "--objectives", "energy", "--heuristics", "field", "--reference-grid", "401", "--refine",
                             "0.2", "--out", dir, "--json"});
    std::cerr.rdbuf(cerrBuffer);
    ASSERT_EQ(r.status, 0) << r.err;
    // Progress on stderr, one JSON object on stdout.
    EXPECT_NE(progressLines.str().find("run 1 of 2 (KEF_energy_field, query 1 of 1), elapsed"), std::string::npos)
        << progressLines.str();
    EXPECT_NE(progressLines.str().find("run 2 of 2"), std::string::npos) << progressLines.str();
    const std::regex shape(
        R"(^\{"suite": "planar2_free", "robot": "planar2", "queries": 1, "runs": 1, "time_s": 0.3, "log": "[^"]+", )"
        R"("db": "[^"]+", "elapsed_s": [0-9.e+-]+, "skipped": \[\], "configurations": \[\{"name": )"
        R"("KEF_energy_field", .*\}\]\}\n$)");
    EXPECT_TRUE(std::regex_match(r.out, shape)) << r.out;
    const std::string db = dir + "/planar2_free.db";
    // One log per query (ompl_benchmark_statistics reads one experiment per log), one database per suite.
    ASSERT_TRUE(std::filesystem::exists(dir + "/planar2_free/query_0.log"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/planar2_free.log"));
    ASSERT_TRUE(std::filesystem::exists(db));

    expectPlannerArenaTables(db);
    EXPECT_EQ(sqlite(db, "SELECT name, runcount FROM experiments"), "planar2_free/query_0|1\n");
    ASSERT_NO_FATAL_FAILURE(expectKefRunOnTheGeodesic(db));
    expectRefinementNeverLengthens(db);
    expectRrtStarProgressNeverRises(db);
    // The trajectory figures reach Planner Arena's database: every valid run's work in joules, planned and refined,
    // finite and not negative, at the query's one duration.
    EXPECT_NE(sqlite(db, "SELECT COUNT(*) FROM runs WHERE work_J > 0"), "0\n");
    EXPECT_EQ(sqlite(db,
                     "SELECT COUNT(*) FROM runs WHERE valid = 1 AND exact_solution = 1 AND (work_J IS NULL OR "
                     "work_J < 0 OR (refined_metric_length IS NOT NULL AND (refined_work_J IS NULL OR "
                     "refined_work_J < 0)))"),
              "0\n");
    EXPECT_EQ(sqlite(db, "SELECT COUNT(DISTINCT trajectory_duration) FROM runs"), "1\n");
}

TEST(KefBench, SuiteBadInput)
{
    const std::string dir = testing::TempDir() + "kef_bench_bad";
    const KefRun planner = kefRun({"bench", "planar2_free", "--planners", "Nope", "--out", dir});
    EXPECT_EQ(planner.status, 2);
    EXPECT_NE(planner.err.find("--planners 'Nope': unknown; expected one of: RRTstar,"), std::string::npos)
        << planner.err;
    EXPECT_EQ(planner.err.find('\n'), planner.err.size() - 1) << planner.err;  // one line
    EXPECT_EQ(kefRun({"bench", "planar2_free", "--time", "0", "--out", dir}).status, 2);
    EXPECT_EQ(kefRun({"bench", "planar2_free", "--runs", "0", "--out", dir}).status, 2);
    EXPECT_EQ(kefRun({"bench", "planar2_free", "--heuristics", "exact", "--out", dir}).status, 2);
    EXPECT_EQ(kefRun({"bench", "franka_free", "--model", "/nonexistent.kefnn", "--out", dir}).status, 2);
    const std::string file = kef_test::writeTempFile("kef_bench_not_a_dir", "x");
    EXPECT_EQ(kefRun({"bench", "planar2_free", "--out", file, "--time", "0.01"}).status, 2);
    // A name twice gave a row of 0 runs and NaN figures beside the real one (status 0).
    kef_test::expectUsageError({"bench", "planar2_free", "--planners", "RRTstar,RRTstar", "--out", dir},
                               "--planners: 'RRTstar' is given twice in 'RRTstar,RRTstar'; expected each once");
    kef_test::expectUsageError({"bench", "planar2_free", "--objectives", "length,energy,length", "--out", dir},
                               "--objectives: 'length' is given twice");
    kef_test::expectUsageError({"bench", "planar2_free", "--heuristics", "admissible,admissible", "--out", dir},
                               "--heuristics: 'admissible' is given twice");
    kef_test::expectUsageError({"bench", "planar2_free", "--objectives", "energy,bogus", "--out", dir},
                               "--objectives 'bogus': unknown; expected one of: energy, length,");
    kef_test::expectUsageError({"bench", "planar2_free", "--heuristics", "none", "--out", dir},
                               "--heuristics 'none': expected admissible or field");
    // Options no selected configuration would use are refused, as kef plan refuses them.
    kef_test::expectUsageError(
        {"bench", "planar2_free", "--objectives", "length,stock-length", "--heuristics", "field", "--out", dir},
        "--heuristics: applies to --objectives energy only");
    kef_test::expectUsageError(
        {"bench", "planar2_free", "--planners", "BITstar", "--heuristics", "admissible", "--field-grid", "51", "--out",
         dir},
        "--field-grid: applies with --objectives energy and --heuristics field or --planners KEF only");
    kef_test::expectUsageError(
        {"bench", "franka_pick", "--goal-choices", "first", "--goal-candidates", "4", "--out", dir},
        "--goal-candidates: applies with --goal-choices nearest or energy only");
}

TEST(KefBench, OptionsOfAnotherSuiteAreRefused)
{
    const std::string dir = testing::TempDir() + "kef_bench_other_suite";
    std::filesystem::remove_all(dir);
    // The planner suites fix their robot, scene and queries: the collision suite's options are refused by name.
    const std::vector<std::vector<std::string>> collisionOnly = {
        {"--robot", "franka"},  {"--joints", "joint1"}, {"--tip", "link2"}, {"--armature", "0.1"},
        {"--lock", "joint1=0"}, {"--scene", "s.yaml"},  {"--samples", "10"}};
    for (const auto &option : collisionOnly)
    {
        kef_test::expectUsageError(
            {"bench", "planar2_free", option[0], option[1], "--out", dir},
            option[0] + ": does not apply to suite 'planar2_free'; it is an option of 'kef bench collision'");
    }
    // The collision suite runs no planner.
    const std::vector<std::vector<std::string>> plannerOnly = {
        {"--runs", "2"},
        {"--time", "5"},
        {"--out", dir},
        {"--planners", "RRTstar"},
        {"--objectives", "length"},
        {"--heuristics", "field"},
        {"--queries", "1"},
        {"--field-grid", "101"},
        {"--reference-grid", "0"},
        {"--refine", "1"},
        {"--model", "planar2"},
    };
    for (const auto &option : plannerOnly)
    {
        kef_test::expectUsageError(
            {"bench", "collision", "--robot", "planar2", option[0], option[1]},
            option[0] + ": does not apply to suite 'collision'; it is an option of the planner suites");
    }
    EXPECT_FALSE(std::filesystem::exists(dir));
    // --seed and --json belong to both.
    EXPECT_EQ(kefRun({"bench", "collision", "--robot", "planar2", "--samples", "10", "--seed", "3", "--json"}).status,
              0);
}

TEST(KefBench, TimeBudgetsAreCapped)
{
    const std::string dir = testing::TempDir() + "kef_bench_time_cap";
    std::filesystem::remove_all(dir);
    kef_test::expectUsageError({"bench", "planar2_free", "--time", "1e10", "--out", dir},
                               "--time 1e10: expected a positive number of seconds, at most 1000000");
    kef_test::expectUsageError({"bench", "planar2_free", "--refine", "2e6", "--out", dir},
                               "--refine 2e6: expected a number of seconds in [0, 1000000]");
    EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(KefBench, MissingStatisticsScriptIsReportedBeforeTheRun)
{
    const std::string dir = testing::TempDir() + "kef_bench_no_statistics";
    std::filesystem::remove_all(dir);
    const char *previous = std::getenv("OMPL_BENCHMARK_STATISTICS");
    const std::string saved = previous ? previous : "";
    setenv("OMPL_BENCHMARK_STATISTICS", "/nonexistent/ompl_benchmark_statistics", 1);
    // A short run if the check came after it; it must come before, so that nothing is run or written.
    kef_test::expectUsageError({"bench", "planar2_free", "--planners", "RRTstar", "--objectives", "length", "--time",
                                "0.05", "--reference-grid", "0", "--out", dir},
                               "OMPL_BENCHMARK_STATISTICS '/nonexistent/ompl_benchmark_statistics': no such file");
    if (previous)
    {
        setenv("OMPL_BENCHMARK_STATISTICS", saved.c_str(), 1);
    }
    else
    {
        unsetenv("OMPL_BENCHMARK_STATISTICS");
    }
    EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(KefBench, SuiteWithANeuralField)
{
    if (!std::filesystem::exists("/usr/bin/ompl_benchmark_statistics"))
    {
        GTEST_SKIP() << "needs ompl_benchmark_statistics (Debian: ompl-demos)";
    }
    // --model makes the field neural whatever the dimension: the KEF planner follows the shipped planar2 model's
    // gradient flow (README: +0.48% over the geodesic 12.8803) and BIT* reads it as its heuristic.
    const std::string dir = testing::TempDir() + "kef_bench_neural";
    std::ostringstream progressLines;
    std::streambuf *cerrBuffer = std::cerr.rdbuf(progressLines.rdbuf());
    // The model by name, as `kef plan --model planar2` finds it (under the data folders).
    const KefRun r = kefRun({"bench", "planar2_free", "--model", "planar2", "--planners", "KEF,BITstar", "--objectives",
                             "energy", "--heuristics", "field", "--runs", "1", "--time",
                             kef_test::planTimeArgument(0.2), "--reference-grid", "0", "--out", dir, "--json"});
    std::cerr.rdbuf(cerrBuffer);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex kef(
        R"re("name": "KEF_energy_field", "runs": 1, "valid": 1, "median_metric_length": ([0-9.e+-]+))re");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, kef)) << r.out;
    EXPECT_NEAR(std::stod(m[1]), 12.8803, 0.02 * 12.8803);
    const std::regex bit(
        R"re("name": "BITstar_energy_field", "runs": 1, "valid": 1, "median_metric_length": ([0-9.e+-]+))re");
    ASSERT_TRUE(std::regex_search(r.out, m, bit)) << r.out;
    EXPECT_GT(std::stod(m[1]), 12.8803 * 0.999);
    EXPECT_LT(std::stod(m[1]), 12.8803 * 1.1);
}

TEST(KefBench, PoseGoalOptionsAreCheckedAndRefusedWithoutPoseGoals)
{
    const std::string dir = testing::TempDir() + "kef_bench_goal_choices";
    std::filesystem::remove_all(dir);
    kef_test::expectUsageError({"bench", "franka_pick", "--goal-choices", "first,closest", "--out", dir},
                               "--goal-choices 'closest': unknown; expected one of: first, nearest, energy");
    kef_test::expectUsageError({"bench", "franka_pick", "--goal-choices", "energy,energy", "--out", dir},
                               "--goal-choices: 'energy' is given twice");
    kef_test::expectUsageError({"bench", "franka_pick", "--goal-candidates", "0", "--out", dir}, "--goal-candidates");
    for (const std::string option : {"--goal-choices", "--goal-candidates"})
    {
        kef_test::expectUsageError(
            {"bench", "franka_tabletop", option, option == "--goal-choices" ? "first" : "3", "--out", dir},
            option +
                ": does not apply to suite 'franka_tabletop'; it is an option of the "
                "suites with pose goals");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / std::filesystem::path("franka_pick.db")));
}

TEST(KefBench, RefineCandidatesNeedTheRefinementAndAtLeastOne)
{
    const std::string dir = testing::TempDir() + "kef_bench_refine_candidates";
    std::filesystem::remove_all(dir);
    kef_test::expectUsageError({"bench", "franka_table", "--refine-candidates", "3", "--out", dir},
                               "--refine-candidates: applies with --refine");
    kef_test::expectUsageError({"bench", "franka_table", "--refine", "1", "--refine-candidates", "0", "--out", dir},
                               "--refine-candidates");
    EXPECT_FALSE(std::filesystem::exists(dir / std::filesystem::path("franka_table.db")));
}

TEST(KefBench, PickSuiteLogsThePoseGoalIntoTheDatabase)
{
    if (std::system("sqlite3 -version > /dev/null 2>&1") != 0 ||
        !std::filesystem::exists("/usr/bin/ompl_benchmark_statistics"))
    {
        GTEST_SKIP() << "needs the sqlite3 CLI and ompl_benchmark_statistics (Debian: sqlite3, ompl-demos)";
    }
    const std::string dir = testing::TempDir() + "kef_bench_pick";
    std::filesystem::remove_all(dir);
    std::ostringstream progressLines;
    std::streambuf *cerrBuffer = std::cerr.rdbuf(progressLines.rdbuf());
    const KefRun r = kefRun({"bench", "franka_pick", "--planners", "BITstar", "--objectives", "length",
                             "--goal-choices", "nearest", "--queries", "1", "--time", kef_test::planTimeArgument(0.3),
                             "--reference-grid", "0", "--out", dir, "--json"});
    std::cerr.rdbuf(cerrBuffer);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(progressLines.str().find("query 0: goal choice nearest among 8 IK solutions"), std::string::npos)
        << progressLines.str();
    const std::regex reached(
        R"re("name": "BITstar_length_admissible_nearest", "runs": 1, "valid": 1, .*"pose_goal": \{"pose_reached": 1, )re"
        R"re("median_work_J": [0-9.e+-]+\})re");
    EXPECT_TRUE(std::regex_search(r.out, reached)) << r.out;
    const std::string db = dir + "/franka_pick.db";
    ASSERT_TRUE(std::filesystem::exists(db));
    // Planner Arena's runs table has the goal's columns: nearest is goal choice 1, within kef plan's tolerances.
    EXPECT_EQ(sqlite(db,
                     "SELECT goal_choice, goal_candidates, pose_reached, goal_pose_position_error <= 1e-4, "
                     "goal_pose_orientation_error <= 1e-3, goal_choice_time > 0 FROM runs"),
              "1|8|1|1|1|1\n");
}
