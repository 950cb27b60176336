/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// `kef bench`: one Planner Arena experiment per query, shards of a suite run, and their merge; the log reader.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/BenchmarkLog.h>
#include <ompl_kef/util/Exception.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "BenchDatabase.h"
#include "KefRunner.h"
#include "TestTimeScale.h"

using kef_test::kefRun;
using kef_test::sqlite;

namespace
{
    /** Whether the tools the suites' databases need are there (Debian: sqlite3, ompl-demos). */
    bool haveDatabaseTools()
    {
        return std::system("sqlite3 -version > /dev/null 2>&1") == 0 &&
               std::filesystem::exists("/usr/bin/ompl_benchmark_statistics");
    }

    /** kef with \p args in-process, its progress lines (stderr) swallowed. */
    kef_test::KefRun quietKefRun(const std::vector<std::string> &args)
    {
        std::ostringstream progress;
        std::streambuf *saved = std::cerr.rdbuf(progress.rdbuf());
        const kef_test::KefRun r = kefRun(args);
        std::cerr.rdbuf(saved);
        return r;
    }

    /** The runs of \p db as "experiment|planner|run|seed|metric length" lines in a fixed order. */
    std::string runFigures(const std::string &db)
    {
        return sqlite(db,
                      "SELECT e.name, p.name, r.query, r.run, r.run_seed, r.metric_length, r.valid FROM runs r "
                      "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
                      "ORDER BY e.name, p.name, r.run");
    }

    /** A deterministic planar2 suite run: KEF follows its fast-marching field, FMT* stops by itself at its
        solution, so that equal seeds give equal paths. */
    std::vector<std::string> deterministicSuite(const std::string &out)
    {
        return {"bench",
                "planar2_free",
                "--planners",
                "KEF,FMTstar",
                "--objectives",
                "energy",
                "--heuristics",
                "field",
                "--runs",
                "3",
                "--reference-grid",
                "0",
                "--time",
                kef_test::planTimeArgument(5.0),  // FMT* stops by itself; the limit is for slow builds
                "--out",
                out};
    }

    std::string shellCommand(const std::vector<std::string> &args)
    {
        std::string command = OMPL_KEF_KEF_EXECUTABLE;
        for (const std::string &a : args)
        {
            command += " '" + a + "'";
        }
        return command + " > /dev/null 2>&1";
    }
}  // namespace

TEST(KefBenchShards, TwoShardsInParallelMergedEqualOneUnshardedRun)
{
    if (!haveDatabaseTools())
    {
        GTEST_SKIP() << "needs the sqlite3 CLI and ompl_benchmark_statistics (Debian: sqlite3, ompl-demos)";
    }
    const std::string root = testing::TempDir() + "kef_bench_shards/";
    std::filesystem::remove_all(root);
    // Two processes at once (ompl::RNG's seed generator is one per process): shard 1 runs pairs 0 and 2, shard 2
    // pair 1 of the 3 (query 0, run j) pairs.
    std::vector<std::string> shard1 = deterministicSuite(root + "a"), shard2 = deterministicSuite(root + "b");
    shard1.insert(shard1.end(), {"--shard", "1/2"});
    shard2.insert(shard2.end(), {"--shard", "2/2"});
    const std::string both =
        "sh -c \"" + shellCommand(shard1) + " & p=\\$!; " + shellCommand(shard2) + " || exit 1; wait \\$p\"";
    ASSERT_EQ(std::system(both.c_str()), 0) << both;
    ASSERT_TRUE(std::filesystem::exists(root + "a/planar2_free/query_0.shard_1_of_2.log"));
    ASSERT_TRUE(std::filesystem::exists(root + "b/planar2_free/query_0.shard_2_of_2.log"));
    EXPECT_EQ(sqlite(root + "a/planar2_free.shard_1_of_2.db", "SELECT run FROM runs ORDER BY id"), "0\n2\n0\n2\n");

    const kef_test::KefRun merge =
        quietKefRun({"bench", "merge", "--logs", root + "a," + root + "b", "--out", root + "merged", "--json"});
    ASSERT_EQ(merge.status, 0) << merge.err;
    EXPECT_NE(merge.out.find("\"logs_read\": 2, \"experiments\": 1, \"runs\": 6"), std::string::npos) << merge.out;
    // One shard alone is not the whole run.
    kef_test::expectUsageError({"bench", "merge", "--logs", root + "a", "--out", root + "partial"},
                               "--logs: planar2_free/query_0 has 2 of the 3 runs per query of ");
    const kef_test::KefRun whole = quietKefRun(deterministicSuite(root + "whole"));
    ASSERT_EQ(whole.status, 0) << whole.err;

    const std::string merged = root + "merged/planar2_free.db", unsharded = root + "whole/planar2_free.db";
    EXPECT_EQ(sqlite(merged, "SELECT name, runcount FROM experiments"), "planar2_free/query_0|3\n");
    EXPECT_EQ(sqlite(merged, "SELECT name, runcount FROM experiments"),
              sqlite(unsharded, "SELECT name, runcount FROM experiments"));
    const std::string figures = runFigures(unsharded);
    EXPECT_EQ(std::count(figures.begin(), figures.end(), '\n'), 6) << figures;  // 2 planners x 3 runs
    EXPECT_EQ(runFigures(merged), figures);
    // Each run index has its own seed, the same for both planners of the pair.
    EXPECT_EQ(sqlite(unsharded, "SELECT COUNT(DISTINCT run_seed) FROM runs"), "3\n");
    EXPECT_EQ(sqlite(merged, "SELECT COUNT(*) FROM progress"), sqlite(unsharded, "SELECT COUNT(*) FROM progress"));
}

TEST(KefBenchShards, OneExperimentPerQueryWithKefsBestCost)
{
    if (!haveDatabaseTools())
    {
        GTEST_SKIP() << "needs the sqlite3 CLI and ompl_benchmark_statistics (Debian: sqlite3, ompl-demos)";
    }
    const std::string dir = testing::TempDir() + "kef_bench_per_query";
    std::filesystem::remove_all(dir);
    // One run per planner and query: the 7-D suite is slow under the sanitizers, and two queries are what it checks.
    const kef_test::KefRun r = quietKefRun({"bench", "franka_free", "--queries", "2", "--runs", "1", "--planners",
                                            "KEF,RRTstar", "--objectives", "energy", "--heuristics", "field",
                                            "--reference-grid", "0", "--time", "0.1", "--out", dir});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string db = dir + "/franka_free.db";
    // Planner Arena's queries: its experiments, the planners of each, their runs and progress.
    EXPECT_EQ(sqlite(db, "SELECT id, name, runcount FROM experiments ORDER BY id"),
              "1|franka_free/query_0|1\n2|franka_free/query_1|1\n");
    for (const char *k : {"0", "1"})
    {
        const std::string e = std::string("(SELECT id FROM experiments WHERE name = 'franka_free/query_") + k + "')";
        EXPECT_EQ(sqlite(db,
                         "SELECT DISTINCT p.name FROM plannerConfigs p JOIN runs r ON p.id = r.plannerid "
                         "WHERE r.experimentid = " +
                             e + " ORDER BY p.name"),
                  "geometric_KEF_energy_field\ngeometric_RRTstar_energy_field\n");
        EXPECT_EQ(sqlite(db, "SELECT COUNT(*), MIN(query), MAX(query) FROM runs WHERE experimentid = " + e),
                  std::string("2|") + k + "|" + k + "\n");
        // KEF logs its best cost like the anytime planners: in every run, and in its progress rows.
        EXPECT_EQ(sqlite(db,
                         "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE "
                         "r.experimentid = " +
                             e + " AND p.name LIKE '%KEF%' AND r.best_cost > 0 AND r.best_cost = r.metric_length"),
                  "1\n");
        EXPECT_EQ(sqlite(db,
                         "SELECT COUNT(DISTINCT g.runid) FROM progress g JOIN runs r ON g.runid = r.id JOIN "
                         "plannerConfigs p ON r.plannerid = p.id WHERE r.experimentid = " +
                             e + " AND p.name LIKE '%KEF%' AND g.best_cost > 0"),
                  "1\n");
    }
}

TEST(KefBenchShards, BadShardAndMergeInputIsRefusedByName)
{
    const std::string dir = testing::TempDir() + "kef_bench_shards_bad";
    std::filesystem::remove_all(dir);
    const std::vector<std::string> suite{"bench", "planar2_free", "--out", dir, "--shard"};
    const auto shard = [&](const std::string &value)
    {
        std::vector<std::string> args = suite;
        args.push_back(value);
        return args;
    };
    kef_test::expectUsageError(shard("3/2"), "--shard 3/2: expected I/N with N >= 1 and 1 <= I <= N");
    kef_test::expectUsageError(shard("0/0"), "--shard 0/0: expected I/N with N >= 1 and 1 <= I <= N");
    kef_test::expectUsageError(shard("a/b"), "--shard a/b: expected I/N, two integers");
    kef_test::expectUsageError(shard("2/2"), "--shard 2/2: the shard has no run; the suite has 1 (query, run)");
    kef_test::expectUsageError({"bench", "merge", "--out", dir}, "merge: missing required option --logs");
    kef_test::expectUsageError({"bench", "merge", "--logs", dir + "/none.log", "--out", dir},
                               "--logs '" + dir + "/none.log': no such file or folder");
    kef_test::expectUsageError({"bench", "merge", "--logs", dir + "/a.log", "--runs", "2"},
                               "--runs: does not apply to suite 'merge'");
    kef_test::expectUsageError({"bench", "planar2_free", "--logs", "x.log"},
                               "--logs: does not apply to suite 'planar2_free'");
    EXPECT_FALSE(std::filesystem::exists(dir));
}

namespace
{
    /** A small experiment of suite \p suite, query 0, with the given run indices of two planners. */
    ompl::tools::Benchmark::CompleteExperiment smallExperiment(const std::string &suite, std::vector<int> runs)
    {
        ompl::tools::Benchmark::CompleteExperiment e;
        e.name = suite + "/query_0";
        e.host = "host";
        e.cpuInfo = "cpu\n";
        e.setupInfo = "set-up line 1\nset-up line 2\n";
        e.seed = 7;
        e.maxTime = 0.5;
        e.maxMem = 4096;
        e.runCount = static_cast<unsigned int>(runs.size());
        e.totalDuration = 1.25;
        e.startTime = std::chrono::system_clock::from_time_t(1766370000);
        e.parameters["query INTEGER"] = "0";
        for (const char *name : {"geometric_A", "geometric_B"})
        {
            ompl::tools::Benchmark::PlannerExperiment p;
            p.name = name;
            p.common["range"] = "0.5";
            p.common["fallback"] = "";
            p.progressPropertyNames = {"best cost REAL", "time REAL"};
            for (int j : runs)
            {
                p.runs.push_back({{"run INTEGER", std::to_string(j)},
                                  {"metric length REAL", std::to_string(10 + j)},
                                  {"time REAL", "0.1"}});
                p.runsProgressData.push_back(
                    {{{"best cost REAL", "inf"}, {"time REAL", "0"}}, {{"best cost REAL", ""}, {"time REAL", "0.1"}}});
            }
            e.planners.push_back(p);
        }
        return e;
    }

    std::string writtenLog(const ompl::tools::Benchmark::CompleteExperiment &e, const std::string &name)
    {
        const std::string file = testing::TempDir() + name;
        ompl_kef::catalogue::writeExperimentLog(e, file);
        return file;
    }
}  // namespace

TEST(BenchmarkLogReader, ReadsWhatTheWriterWrites)
{
    const auto e = smallExperiment("s", {0, 1});
    const auto r = ompl_kef::catalogue::readExperimentLog(writtenLog(e, "reader_roundtrip.log"));
    EXPECT_EQ(r.name, e.name);
    EXPECT_EQ(r.host, e.host);
    EXPECT_EQ(r.cpuInfo, e.cpuInfo);
    EXPECT_EQ(r.setupInfo, e.setupInfo);
    EXPECT_EQ(r.seed, e.seed);
    EXPECT_EQ(r.maxTime, e.maxTime);
    EXPECT_EQ(r.maxMem, e.maxMem);
    EXPECT_EQ(r.runCount, e.runCount);
    EXPECT_EQ(r.totalDuration, e.totalDuration);
    EXPECT_EQ(std::chrono::system_clock::to_time_t(r.startTime), std::chrono::system_clock::to_time_t(e.startTime));
    EXPECT_EQ(r.parameters, e.parameters);
    ASSERT_EQ(r.planners.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_TRUE(r.planners[i] == e.planners[i]) << i;  // name, common properties, runs
        EXPECT_EQ(r.planners[i].runsProgressData, e.planners[i].runsProgressData);
        EXPECT_EQ(r.planners[i].progressPropertyNames, e.planners[i].progressPropertyNames);
    }
}

TEST(BenchmarkLogReader, MalformedLogsAreRefusedWithTheirLine)
{
    std::ifstream in(writtenLog(smallExperiment("s", {0}), "reader_malformed.log"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto expectRefused = [](const std::string &log, const std::string &needle)
    {
        std::istringstream s(log);
        try
        {
            ompl_kef::catalogue::readExperimentLog(s, "log X");
            ADD_FAILURE() << "accepted: " << log;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectRefused("", "log X: ends at line 0");
    expectRefused(text.substr(0, text.size() / 2), "log X");
    std::string badCount = text;
    badCount.replace(badCount.find(" planners\n") - 1, 1, "x");
    expectRefused(badCount, "expected an integer before 'planners'");
    std::string shortRun = text;
    shortRun.replace(shortRun.find("; 0.1; "), 7, "; ");
    expectRefused(shortRun, "expected 3 values 'v; ' in a run");
    expectRefused(text + text, "expected the end of the log");
}

TEST(BenchmarkLogMerge, ShardsOfOneRunOnly)
{
    namespace kc = ompl_kef::catalogue;
    const auto merged =
        kc::mergeShardExperiments({smallExperiment("s", {2, 0}), smallExperiment("s", {1})}, {"A", "B"});
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_EQ(merged[0].runCount, 3u);
    EXPECT_EQ(merged[0].totalDuration, 2.5);
    for (const auto &p : merged[0].planners)
    {
        ASSERT_EQ(p.runs.size(), 3u);
        ASSERT_EQ(p.runsProgressData.size(), 3u);
        for (int j = 0; j < 3; ++j)
        {
            EXPECT_EQ(p.runs[j].at("run INTEGER"), std::to_string(j));
        }
    }
    const auto refused =
        [](const std::vector<ompl::tools::Benchmark::CompleteExperiment> &es, const std::string &needle)
    {
        try
        {
            kc::mergeShardExperiments(es, {"A", "B"});
            ADD_FAILURE() << "merged: " << needle;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    refused({smallExperiment("s", {0}), smallExperiment("t", {1})},
            "benchmark logs A and B: are of different suites ('s' and 't')");
    refused({smallExperiment("s", {0}), smallExperiment("s", {0})},
            "run 0 of geometric_A in s/query_0: is in both A "
            "and B");
    auto otherSeed = smallExperiment("s", {1});
    otherSeed.seed = 8;
    refused({smallExperiment("s", {0}), otherSeed}, "are of different seeds (7 and 8)");
    auto otherRuns = smallExperiment("s", {1});
    otherRuns.parameters["runs per query INTEGER"] = "5";
    refused({smallExperiment("s", {0}), otherRuns}, "are of different suite options");
    // Through kef: logs of two suites are refused by name.
    const std::string a = writtenLog(smallExperiment("s", {0}), "merge_suite_s.log");
    const std::string b = writtenLog(smallExperiment("t", {1}), "merge_suite_t.log");
    kef_test::expectUsageError({"bench", "merge", "--logs", a + "," + b, "--out", testing::TempDir() + "merge_st"},
                               "are of different suites ('s' and 't')");
}

TEST(BenchmarkLogMerge, MissingShardRunsNamesTheFirstGap)
{
    namespace kc = ompl_kef::catalogue;
    EXPECT_EQ(kc::missingShardRuns({}), "no experiment");
    // Without the suite run's properties nothing is checked.
    EXPECT_EQ(kc::missingShardRuns({smallExperiment("s", {1})}), "");
    auto whole = smallExperiment("s", {0, 1, 2});
    whole.parameters["queries INTEGER"] = "1";
    whole.parameters["runs per query INTEGER"] = "3";
    EXPECT_EQ(kc::missingShardRuns({whole}), "");
    auto gap = smallExperiment("s", {2, 0});
    gap.parameters = whole.parameters;
    EXPECT_EQ(kc::missingShardRuns({gap}), "s/query_0 has 2 of the 3 runs per query of geometric_A (run 1 missing)");
    auto twoQueries = whole;
    twoQueries.parameters["queries INTEGER"] = "2";
    EXPECT_EQ(kc::missingShardRuns({twoQueries}), "s/query_1 of the 2 queries has no experiment");
    // A count no run could reach is a gap, not an allocation.
    auto huge = whole;
    huge.parameters["runs per query INTEGER"] = "9223372036854775807";
    EXPECT_NE(kc::missingShardRuns({huge}).find("(run 3 missing)"), std::string::npos);
}

TEST(KefBenchShards, APlannerThatLogsItsBestCostAsDoubleFirstGivesOneBestCostColumn)
{
    // OMPL's BIT* logs "best cost DOUBLE" itself; a second "best cost REAL" beside it made ompl_benchmark_statistics
    // add the column best_cost twice when BIT* was the database's first planner ("duplicate column name").
    if (!haveDatabaseTools())
    {
        GTEST_SKIP() << "needs the sqlite3 CLI and ompl_benchmark_statistics (Debian: sqlite3, ompl-demos)";
    }
    const std::string dir = testing::TempDir() + "kef_bench_bitstar_first";
    std::filesystem::remove_all(dir);
    const kef_test::KefRun r =
        quietKefRun({"bench", "planar2_free", "--planners", "BITstar,KEF", "--objectives", "energy", "--heuristics",
                     "admissible", "--runs", "1", "--time", "0.1", "--reference-grid", "0", "--out", dir});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string db = dir + "/planar2_free.db";
    EXPECT_EQ(sqlite(db, "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'best_cost'"), "1\n");
    EXPECT_EQ(sqlite(db, "SELECT COUNT(*) FROM runs WHERE best_cost > 0"), "2\n");
}
