/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/geometric/BenchmarkSuites.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <ostream>
#include <random>
#include <sstream>

#include "Command.h"
#include "Json.h"
#include "NeuralModels.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

#include <ompl_kef/util/Random.h>

namespace kef
{
    namespace
    {
        /** `kef bench collision`: validity checks per second on uniformly random configurations. */
        int benchCollision(const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = loadRobotFromArgs(args);
            const auto checker = loadCollisionFromArgs(args, robot);
            const double samplesValue = args.number("samples");
            if (!(samplesValue >= 1 && samplesValue <= 1e8) || samplesValue != std::floor(samplesValue))
            {
                throw UsageError("--samples " + args.value("samples") + ": expected an integer in [1, 100000000]");
            }
            const auto samples = static_cast<std::size_t>(samplesValue);
            const double seedValue = args.number("seed");
            if (!(seedValue >= 0 && seedValue <= 4294967295.0) || seedValue != std::floor(seedValue))
            {
                throw UsageError("--seed " + args.value("seed") + ": expected an integer in [0, 4294967295]");
            }
            std::mt19937_64 rng(static_cast<std::uint64_t>(seedValue));
            std::vector<Eigen::VectorXd> qs(samples);
            for (Eigen::VectorXd &q : qs)
            {
                q = ompl_kef::util::uniformInBox(rng, robot->lowerBounds(), robot->upperBounds());
            }
            auto data = checker->createData();
            std::size_t colliding = 0;
            const auto t0 = std::chrono::steady_clock::now();
            for (const Eigen::VectorXd &q : qs)
            {
                colliding += checker->isColliding(*data, q) ? 1 : 0;
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double rate = static_cast<double>(samples) / seconds;
            const double fraction = static_cast<double>(colliding) / static_cast<double>(samples);
            if (args.has("json"))
            {
                JsonObject json;
                json.add("suite", "collision")
                    .add("robot", robot->name())
                    .add("scene", args.has("scene") ? args.value("scene") : std::string())
                    .add("samples", static_cast<unsigned long>(samples))
                    .add("seconds", seconds)
                    .add("checks_per_s", rate)
                    .add("us_per_check", 1e6 * seconds / static_cast<double>(samples))
                    .add("colliding_fraction", fraction);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setw(22) << "robot" << robot->name() << "\n"
                    << std::setw(22) << "samples" << samples << "\n"
                    << std::setw(22) << "checks per second" << std::setprecision(6) << rate << "\n"
                    << std::setw(22) << "us per check" << 1e6 * seconds / static_cast<double>(samples) << "\n"
                    << std::setw(22) << "colliding fraction" << fraction << "\n";
            }
            return EXIT_OK;
        }

        double median(std::vector<double> v)
        {
            v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
            if (v.empty())
            {
                return std::nan("");
            }
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        }

        double runValue(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            if (it == run.end() || it->second.empty())
            {
                return std::nan("");
            }
            return std::strtod(it->second.c_str(), nullptr);
        }

        /** The ompl_benchmark_statistics script (Debian's ompl-demos): $OMPL_BENCHMARK_STATISTICS, else
            /usr/bin/ompl_benchmark_statistics, else the one on PATH.
            \throws ompl_kef::Exception when there is none (looked up before a suite runs, not after). */
        std::string statisticsScript()
        {
            if (const char *env = std::getenv("OMPL_BENCHMARK_STATISTICS"))
            {
                if (!std::filesystem::exists(env))
                {
                    throw ompl_kef::Exception("OMPL_BENCHMARK_STATISTICS '" + std::string(env) + "'",
                                              "no such file; expected the path of ompl_benchmark_statistics (Debian "
                                              "package ompl-demos), or the variable unset");
                }
                return env;
            }
            if (std::filesystem::exists("/usr/bin/ompl_benchmark_statistics"))
            {
                return "/usr/bin/ompl_benchmark_statistics";
            }
            if (const char *path = std::getenv("PATH"))
            {
                std::stringstream ss(path);
                std::string dir;
                while (std::getline(ss, dir, ':'))
                {
                    const std::filesystem::path candidate = std::filesystem::path(dir) / "ompl_benchmark_statistics";
                    if (!dir.empty() && std::filesystem::exists(candidate))
                    {
                        return candidate.string();
                    }
                }
            }
            throw ompl_kef::Exception("ompl_benchmark_statistics",
                                      "not found in /usr/bin or on PATH; expected it installed (Debian package "
                                      "ompl-demos) or OMPL_BENCHMARK_STATISTICS set to its path, to turn "
                                      "SUITE.log into SUITE.db");
        }

        /** The options of `kef bench collision` alone: the robot options, --scene and --samples. */
        std::vector<std::string> collisionOnlyOptions()
        {
            std::vector<std::string> names;
            for (const OptionSpec &s : robotOptionSpecs())
            {
                names.push_back(s.name);
            }
            names.push_back(sceneOptionSpec().name);
            for (const OptionSpec &s : collisionOptionSpecs())
            {
                names.push_back(s.name);
            }
            names.push_back("samples");
            return names;
        }

        /** The options of the planner suites alone (`kef bench collision` refuses them). */
        std::vector<OptionSpec> plannerSuiteOptionSpecs()
        {
            return {
                {"runs", "N", "planner suites: runs per query and configuration", false, "1"},
                {"time", "SECONDS", "planner suites: planning time per run (at most 1000000)", false, "1"},
                {"out", "DIR", "planner suites: folder of SUITE.log and SUITE.db", false, "results"},
                {"planners", "LIST", "planner suites: planners", false,
                 "RRTstar,InformedRRTstar,BITstar,ABITstar,AITstar,KEF"},
                {"objectives", "LIST", "planner suites: energy, length", false, "energy,length"},
                {"heuristics", "LIST",
                 "planner suites: heuristics of the energy objective, admissible and field (fast "
                 "marching in 2-D, a neural model in 7-D)",
                 false, "admissible,field"},
                {"queries", "N", "planner suites: use the first N queries only (0: all)", false, "0"},
                {"field-grid", "N", "planner suites: fast-marching nodes per joint (2-D)", false, "201"},
                {"reference-grid", "N", "planner suites: nodes per joint of the 2-D reference geodesic (0: none)",
                 false, "801"},
                {"refine", "SECONDS",
                 "planner suites: refine every valid solution with MetricPathRefiner for SECONDS after its "
                 "run (0: no refinement)",
                 false, "0"},
                {"model", "FILE|NAME",
                 "planner suites: neural model of the 7-D field heuristic, a file or a shipped model's "
                 "name (default: models/ROBOT.kefnn when shipped)"},
            };
        }

        /** The names of plannerSuiteOptionSpecs(). */
        std::vector<std::string> plannerSuiteOptions()
        {
            std::vector<std::string> names;
            for (const OptionSpec &spec : plannerSuiteOptionSpecs())
            {
                names.push_back(spec.name);
            }
            return names;
        }

        /** \throws UsageError naming the first of \p names given in \p args: it does not apply to \p suite. */
        void rejectOptions(const ParsedArgs &args, const std::vector<std::string> &names, const std::string &suite,
                           const std::string &whose)
        {
            for (const std::string &name : names)
            {
                if (args.has(name))
                {
                    throw UsageError("--" + name + ": does not apply to suite '" + suite + "'; it is an option of " +
                                     whose);
                }
            }
        }

        /** `kef bench SUITE`: an OMPL benchmark suite, its log and SQLite database. */
        int benchSuite(const std::string &name, const ParsedArgs &args, std::ostream &out)
        {
            namespace kg = ompl_kef::geometric;
            kg::BenchmarkSuiteOptions options;
            options.runs = countOption(args, "runs", 1, 100000);
            options.time = timeOption(args, "time");
            options.planners = splitCommaList(args.value("planners"), "--planners", "comma-separated names", true);
            options.objectives =
                splitCommaList(args.value("objectives"), "--objectives", "comma-separated names", true);
            options.heuristics =
                splitCommaList(args.value("heuristics"), "--heuristics", "comma-separated names", true);
            options.maxQueries = countOption(args, "queries", 0, 100000);
            options.fieldGrid = countOption(args, "field-grid", 3, 2001);
            const unsigned int referenceGrid = countOption(args, "reference-grid", 0, 4001);
            if (referenceGrid > 0 && referenceGrid < 3)
            {
                throw UsageError("--reference-grid " + args.value("reference-grid") + ": expected 0 or at least 3");
            }
            options.referenceGrid = referenceGrid;
            if (args.has("model"))
            {
                options.neuralModel = neuralModelPath(args.value("model"));  // a file or a shipped model's name
            }
            options.refine = timeOption(args, "refine", true);
            const unsigned int seed = countOption(args, "seed", 1, 4294967295u);
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            const kg::BenchmarkSuite suite = kg::benchmarkSuite(name);
            {
                std::vector<std::string> skipped;
                kg::benchmarkConfigurations(suite, options, skipped);  // unknown planner, objective or heuristic
            }
            // Looked up now: a missing script is reported before the (possibly long) run, not after it.
            const std::string script = statisticsScript();
            const std::filesystem::path dir(args.value("out"));
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec || !std::filesystem::is_directory(dir))
            {
                throw ompl_kef::Exception("--out '" + dir.string() + "'", "cannot be created as a directory");
            }
            const std::string logFile = (dir / (name + ".log")).string();
            const std::string dbFile = (dir / (name + ".db")).string();

            const auto t0 = std::chrono::steady_clock::now();
            options.progress = [](const std::string &line) { std::cerr << line << std::endl; };
            const kg::BenchmarkSuiteResult result = kg::runBenchmarkSuite(suite, options);
            kg::writeBenchmarkLog(result, logFile);

            std::filesystem::remove(dbFile, ec);
            const std::string command =
                shellQuoted(script) + " " + shellQuoted(logFile) + " -d " + shellQuoted(dbFile) + " 1>&2";
            if (std::system(command.c_str()) != 0 || !std::filesystem::exists(dbFile))
            {
                throw ompl_kef::Exception(script, "failed to turn " + logFile + " into " + dbFile);
            }
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

            std::vector<JsonObject> configs;
            if (!args.has("json"))
            {
                out << suite.name << ": " << suite.description << "; " << result.experiment.runCount / options.runs
                    << " of " << suite.queries.size() << " queries\n";
                for (const std::string &s : result.skipped)
                {
                    out << "skipped: " << s << "\n";
                }
                out << std::left << std::setw(34) << "configuration" << std::right << std::setw(6) << "runs"
                    << std::setw(7) << "valid" << std::setw(13) << "metric_len" << std::setw(13) << "joint_len"
                    << std::setw(12) << "first_s" << std::setw(10) << "gap_%" << std::setw(11) << "/straight"
                    << std::setw(12) << "refined" << std::setw(10) << "rgap_%"
                    << "   (medians; gap_%: to the reference geodesic, rgap_%: refined path to it)\n";
            }
            for (const auto &planner : result.experiment.planners)
            {
                std::vector<double> metric, joint, first, gap, overStraight, refined, refinedGap;
                unsigned long valid = 0;
                for (const auto &run : planner.runs)
                {
                    // Figures of exact solutions only: an approximate one (a path towards the goal) is no
                    // solution of the query, and a run without one counts as infinitely long (and late).
                    const bool exact = runValue(run, "exact solution BOOLEAN") == 1.0;
                    const double inf = std::numeric_limits<double>::infinity();
                    const double m = exact ? runValue(run, "metric length REAL") : inf;
                    metric.push_back(m);
                    joint.push_back(exact ? runValue(run, "joint length REAL") : inf);
                    refined.push_back(exact ? runValue(run, "refined metric length REAL")
                                            : (options.refine > 0.0 ? inf : std::nan("")));
                    first.push_back(exact ? runValue(run, "first solution time REAL") : inf);
                    gap.push_back(100.0 * (m / runValue(run, "reference metric length REAL") - 1.0));
                    refinedGap.push_back(100.0 *
                                         (refined.back() / runValue(run, "reference metric length REAL") - 1.0));
                    overStraight.push_back(m / runValue(run, "straight metric length REAL"));
                    valid += exact && runValue(run, "valid BOOLEAN") == 1.0 ? 1 : 0;
                }
                const std::string configName = planner.name.substr(planner.name.find('_') + 1);
                JsonObject c;
                c.add("name", configName)
                    .add("runs", static_cast<unsigned long>(planner.runs.size()))
                    .add("valid", valid)
                    .add("median_metric_length", median(metric))
                    .add("median_joint_length", median(joint))
                    .add("median_first_solution_time_s", median(first))
                    .add("median_reference_gap_percent", median(gap))
                    .add("median_over_straight", median(overStraight))
                    .add("median_refined_metric_length", median(refined))
                    .add("median_refined_reference_gap_percent", median(refinedGap));
                configs.push_back(c);
                if (!args.has("json"))
                {
                    out << std::left << std::setw(34) << configName << std::right << std::setw(6) << planner.runs.size()
                        << std::setw(7) << valid << std::setprecision(6) << std::setw(13) << median(metric)
                        << std::setw(13) << median(joint) << std::setw(12) << std::setprecision(4) << median(first)
                        << std::setw(10) << std::setprecision(3) << median(gap) << std::setw(11) << std::setprecision(4)
                        << median(overStraight) << std::setw(12) << std::setprecision(6) << median(refined)
                        << std::setw(10) << std::setprecision(3) << median(refinedGap) << "\n";
                }
            }
            if (args.has("json"))
            {
                std::vector<JsonObject> skipped;
                for (const std::string &s : result.skipped)
                {
                    skipped.push_back(JsonObject().add("reason", s));
                }
                JsonObject json;
                json.add("suite", suite.name)
                    .add("robot", suite.robotName)
                    .add("queries", static_cast<unsigned long>(result.experiment.runCount / options.runs))
                    .add("runs", options.runs)
                    .add("time_s", options.time)
                    .add("log", logFile)
                    .add("db", dbFile)
                    .add("elapsed_s", elapsed)
                    .add("skipped", skipped)
                    .add("configurations", configs);
                out << json.str() << "\n";
            }
            else
            {
                out << "log " << logFile << ", database " << dbFile << " (" << std::setprecision(4) << elapsed
                    << " s)\n";
            }
            return EXIT_OK;
        }
    }  // namespace

    std::vector<std::string> benchSuites()
    {
        std::vector<std::string> names{"collision"};
        for (const std::string &s : ompl_kef::geometric::benchmarkSuiteNames())
        {
            names.push_back(s);
        }
        return names;
    }

    Command makeBenchCommand()
    {
        Command c;
        c.name = "bench";
        c.summary =
            "Run a benchmark suite: 'kef bench SUITE [options]'. collision: validity checks per second of --robot in "
            "--scene over uniformly random configurations, one thread. planar2_free, planar2_obstacles, "
            "planar2_narrow, "
            "franka_free, franka_table, franka_shelf: OMPL planner benchmarks (ompl::tools::Benchmark) over the "
            "suite's fixed queries, written to DIR/SUITE.log and, by ompl_benchmark_statistics, DIR/SUITE.db (Planner "
            "Arena's SQLite schema); progress on stderr. 'kef bench --list' lists the suites.";
        c.options = {{"suite", "NAME", "the suite (also the first word after 'bench')"},
                     {"list", "", "list the suites and exit"}};
        const std::vector<OptionSpec> robot = robotOptionSpecs();
        for (OptionSpec s : robot)
        {
            s.required = false;  // --robot is required by the suites that need it, not by --list
            c.options.push_back(s);
        }
        c.options.push_back(sceneOptionSpec());
        for (const OptionSpec &s : collisionOptionSpecs())
        {
            c.options.push_back(s);
        }
        c.options.push_back({"samples", "N", "collision: random configurations", false, "10000"});
        c.options.push_back({"seed", "N", "random seed", false, "1"});
        for (const OptionSpec &spec : plannerSuiteOptionSpecs())
        {
            c.options.push_back(spec);
        }
        c.options.push_back(
            {"json", "",
             "print one JSON object; collision: {suite, robot, scene, samples, seconds, checks_per_s, "
             "us_per_check, colliding_fraction}; planner suites: {suite, robot, queries, runs, time_s, "
             "log, db, elapsed_s, skipped: [{reason}], configurations: [{name, runs, valid (exact and valid), "
             "median_metric_length, median_joint_length, median_first_solution_time_s, "
             "median_reference_gap_percent, median_over_straight, median_refined_metric_length, "
             "median_refined_reference_gap_percent}]}"});
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            if (args.has("list"))
            {
                for (const std::string &s : benchSuites())
                {
                    out << s << "\n";
                }
                return EXIT_OK;
            }
            const std::string suite = args.value("suite");
            if (suite == "collision")
            {
                rejectOptions(args, plannerSuiteOptions(), suite, "the planner suites");
                if (!args.has("robot"))
                {
                    throw UsageError("missing required option --robot NAME|FILE");
                }
                return benchCollision(args, out);
            }
            const auto suites = ompl_kef::geometric::benchmarkSuiteNames();
            if (std::find(suites.begin(), suites.end(), suite) != suites.end())
            {
                // A planner suite fixes its robot, scene and queries.
                rejectOptions(args, collisionOnlyOptions(), suite, "'kef bench collision'");
                return benchSuite(suite, args, out);
            }
            std::string names;
            for (const std::string &s : benchSuites())
            {
                names += (names.empty() ? "" : ", ") + s;
            }
            throw UsageError(suite.empty() ? "which suite? expected 'kef bench SUITE' with SUITE one of: " + names
                                           : "unknown suite '" + suite + "'; expected one of: " + names);
        };
        return c;
    }
}  // namespace kef
