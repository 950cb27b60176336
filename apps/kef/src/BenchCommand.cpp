/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/planners/GoalChoice.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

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
#include <regex>
#include <sstream>

#include "Command.h"
#include "NeuralModels.h"
#include "Report.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    namespace
    {
        /** `kef bench collision`: validity checks per second on uniformly random configurations. */
        int benchCollision(const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = loadRobotFromArgs(args);
            const auto checker = loadCollisionFromArgs(args, robot);
            const auto samples = static_cast<std::size_t>(args.integer("samples"));
            std::mt19937_64 rng(args.integer("seed"));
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
            const double usPerCheck = 1e6 * seconds / static_cast<double>(samples);
            Report report(22);
            report.json("suite", "collision")
                .add("robot", robot->name(), "robot", robot->name())
                .json("scene", args.has("scene") ? args.value("scene") : std::string())
                .add("samples", static_cast<unsigned long>(samples), "samples", std::to_string(samples))
                .json("seconds", seconds)
                .add("checks_per_s", rate, "checks per second", numberText(rate, 6))
                .add("us_per_check", usPerCheck, "us per check", numberText(usPerCheck, 6))
                .add("colliding_fraction", fraction, "colliding fraction", numberText(fraction, 6));
            report.print(out, args.has("json"));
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
            \throws ompl_kef::util::Exception when there is none (looked up before a suite runs, not after). */
        std::string statisticsScript()
        {
            if (const char *env = std::getenv("OMPL_BENCHMARK_STATISTICS"))
            {
                if (!std::filesystem::exists(env))
                {
                    throw ompl_kef::util::Exception(
                        "OMPL_BENCHMARK_STATISTICS '" + std::string(env) + "'",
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
            throw ompl_kef::util::Exception("ompl_benchmark_statistics",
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
                {"runs", "N", "planner suites: runs per query and configuration", false, "1", integerIn(1, 100000)},
                {"time", "SECONDS", "planner suites: planning time per run (at most 1000000)", false, "1",
                 timeSeconds()},
                {"out", "DIR", "planner suites: folder of SUITE.log and SUITE.db", false, "results"},
                {"planners", "LIST", "planner suites: planners", false,
                 "RRTstar,InformedRRTstar,BITstar,ABITstar,AITstar,KEF"},
                {"objectives", "LIST",
                 "planner suites: energy, length, and the stock OMPL baselines stock-energy (a plain kinetic-energy "
                 "objective with OMPL's defaults) and stock-length (OMPL's PathLengthOptimizationObjective), each run "
                 "with heuristic none",
                 false, "energy,length"},
                {"heuristics", "LIST",
                 "planner suites: heuristics of the energy objective, admissible and field (fast "
                 "marching in 2-D, a neural model in 7-D)",
                 false, "admissible,field"},
                {"queries", "N", "planner suites: use the first N queries only (0: all)", false, "0",
                 integerIn(0, 100000)},
                {"field-grid", "N",
                 "planner suites: fast-marching nodes per joint of the 2-D field (--heuristics field, KEF)", false,
                 "201", integerIn(3, 2001)},
                {"reference-grid", "N", "planner suites: nodes per joint of the 2-D reference geodesic (0: none)",
                 false, "801", integerIn(0, 4001)},
                {"refine", "SECONDS",
                 "planner suites: refine every valid solution with MetricPathRefiner for SECONDS after its "
                 "run (0: no refinement)",
                 false, "0", timeSeconds(true)},
                {"refine-candidates", "K",
                 "planner suites: with --refine, refine up to K distinct candidate paths of each run (its new best "
                 "solutions, its solution, the straight line and, in field configurations on a neural field, the "
                 "field's repaired flow) in the --refine budget and keep the best",
                 false, "1", integerIn(1, 1000)},
                {"model", "FILE|NAME",
                 "planner suites: neural model of the 7-D field heuristic, a file or a shipped model's "
                 "name (default: models/ROBOT.kefnn when shipped)"},
                {"goal-choices", "LIST",
                 "planner suites with pose goals (franka_pick): how each planner's goal configuration is chosen among "
                 "the pose's collision-free IK solutions, first, nearest (in joint space to the start) and energy "
                 "(energy-aware IK under the neural model), each a configuration",
                 false, "first,nearest,energy"},
                {"goal-candidates", "K",
                 "planner suites with pose goals: distinct IK solutions the goal choices nearest and energy choose "
                 "among",
                 false, "8", integerIn(1, 1000)},
                {"shard", "I/N",
                 "planner suites: run shard I of N (1 <= I <= N) of the (query, run) pairs, pair number "
                 "query * runs + run modulo N = I - 1, with the seeds of an unsharded run; logs "
                 "DIR/SUITE/query_K.shard_I_of_N.log, merged by 'kef bench merge'"},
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

        /** --shard I/N into \p options. \throws UsageError unless I and N are integers with 1 <= I <= N. */
        void readShard(const std::string &text, ompl_kef::catalogue::BenchmarkSuiteOptions &options)
        {
            const std::regex shape("([0-9]{1,9})/([0-9]{1,9})");
            std::smatch m;
            if (!std::regex_match(text, m, shape))
            {
                throw UsageError("--shard " + text + ": expected I/N, two integers (shard I of N)");
            }
            options.shardIndex = static_cast<unsigned int>(std::stoul(m[1]));
            options.shardCount = static_cast<unsigned int>(std::stoul(m[2]));
            if (options.shardCount == 0 || options.shardIndex == 0 || options.shardIndex > options.shardCount)
            {
                throw UsageError("--shard " + text + ": expected I/N with N >= 1 and 1 <= I <= N");
            }
        }

        /** Refuses, naming the option, a planner, objective, heuristic or goal choice of \p options that is unknown,
            and the options of \p args that none of the selected configurations would use. */
        void checkSuiteSelection(const ParsedArgs &args, const ompl_kef::catalogue::BenchmarkSuiteOptions &options)
        {
            namespace kg = ompl_kef::catalogue;
            for (const std::string &p : options.planners)
            {
                requireKnownName(p, kg::plannerNames(), "--planners");
            }
            for (const std::string &o : options.objectives)
            {
                requireKnownName(o, kg::objectiveNames(), "--objectives");
            }
            for (const std::string &h : options.heuristics)
            {
                if (h == "none")
                {
                    throw UsageError(
                        "--heuristics 'none': expected admissible or field (the heuristics of the energy "
                        "objective; the stock objectives always run with OMPL's own, none)");
                }
                requireKnownName(h, {"admissible", "field"}, "--heuristics");
            }
            for (const std::string &g : options.goalChoices)
            {
                requireKnownName(g, ompl_kef::planners::goalChoiceNames(), "--goal-choices");
            }
            const bool energy = std::count(options.objectives.begin(), options.objectives.end(), "energy") > 0;
            refuseOptionsThatDoNotApply(args, {"heuristics"}, energy,
                                        "applies to --objectives energy only (the others have no heuristic to choose)");
            // KEF's configuration is the energy objective with the field, whatever --heuristics.
            const bool field =
                energy && (std::count(options.heuristics.begin(), options.heuristics.end(), "field") > 0 ||
                           std::count(options.planners.begin(), options.planners.end(), "KEF") > 0);
            refuseOptionsThatDoNotApply(args, {"field-grid"}, field,
                                        "applies with --objectives energy and --heuristics field or --planners KEF "
                                        "only");
            refuseOptionsThatDoNotApply(args, {"goal-candidates"},
                                        options.goalChoices != std::vector<std::string>{"first"},
                                        "applies with --goal-choices nearest or energy only");
        }

        /** The options of a planner suite, each read and checked on its own (checkSuiteSelection() checks them
            together). */
        ompl_kef::catalogue::BenchmarkSuiteOptions readSuiteOptions(const ParsedArgs &args)
        {
            ompl_kef::catalogue::BenchmarkSuiteOptions options;
            options.runs = args.count("runs");
            options.time = args.real("time");
            options.planners = splitCommaList(args.value("planners"), "--planners", "comma-separated names", true);
            options.objectives =
                splitCommaList(args.value("objectives"), "--objectives", "comma-separated names", true);
            options.heuristics =
                splitCommaList(args.value("heuristics"), "--heuristics", "comma-separated names", true);
            options.maxQueries = args.count("queries");
            options.fieldGrid = args.count("field-grid");
            const unsigned int referenceGrid = args.count("reference-grid");
            if (referenceGrid > 0 && referenceGrid < 3)
            {
                throw UsageError("--reference-grid " + args.value("reference-grid") + ": expected 0 or at least 3");
            }
            options.referenceGrid = referenceGrid;
            if (args.has("model"))
            {
                options.neuralModel = neuralModelPath(args.value("model"));  // a file or a shipped model's name
            }
            options.refine = args.real("refine");
            options.refineCandidates = args.count("refine-candidates");
            refuseOptionsThatDoNotApply(args, {"refine-candidates"}, options.refine > 0.0,
                                        "applies with --refine SECONDS > 0; expected --refine too");
            options.goalChoices =
                splitCommaList(args.value("goal-choices"), "--goal-choices", "comma-separated names", true);
            options.goalCandidates = args.count("goal-candidates");
            if (args.has("shard"))
            {
                readShard(args.value("shard"), options);
            }
            return options;
        }

        /** --seed of a planner suite: ompl::RNG takes no seed 0. */
        unsigned int suiteSeed(const ParsedArgs &args)
        {
            return static_cast<unsigned int>(args.integer("seed", integerIn(1, 4294967295u)));
        }

        /** The folder of --out, created. \throws ompl_kef::util::Exception when it cannot be. */
        std::filesystem::path suiteOutputFolder(const ParsedArgs &args)
        {
            const std::filesystem::path dir(args.value("out"));
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec || !std::filesystem::is_directory(dir))
            {
                throw ompl_kef::util::Exception("--out '" + dir.string() + "'", "cannot be created as a directory");
            }
            return dir;
        }

        /** Turns \p logFiles (one experiment each) into the SQLite database \p dbFile with \p script
            (ompl_benchmark_statistics). \throws ompl_kef::util::Exception when it fails. */
        void writeBenchmarkDatabase(const std::string &script, const std::vector<std::string> &logFiles,
                                    const std::string &dbFile)
        {
            std::error_code ec;
            std::filesystem::remove(dbFile, ec);
            std::string command = shellQuoted(script);
            for (const std::string &log : logFiles)
            {
                command += " " + shellQuoted(log);
            }
            command += " -d " + shellQuoted(dbFile) + " 1>&2";
            if (std::system(command.c_str()) != 0 || !std::filesystem::exists(dbFile))
            {
                throw ompl_kef::util::Exception(script, "failed to turn the logs of " + dbFile + " into it");
            }
        }

        /** Writes every experiment of \p experiments (named SUITE/query_K) to DIR/SUITE/query_K\p suffix.log and
            returns the files. \throws ompl_kef::util::Exception when the folder cannot be made. */
        std::vector<std::string> writeQueryLogs(
            const std::vector<ompl::tools::Benchmark::CompleteExperiment> &experiments, const std::string &folder,
            const std::string &suffix)
        {
            std::error_code ec;
            std::filesystem::create_directories(folder, ec);
            if (ec || !std::filesystem::is_directory(folder))
            {
                throw ompl_kef::util::Exception("log folder '" + folder + "'", "cannot be created as a directory");
            }
            std::vector<std::string> files;
            for (const auto &e : experiments)
            {
                const std::string name = e.name.substr(e.name.find('/') + 1);
                files.push_back((std::filesystem::path(folder) / (name + suffix + ".log")).string());
                ompl_kef::catalogue::writeExperimentLog(e, files.back());
            }
            return files;
        }

        /** The medians of one planner configuration's runs. */
        struct ConfigurationFigures
        {
            std::string name;
            unsigned long runs{0}, valid{0};
            double metric{0.0}, joint{0.0}, first{0.0}, gap{0.0}, overStraight{0.0}, refined{0.0}, refinedGap{0.0};
        };

        ConfigurationFigures configurationFigures(const ompl::tools::Benchmark::PlannerExperiment &planner,
                                                  double refine)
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
                                        : (refine > 0.0 ? inf : std::nan("")));
                first.push_back(exact ? runValue(run, "first solution time REAL") : inf);
                gap.push_back(100.0 * (m / runValue(run, "reference metric length REAL") - 1.0));
                refinedGap.push_back(100.0 * (refined.back() / runValue(run, "reference metric length REAL") - 1.0));
                overStraight.push_back(m / runValue(run, "straight metric length REAL"));
                valid += exact && runValue(run, "valid BOOLEAN") == 1.0 ? 1 : 0;
            }
            return {planner.name.substr(planner.name.find('_') + 1),
                    static_cast<unsigned long>(planner.runs.size()),
                    valid,
                    median(metric),
                    median(joint),
                    median(first),
                    median(gap),
                    median(overStraight),
                    median(refined),
                    median(refinedGap)};
        }

        JsonObject configurationJson(const ConfigurationFigures &c)
        {
            JsonObject o;
            o.add("name", c.name)
                .add("runs", c.runs)
                .add("valid", c.valid)
                .add("median_metric_length", c.metric)
                .add("median_joint_length", c.joint)
                .add("median_first_solution_time_s", c.first)
                .add("median_reference_gap_percent", c.gap)
                .add("median_over_straight", c.overStraight)
                .add("median_refined_metric_length", c.refined)
                .add("median_refined_reference_gap_percent", c.refinedGap);
            return o;
        }

        /** The column headers of the suite's table. */
        std::string configurationHeader()
        {
            std::ostringstream out;
            out << std::left << std::setw(34) << "configuration" << std::right << std::setw(6) << "runs" << std::setw(7)
                << "valid" << std::setw(13) << "metric_len" << std::setw(13) << "joint_len" << std::setw(12)
                << "first_s" << std::setw(10) << "gap_%" << std::setw(11) << "/straight" << std::setw(12) << "refined"
                << std::setw(10) << "rgap_%"
                << "   (medians; gap_%: to the reference geodesic, rgap_%: refined path to it)";
            return out.str();
        }

        /** One configuration's row of the suite's table. */
        std::string configurationRow(const ConfigurationFigures &c)
        {
            std::ostringstream out;
            out << std::left << std::setw(34) << c.name << std::right << std::setw(6) << c.runs << std::setw(7)
                << c.valid << std::setprecision(6) << std::setw(13) << c.metric << std::setw(13) << c.joint
                << std::setw(12) << std::setprecision(4) << c.first << std::setw(10) << std::setprecision(3) << c.gap
                << std::setw(11) << std::setprecision(4) << c.overStraight << std::setw(12) << std::setprecision(6)
                << c.refined << std::setw(10) << std::setprecision(3) << c.refinedGap;
            return out.str();
        }

        /** The runs of one configuration on a suite with pose goals that reached the pose (a valid exact path
            whose final pose is within the tolerances), and the median work (J) of their paths, refined ones
            where \p refine > 0 (a run without one counts as infinite). */
        JsonObject poseGoalFigures(const ompl::tools::Benchmark::PlannerExperiment &planner, double refine,
                                   std::string &line)
        {
            unsigned long reached = 0;
            std::vector<double> work;
            for (const auto &run : planner.runs)
            {
                reached += runValue(run, "pose reached BOOLEAN") == 1.0 ? 1 : 0;
                const double w = runValue(run, refine > 0.0 ? "refined work J REAL" : "work J REAL");
                work.push_back(std::isnan(w) ? std::numeric_limits<double>::infinity() : w);
            }
            const double medianWork = median(work);
            std::ostringstream out;
            out << planner.name.substr(planner.name.find('_') + 1) << ": pose reached " << reached << " of "
                << planner.runs.size() << ", median " << (refine > 0.0 ? "refined " : "") << "work "
                << std::setprecision(4) << medianWork << " J";
            line = out.str();
            JsonObject o;
            o.add("pose_reached", reached).add("median_work_J", medianWork);
            return o;
        }

        /** Where a suite's results went and how long it ran. */
        struct SuiteFiles
        {
            std::string logFolder, dbFile;
            double elapsed{0.0};
        };

        /** The result of a planner suite: the figures of every configuration, as JSON or a table. */
        Report suiteReport(const ompl_kef::catalogue::BenchmarkSuite &suite,
                           const ompl_kef::catalogue::BenchmarkSuiteOptions &options,
                           const ompl_kef::catalogue::BenchmarkSuiteResult &result, const SuiteFiles &files)
        {
            const auto queries = static_cast<unsigned long>(result.queryExperiments.size());
            Report report;
            const std::string shard = options.shardCount > 1 ? ", shard " + std::to_string(options.shardIndex) + "/" +
                                                                   std::to_string(options.shardCount)
                                                             : std::string();
            report.line(suite.name + ": " + suite.description + "; " + std::to_string(queries) + " of " +
                        std::to_string(suite.queries.size()) + " queries" + shard);
            std::vector<JsonObject> skipped;
            for (const std::string &s : result.skipped)
            {
                skipped.push_back(JsonObject().add("reason", s));
                report.line("skipped: " + s);
            }
            report.line(configurationHeader());
            std::vector<JsonObject> configs;
            std::vector<std::string> poseLines;
            for (const auto &planner : result.experiment.planners)
            {
                const ConfigurationFigures c = configurationFigures(planner, options.refine);
                configs.push_back(configurationJson(c));
                report.line(configurationRow(c));
                if (ompl_kef::catalogue::hasPoseGoals(suite))
                {
                    poseLines.emplace_back();
                    configs.back().add("pose_goal", poseGoalFigures(planner, options.refine, poseLines.back()));
                }
            }
            for (const std::string &line : poseLines)
            {
                report.line(line);
            }
            report.json("suite", suite.name)
                .json("robot", suite.robotName)
                .json("queries", queries)
                .json("runs", options.runs)
                .json("time_s", options.time)
                .json("log", files.logFolder)
                .json("db", files.dbFile)
                .json("elapsed_s", files.elapsed)
                .json("skipped", skipped)
                .json("configurations", configs)
                .line("logs " + files.logFolder + " (one experiment per query), database " + files.dbFile + " (" +
                      numberText(files.elapsed, 4) + " s)");
            return report;
        }

        /** \throws UsageError when the shard of \p options has no (query, run) pair of \p suite. */
        void requireShardRuns(const ompl_kef::catalogue::BenchmarkSuite &suite,
                              const ompl_kef::catalogue::BenchmarkSuiteOptions &options)
        {
            std::size_t queries = suite.queries.size();
            if (options.maxQueries > 0)
            {
                queries = std::min<std::size_t>(queries, options.maxQueries);
            }
            const std::size_t pairs = queries * options.runs;
            if (options.shardIndex > pairs)
            {
                throw UsageError("--shard " + std::to_string(options.shardIndex) + "/" +
                                 std::to_string(options.shardCount) + ": the shard has no run; the suite has " +
                                 std::to_string(pairs) + " (query, run) pairs, expected N <= " + std::to_string(pairs));
            }
        }

        /** `kef bench SUITE`: an OMPL benchmark suite, its logs (one per query) and SQLite database. */
        int benchSuite(const std::string &name, const ParsedArgs &args, std::ostream &out)
        {
            namespace kg = ompl_kef::catalogue;
            ompl_kef::catalogue::BenchmarkSuiteOptions options = readSuiteOptions(args);
            const unsigned int seed = suiteSeed(args);
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            const ompl_kef::catalogue::BenchmarkSuite suite = ompl_kef::catalogue::benchmarkSuite(name);
            if (!ompl_kef::catalogue::hasPoseGoals(suite))
            {
                rejectOptions(args, {"goal-choices", "goal-candidates"}, name, "the suites with pose goals");
            }
            checkSuiteSelection(args, options);
            {
                std::vector<std::string> skipped;
                // What the suite's configurations refuse beyond the names (checkSuiteSelection()).
                ompl_kef::catalogue::suiteRunConfigurations(suite, options, skipped);
            }
            // Looked up now: a missing script is reported before the (possibly long) run, not after it.
            const std::string script = statisticsScript();
            requireShardRuns(suite, options);
            const std::filesystem::path dir = suiteOutputFolder(args);
            const std::string suffix = options.shardCount > 1 ? ".shard_" + std::to_string(options.shardIndex) +
                                                                    "_of_" + std::to_string(options.shardCount)
                                                              : std::string();
            SuiteFiles files;
            files.logFolder = (dir / name).string();
            files.dbFile = (dir / (name + suffix + ".db")).string();

            const auto t0 = std::chrono::steady_clock::now();
            options.seed = seed;
            options.progress = [](const std::string &line) { std::cerr << line << std::endl; };
            const ompl_kef::catalogue::BenchmarkSuiteResult result =
                ompl_kef::catalogue::runBenchmarkSuite(suite, options);
            writeBenchmarkDatabase(script, writeQueryLogs(result.queryExperiments, files.logFolder, suffix),
                                   files.dbFile);
            files.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            suiteReport(suite, options, result, files).print(out, args.has("json"));
            return EXIT_OK;
        }
        /** The benchmark logs of --logs: its files, and the .log files under its folders (sorted).
            \throws ompl_kef::util::Exception on an entry that is neither, or when no log is found. */
        std::vector<std::string> mergeInputs(const ParsedArgs &args)
        {
            if (!args.has("logs"))
            {
                throw UsageError("merge: missing required option --logs LIST (the shards' logs or their folders)");
            }
            std::vector<std::string> files;
            for (const std::string &entry : splitCommaList(args.value("logs"), "--logs",
                                                           "comma-separated files or "
                                                           "folders",
                                                           true))
            {
                if (std::filesystem::is_directory(entry))
                {
                    std::vector<std::string> found;
                    for (const auto &f : std::filesystem::recursive_directory_iterator(entry))
                    {
                        if (f.is_regular_file() && f.path().extension() == ".log")
                        {
                            found.push_back(f.path().string());
                        }
                    }
                    std::sort(found.begin(), found.end());
                    files.insert(files.end(), found.begin(), found.end());
                }
                else if (std::filesystem::is_regular_file(entry))
                {
                    files.push_back(entry);
                }
                else
                {
                    throw ompl_kef::util::Exception("--logs '" + entry + "'",
                                                    "no such file or folder; expected benchmark logs of `kef bench "
                                                    "SUITE --shard I/N` or folders of them");
                }
            }
            if (files.empty())
            {
                throw ompl_kef::util::Exception("--logs '" + args.value("logs") + "'",
                                                "holds no .log file; expected the shards' logs");
            }
            return files;
        }

        /** `kef bench merge --logs LIST --out DIR`: the shards' logs as the logs and database of one unsharded
            run, DIR/SUITE/query_K.log and DIR/SUITE.db. */
        int benchMerge(const ParsedArgs &args, std::ostream &out)
        {
            const std::string script = statisticsScript();
            const std::vector<std::string> inputs = mergeInputs(args);
            std::vector<ompl::tools::Benchmark::CompleteExperiment> experiments;
            for (const std::string &file : inputs)
            {
                experiments.push_back(ompl_kef::catalogue::readExperimentLog(file));
            }
            const auto merged = ompl_kef::catalogue::mergeShardExperiments(experiments, inputs);
            const std::string missing = ompl_kef::catalogue::missingShardRuns(merged);
            if (!missing.empty())
            {
                throw UsageError("--logs: " + missing + "; expected the logs of every shard of one suite run");
            }
            const std::string suite = ompl_kef::catalogue::experimentSuite(merged.front().name);
            const std::filesystem::path dir = suiteOutputFolder(args);
            const std::string db = (dir / (suite + ".db")).string();
            writeBenchmarkDatabase(script, writeQueryLogs(merged, (dir / suite).string(), ""), db);
            unsigned long runs = 0;
            for (const auto &e : merged)
            {
                for (const auto &p : e.planners)
                {
                    runs += static_cast<unsigned long>(p.runs.size());
                }
            }
            Report report;
            report.json("suite", suite)
                .json("logs_read", static_cast<unsigned long>(inputs.size()))
                .json("experiments", static_cast<unsigned long>(merged.size()))
                .json("runs", runs)
                .json("log", (dir / suite).string())
                .json("db", db)
                .line(suite + ": " + std::to_string(inputs.size()) + " logs merged into " +
                      std::to_string(merged.size()) + " experiments, " + std::to_string(runs) + " runs; logs " +
                      (dir / suite).string() + ", database " + db);
            report.print(out, args.has("json"));
            return EXIT_OK;
        }

        /** The options of `kef bench merge` alone. */
        std::vector<std::string> mergeOnlyOptions()
        {
            return {"logs"};
        }

        /** The options that `kef bench merge` refuses: those of the suites, but --out and --json. */
        std::vector<std::string> notMergeOptions()
        {
            std::vector<std::string> names = collisionOnlyOptions();
            for (const std::string &n : plannerSuiteOptions())
            {
                if (n != "out")
                {
                    names.push_back(n);
                }
            }
            names.push_back("seed");
            return names;
        }

        /** `kef bench`: --list, merge, the collision suite or a planner suite. */
        int runBench(const ParsedArgs &args, std::ostream &out)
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
            if (suite == "merge")
            {
                rejectOptions(args, notMergeOptions(), suite, "the suites, not of 'kef bench merge'");
                return benchMerge(args, out);
            }
            rejectOptions(args, mergeOnlyOptions(), suite, "'kef bench merge'");
            if (suite == "collision")
            {
                rejectOptions(args, plannerSuiteOptions(), suite, "the planner suites");
                if (!args.has("robot"))
                {
                    throw UsageError("missing required option --robot NAME|FILE");
                }
                return benchCollision(args, out);
            }
            const auto suites = ompl_kef::catalogue::benchmarkSuiteNames();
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
        }
    }  // namespace

    std::vector<std::string> benchSuites()
    {
        std::vector<std::string> names{"collision"};
        for (const std::string &s : ompl_kef::catalogue::benchmarkSuiteNames())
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
            "franka_free, franka_table, franka_shelf, franka_tabletop, franka_pick: OMPL planner benchmarks "
            "(ompl::tools::Benchmark) over the suite's fixed queries (franka_pick: to hand poses, each planner once "
            "per --goal-choices), one experiment SUITE/query_K per query, written "
            "to DIR/SUITE/query_K.log and, by ompl_benchmark_statistics, DIR/SUITE.db (Planner Arena's SQLite "
            "schema); progress on stderr. --shard I/N runs a slice of the runs; 'kef bench merge --logs LIST --out "
            "DIR' merges the shards' logs into the logs and database of one unsharded run. 'kef bench --list' lists "
            "the suites.";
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
        c.options.push_back(
            {"samples", "N", "collision: random configurations", false, "10000", integerIn(1, 100000000)});
        c.options.push_back({"logs", "LIST",
                             "merge: the shards' logs (comma-separated files, or folders searched for .log files), "
                             "written as DIR/SUITE/query_K.log and DIR/SUITE.db of --out DIR"});
        // Planner suites take no seed 0 (suiteSeed()).
        c.options.push_back({"seed", "N", "random seed", false, "1", integerIn(0, 4294967295u)});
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
             "median_refined_reference_gap_percent, and in suites with pose goals pose_goal: {pose_reached, "
             "median_work_J}}]}; merge: {suite, logs_read, experiments, runs, log, db}"});
        c.run = runBench;
        return c;
    }
}  // namespace kef
