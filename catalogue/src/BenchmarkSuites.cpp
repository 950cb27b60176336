/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/planners/BenchmarkProperties.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <sstream>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            bool contains(const std::vector<std::string> &v, const std::string &x)
            {
                return std::find(v.begin(), v.end(), x) != v.end();
            }

            /** The suite's robot, scene and collision checker. */
            BenchmarkSuite loadSuiteProblem(const std::string &name, const std::string &robot, const std::string &scene,
                                            const std::string &description)
            {
                BenchmarkSuite s;
                s.name = name;
                s.description = description;
                s.robotName = robot;
                s.robot = catalogue::loadRobot(robot);
                collision::Scene sc;
                if (!scene.empty())
                {
                    s.sceneFile = util::findDataFile("benchmarks/scenes/" + scene);
                    sc = collision::loadScene(s.sceneFile);
                    collision::checkSceneForRobot(sc, *s.robot);
                }
                s.collision = catalogue::makeCollisionChecker(robot, s.robot, sc);
                return s;
            }

            void requireCollisionFree(const BenchmarkSuite &s)
            {
                auto data = s.collision->createData();
                for (std::size_t i = 0; i < s.queries.size(); ++i)
                {
                    for (const Eigen::VectorXd *q : {&s.queries[i].start, &s.queries[i].goal})
                    {
                        collision::CollisionReport report;
                        if (s.collision->isColliding(*data, *q, &report))
                        {
                            throw util::Exception("benchmark suite '" + s.name + "'",
                                                  "query " + std::to_string(i) +
                                                      (q == &s.queries[i].start ? " start" : " goal") +
                                                      " is in collision; expected collision-free queries");
                        }
                    }
                }
            }

            /** FRANKA_QUERY_COUNT collision-free pairs, uniform FRANKA_QUERY_MARGIN inside the joint limits.
                mt19937_64's output is fixed by the C++ standard; the uniform map is ours (53 bits), so the pairs
                are the same with every standard library. */
            void addRandomQueries(BenchmarkSuite &s)
            {
                std::mt19937_64 rng(FRANKA_QUERY_SEED);
                auto data = s.collision->createData();
                const Eigen::VectorXd lower = s.robot->lowerBounds().array() + FRANKA_QUERY_MARGIN;
                const Eigen::VectorXd upper = s.robot->upperBounds().array() - FRANKA_QUERY_MARGIN;
                auto sample = [&]()
                {
                    for (int attempt = 0; attempt < 100000; ++attempt)
                    {
                        const Eigen::VectorXd q = util::uniformInBox(rng, lower, upper);
                        if (!s.collision->isColliding(*data, q))
                        {
                            return q;
                        }
                    }
                    throw util::Exception("benchmark suite '" + s.name + "'",
                                          "no collision-free configuration in 100000 samples");
                };
                for (unsigned int i = 0; i < FRANKA_QUERY_COUNT; ++i)
                {
                    BenchmarkQuery query;
                    query.start = sample();
                    query.goal = sample();
                    s.queries.push_back(query);
                }
            }

            /** The fields of one query: heuristic, the KEF planner's goal field, and their solve time. */
            struct QueryFields
            {
                base::FieldHeuristicPtr heuristic;
                field::GridFieldPtr kefField;
                double seconds{0.0};
                double reference{std::numeric_limits<double>::quiet_NaN()};
                /** Whether the 7-D reference was attempted (it stays NaN when the straight line is invalid). */
                bool referenceTried{false};
            };

            /** One run's cost-over-time trace, filled by the intermediate-solution callback. */
            struct RunTrace
            {
                Clock::time_point start;
                std::vector<std::pair<double, double>> points;  // (seconds, metric length)
            };

            /** Benchmark with access to its experiment, to merge the per-query experiments into one log. */
            class SuiteBenchmark : public ompl::tools::Benchmark
            {
            public:
                SuiteBenchmark(ompl::geometric::SimpleSetup &setup, const CompleteExperiment &experiment)
                    : Benchmark(setup, experiment.name)
                {
                    exp_ = experiment;
                }
            };

            /** Progress rows of one run with "best metric length REAL" added from its trace; a planner without
                progress properties (KEF) gets rows at the trace's points and at the end. */
            ompl::tools::Benchmark::RunProgressData withMetricProgress(ompl::tools::Benchmark::RunProgressData rows,
                                                                       const RunTrace &trace, double runTime)
            {
                const auto bestAt = [&trace](double t)
                {
                    // The metric length of the planner's best path by then: its latest reported solution (under
                    // the length objective a better path can have a larger metric length).
                    double latest = std::numeric_limits<double>::infinity();
                    for (const auto &p : trace.points)
                    {
                        if (p.first <= t)
                        {
                            latest = p.second;
                        }
                    }
                    return latest;
                };
                if (rows.empty())
                {
                    std::vector<double> times{0.0};
                    for (const auto &p : trace.points)
                    {
                        times.push_back(p.first);
                    }
                    times.push_back(std::max(runTime, times.back()));
                    times.erase(std::unique(times.begin(), times.end()), times.end());
                    for (double t : times)
                    {
                        rows.push_back({{"time REAL", robots::formatDouble(t)}});
                    }
                }
                for (auto &row : rows)
                {
                    const auto it = row.find("time REAL");
                    const double t = it == row.end() ? 0.0 : std::atof(it->second.c_str());
                    row["best metric length REAL"] = robots::formatDouble(bestAt(t));
                }
                return rows;
            }
            /** Whether \p suite's field is a neural model: one is given, or the robot has more than 3 joints. */
            bool usesNeuralField(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                return !options.neuralModel.empty() || suite.robot->dimension() > 3;
            }

            /** The neural model file of \p suite's field heuristic, empty when there is none. */
            std::string neuralModelPath(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                if (!options.neuralModel.empty())
                {
                    return std::filesystem::exists(options.neuralModel) ? options.neuralModel : std::string();
                }
                try
                {
                    return util::findDataFile(shippedNeuralModelFile(suite.robotName));
                }
                catch (const util::Exception &)
                {
                    return "";
                }
            }
        }  // namespace

        namespace
        {
            /** The franka_tabletop queries between four poses a user would use (hand TCP positions in the base
                frame): ready (0.31, 0, 0.49), hand down; over the table on the left (0.45, 0.35, 0.15), hand down;
                over the box on the right (0.40, -0.45, 0.32), hand down; into the shelf's lower compartment
                (0.73, 0, 0.47), hand pointing forward 16 degrees down. */
            std::vector<BenchmarkQuery> tabletopQueries()
            {
                using V = Eigen::Matrix<double, 7, 1>;
                const V ready = (V() << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
                const V table = (V() << 0.661, 0.317, 0, -2.146, 0, 2.463, 0.785).finished();
                const V box = (V() << -0.844, 0.168, 0, -1.872, 0, 2.041, 0.785).finished();
                const V shelf = (V() << 0, 0.238, 0, -2.016, 0, 3.552, 0.785).finished();
                return {{ready, shelf}, {ready, table}, {ready, box}, {table, shelf}, {box, shelf}, {table, box}};
            }
        }  // namespace

        std::vector<std::string> benchmarkSuiteNames()
        {
            return {"planar2_free", "planar2_obstacles", "planar2_narrow", "franka_free",
                    "franka_table", "franka_shelf",      "franka_tabletop"};
        }

        BenchmarkSuite benchmarkSuite(const std::string &name)
        {
            BenchmarkSuite s;
            const BenchmarkQuery paperQuery{Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
            if (name == "planar2_free")
            {
                s = loadSuiteProblem(name, "planar2", "", "planar2, self-collision only, the KEF paper's query");
                s.queries = {paperQuery};
            }
            else if (name == "planar2_obstacles")
            {
                s = loadSuiteProblem(name, "planar2", "planar2_obstacles.yaml",
                                     "planar2 among workspace obstacles across the free geodesic");
                s.queries = {paperQuery};
            }
            else if (name == "planar2_narrow")
            {
                s = loadSuiteProblem(name, "planar2", "planar2_narrow.yaml",
                                     "planar2 through a narrow C-space passage");
                s.queries = {paperQuery};
            }
            else if (name == "franka_free" || name == "franka_table" || name == "franka_shelf")
            {
                const std::string scene = name == "franka_free" ? "" : name + ".yaml";
                s = loadSuiteProblem(name, "franka", scene,
                                     name == "franka_free"    ? "Franka Panda, self-collision only, random queries"
                                     : name == "franka_table" ? "Franka Panda over a table with a box to reach over"
                                                              : "Franka Panda at a shelf with two levels");
                addRandomQueries(s);
            }
            else if (name == "franka_tabletop")
            {
                s = loadSuiteProblem(name, "franka", "franka_tabletop.yaml",
                                     "Franka Panda standing on a table, with a shelf and a box: ready, over the "
                                     "table, over the box, into the shelf");
                s.queries = tabletopQueries();
            }
            else
            {
                throw util::Exception("benchmark suite '" + name + "'",
                                      "is unknown; expected one of: " + joinedNames(benchmarkSuiteNames()));
            }
            requireCollisionFree(s);
            return s;
        }

        std::vector<BenchmarkConfiguration> benchmarkConfigurations(const BenchmarkSuite &suite,
                                                                    const BenchmarkSuiteOptions &options,
                                                                    std::vector<std::string> &skipped)
        {
            const std::vector<std::string> known = plannerNames();
            for (const std::string &p : options.planners)
            {
                if (!contains(known, p))
                {
                    throw util::Exception("planner '" + p + "'", "is unknown; expected one of: " + joinedNames(known));
                }
            }
            for (const std::string &o : options.objectives)
            {
                if (!contains(objectiveNames(), o))
                {
                    throw util::Exception("objective '" + o + "'", "is unknown; expected energy or length");
                }
            }
            for (const std::string &h : options.heuristics)
            {
                if (h != "admissible" && h != "field")
                {
                    throw util::Exception("heuristic '" + h + "'", "is unknown; expected admissible or field");
                }
            }
            // The field: a neural model when one is given or the robot has more than 3 joints, else fast marching.
            const bool useNeural = usesNeuralField(suite, options);
            const bool neural = !useNeural || !neuralModelPath(suite, options).empty();
            std::vector<BenchmarkConfiguration> configs;
            for (const std::string &p : options.planners)
            {
                if (p == "KEF")
                {
                    if (!contains(options.objectives, "energy"))
                    {
                        skipped.push_back("KEF: runs on the energy objective only, which is not selected");
                    }
                    else if (!neural)
                    {
                        skipped.push_back("KEF on " + suite.robotName + ": no neural model (" +
                                          (options.neuralModel.empty() ? shippedNeuralModelFile(suite.robotName)
                                                                       : options.neuralModel) +
                                          " not found) and no fast marching in " +
                                          std::to_string(suite.robot->dimension()) + "-D");
                    }
                    else
                    {
                        configs.push_back({p, "energy", "field"});
                    }
                    continue;
                }
                for (const std::string &o : options.objectives)
                {
                    if (o == "length")
                    {
                        configs.push_back({p, o, "admissible"});
                        continue;
                    }
                    for (const std::string &h : options.heuristics)
                    {
                        if (h == "field" && !neural)
                        {
                            const std::string note =
                                "heuristic field on " + suite.robotName + ": no neural model (" +
                                (options.neuralModel.empty() ? shippedNeuralModelFile(suite.robotName)
                                                             : options.neuralModel) +
                                " not found)";
                            if (!contains(skipped, note))
                            {
                                skipped.push_back(note);
                            }
                            continue;
                        }
                        if (h == "field" && !acceptsFieldHeuristic(p))
                        {
                            skipped.push_back(p +
                                              " with the field heuristic: not supported (AIT* needs an edge "
                                              "heuristic that never exceeds the edge's cost; OMPL 1.5.2 aborts "
                                              "otherwise)");
                            continue;
                        }
                        configs.push_back({p, o, h});
                    }
                }
            }
            return configs;
        }

        robots::JointPath intermediateJointPath(const std::vector<const ompl::base::State *> &states,
                                                const Eigen::VectorXd &start, const Eigen::VectorXd &goal)
        {
            const auto n = static_cast<unsigned int>(start.size());
            robots::JointPath p;
            for (const ompl::base::State *s : states)
            {
                p.push_back(base::stateVector(s, n));
            }
            if (!p.empty() && (p.front() - goal).norm() < (p.front() - start).norm())
            {
                std::reverse(p.begin(), p.end());
            }
            if (p.empty() || (p.front() - start).norm() > 1e-12)
            {
                p.insert(p.begin(), start);
            }
            if ((p.back() - goal).norm() > 1e-12)
            {
                p.push_back(goal);
            }
            return p;
        }

        BenchmarkSuiteResult runBenchmarkSuite(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
        {
            if (!(options.time > 0.0) || !std::isfinite(options.time))
            {
                throw util::Exception("benchmark time", "must be a positive number of seconds");
            }
            if (options.runs == 0)
            {
                throw util::Exception("benchmark runs", "must be at least 1");
            }
            BenchmarkSuiteResult result;
            result.configurations = benchmarkConfigurations(suite, options, result.skipped);
            if (result.configurations.empty())
            {
                throw util::Exception("benchmark suite '" + suite.name + "'",
                                      "has no configuration left to run (" + joinedNames(result.skipped) + ")");
            }
            const auto progress = [&options](const std::string &line)
            {
                if (options.progress)
                {
                    options.progress(line);
                }
            };
            for (const std::string &note : result.skipped)
            {
                progress("skipped: " + note);
            }

            const robots::RobotModelConstPtr robot = suite.robot;
            const unsigned int n = robot->dimension();
            std::size_t queryCount = suite.queries.size();
            if (options.maxQueries > 0)
            {
                queryCount = std::min<std::size_t>(queryCount, options.maxQueries);
            }

            // Objective/heuristic groups: the ProblemDefinition holds one objective, so each group gets its own
            // Benchmark (with the objective set up for it) per query.
            std::vector<std::pair<std::string, std::string>> groups;
            for (const BenchmarkConfiguration &c : result.configurations)
            {
                const std::pair<std::string, std::string> g(c.objective, c.heuristic);
                if (std::find(groups.begin(), groups.end(), g) == groups.end())
                {
                    groups.push_back(g);
                }
            }

            field::PairwiseEnergyFieldConstPtr neuralField;
            const bool useNeural = usesNeuralField(suite, options);
            if (useNeural)
            {
                for (const auto &g : groups)
                {
                    if (g.second == "field" && !neuralField)
                    {
                        const std::string path = neuralModelPath(suite, options);
                        neuralField = catalogue::loadNeuralModel(path, robot->name(), robot).field;
                    }
                }
            }

            auto &experiment = result.experiment;
            experiment.name = suite.name;
            experiment.maxTime = options.time;
            experiment.runCount = static_cast<unsigned int>(options.runs * queryCount);
            experiment.startTime = ompl::time::now();
            experiment.seed = ompl::RNG::getSeed();
            experiment.parameters["queries INTEGER"] = std::to_string(queryCount);
            experiment.parameters["runs per query INTEGER"] = std::to_string(options.runs);
            experiment.parameters["field grid INTEGER"] = std::to_string(options.fieldGrid);
            experiment.parameters["refine time limit REAL"] = robots::formatDouble(options.refine);
            std::map<std::string, std::size_t> plannerIndex;
            for (const BenchmarkConfiguration &c : result.configurations)
            {
                plannerIndex[c.name()] = experiment.planners.size();
                experiment.planners.emplace_back();
                experiment.planners.back().name = "geometric_" + c.name();
            }

            const std::size_t totalRuns = queryCount * result.configurations.size() * options.runs;
            std::size_t runIndex = 0;
            const auto suiteStart = Clock::now();
            auto data = robot->createData();

            // One setup (one state space: its metric bounds over the joint box take seconds in 7-D) for every
            // query and group; each (query, group) gets its own Benchmark and fresh planners.
            KefSetup ks(robot);
            const auto si = ks.getSpaceInformation();
            ks.setStateValidityChecker(std::make_shared<collision::CollisionValidityChecker>(si, suite.collision));
            si->setStateValidityCheckingResolution(options.resolution);
            si->setup();
            for (std::size_t qi = 0; qi < queryCount; ++qi)
            {
                const BenchmarkQuery &query = suite.queries[qi];
                const double straight = robots::pathMetricLength(*robot, *data, {query.start, query.goal});
                ks.setStartAndGoal(query.start, query.goal);
                ks.checkStartAndGoalValid();
                QueryFields fields;
                for (const auto &group : groups)
                {
                    ks.setObjectiveName(group.first);
                    const bool fieldGroup = group.second == "field";
                    if (!useNeural && fieldGroup && !fields.heuristic)
                    {
                        // The 2-D fields of this query, built once: heuristic (goal and start seeds), the KEF
                        // planner's goal field, and the reference geodesic, all with the planner's obstacle mask.
                        const auto t0 = Clock::now();
                        planners::FastMarchingHeuristicOptions fo;
                        fo.nodesPerJoint = options.fieldGrid;
                        fields.heuristic =
                            planners::buildFastMarchingHeuristic(si, *robot, query.start, query.goal, fo);
                        const field::Grid grid = planners::jointGrid(*robot, options.fieldGrid);
                        field::FastMarching fm(*robot, grid);
                        fm.setObstacleMask(planners::validityMask(si, grid));
                        fm.addSeed(query.goal);
                        fields.kefField = fm.solve();
                        fields.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
                    }
                    if (useNeural && fieldGroup && !fields.heuristic)
                    {
                        fields.heuristic = std::make_shared<base::FieldHeuristic>(neuralField);
                    }
                    if (n <= 3 && options.referenceGrid > 0 && std::isnan(fields.reference))
                    {
                        // The reference geodesic of the query: fast marching on a fine grid, the same mask.
                        planners::FastMarchingHeuristicOptions ro;
                        ro.nodesPerJoint = options.referenceGrid;
                        ro.scale = 1.0;  // the field itself, not the planning heuristic
                        ro.seedStart = false;
                        fields.reference = planners::buildFastMarchingHeuristic(si, *robot, query.start, query.goal, ro)
                                               ->estimate(query.start, query.goal);
                    }
                    if (n > 3 && options.referenceGrid > 0 && std::isnan(fields.reference) && !fields.referenceTried)
                    {
                        // The reference of a query above 3 joints: the locally optimal discrete geodesic from the
                        // straight line under the suite's own validity checker and motion validator
                        // (MetricPathRefiner's relaxation, 5 s budget); none when the straight line is invalid.
                        fields.referenceTried = true;
                        robots::JointPath line{query.start, query.goal};
                        planners::MetricPathRefinerOptions ro;
                        ro.timeLimit = 5.0;
                        ro.shortcutAttempts = 0;
                        try
                        {
                            planners::MetricPathRefiner refiner(si, robot, ro);
                            fields.reference = refiner.refine(line).metricLength;
                        }
                        catch (const util::Exception &e)
                        {
                            progress(std::string("query ") + std::to_string(qi) + ": no discrete-geodesic reference (" +
                                     e.what() + ")");
                        }
                    }
                    ks.setHeuristic(base::parseHeuristicMode(group.second), fieldGroup ? fields.heuristic : nullptr);
                    ks.setup();

                    ompl::tools::Benchmark benchmark(ks, suite.name);
                    std::vector<BenchmarkConfiguration> groupConfigs;
                    for (const BenchmarkConfiguration &c : result.configurations)
                    {
                        if (c.objective != group.first || c.heuristic != group.second)
                        {
                            continue;
                        }
                        ompl::base::PlannerPtr planner = allocatePlanner(c.planner, si);
                        planner->setName(c.name());
                        if (fieldGroup)
                        {
                            planners::configureForFieldHeuristic(*planner);
                        }
                        if (c.planner == "KEF")
                        {
                            auto kef = std::static_pointer_cast<planners::KEF>(planner);
                            kef->setGridNodes(options.fieldGrid);
                            if (useNeural)
                            {
                                kef->setPairwiseField(neuralField);
                            }
                            else
                            {
                                kef->setField(fields.kefField);
                            }
                        }
                        benchmark.addPlanner(planner);
                        groupConfigs.push_back(c);
                    }

                    RunTrace trace;
                    std::vector<RunTrace> traces;
                    auto traceData = robot->createData();
                    ks.getProblemDefinition()->setIntermediateSolutionCallback(
                        [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &states,
                            const ompl::base::Cost &)
                        {
                            const double t = std::chrono::duration<double>(Clock::now() - trace.start).count();
                            trace.points.emplace_back(
                                t, robots::pathMetricLength(*robot, *traceData,
                                                            intermediateJointPath(states, query.start, query.goal)));
                        });
                    std::size_t groupRun = 0;
                    benchmark.setPreRunEvent(
                        [&](const ompl::base::PlannerPtr &planner)
                        {
                            ++runIndex;
                            const double elapsed = std::chrono::duration<double>(Clock::now() - suiteStart).count();
                            std::ostringstream line;
                            line << suite.name << ": run " << runIndex << " of " << totalRuns << " ("
                                 << planner->getName() << ", query " << qi + 1 << " of " << queryCount << "), elapsed "
                                 << std::fixed << std::setprecision(1) << elapsed << " s";
                            progress(line.str());
                            ++groupRun;
                            trace.points.clear();
                            trace.start = Clock::now();
                        });
                    benchmark.setPostRunEvent(
                        [&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
                        {
                            planners::recordMetricLengthProperties(planner, run, *robot);
                            const auto &pdef = planner->getProblemDefinition();
                            bool valid = false;
                            double metric = std::numeric_limits<double>::infinity();
                            if (pdef->hasSolution())
                            {
                                const auto path =
                                    std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
                                valid = path && path->check();
                                const auto it = run.find("metric length REAL");
                                metric = it == run.end() ? metric : std::atof(it->second.c_str());
                            }
                            // An approximate solution (RRT*'s path towards the goal) is logged, but is no first
                            // solution and is not refined: figures of the query's solutions use exact ones only.
                            const bool exact = pdef->hasExactSolution();
                            run["exact solution BOOLEAN"] = exact ? "1" : "0";
                            if (trace.points.empty() && exact && std::isfinite(metric))
                            {
                                // A planner that reports no intermediate solution (KEF): its one solution, found
                                // when its solve() returned (the benchmark's "time REAL"), not after the
                                // refinement below.
                                const auto time = run.find("time REAL");
                                trace.points.emplace_back(
                                    time != run.end()
                                        ? std::atof(time->second.c_str())
                                        : std::chrono::duration<double>(Clock::now() - trace.start).count(),
                                    metric);
                            }
                            if (options.refine > 0.0 && valid && exact)
                            {
                                // Refinement as an optional step after the run, on a copy of its solution.
                                ompl::geometric::PathGeometric refined(
                                    *std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath()));
                                planners::MetricPathRefinerOptions ro;
                                ro.timeLimit = options.refine;
                                try
                                {
                                    planners::MetricPathRefiner refiner(si, robot, ro);
                                    const planners::MetricPathRefinerReport report = refiner.refine(refined);
                                    run["refined metric length REAL"] = robots::formatDouble(report.metricLength);
                                    run["refined joint length REAL"] = robots::formatDouble(report.euclideanLength);
                                    run["refine time REAL"] = robots::formatDouble(report.time);
                                }
                                catch (const util::Exception &e)
                                {
                                    progress(std::string("refinement skipped: ") + e.what());
                                }
                            }
                            run["valid BOOLEAN"] = valid ? "1" : "0";
                            run["query INTEGER"] = std::to_string(qi);
                            run["straight metric length REAL"] = robots::formatDouble(straight);
                            run["straight joint length REAL"] = robots::formatDouble((query.goal - query.start).norm());
                            run["field time REAL"] = robots::formatDouble(fieldGroup ? fields.seconds : 0.0);
                            if (options.referenceGrid > 0)
                            {
                                run["reference metric length REAL"] = robots::formatDouble(fields.reference);
                            }
                            run["first solution time REAL"] =
                                robots::formatDouble(trace.points.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                                          : trace.points.front().first);
                            run["first solution metric length REAL"] =
                                robots::formatDouble(trace.points.empty() ? std::numeric_limits<double>::infinity()
                                                                          : trace.points.front().second);
                            traces.push_back(trace);
                        });

                    ompl::tools::Benchmark::Request request(options.time, 4096.0, options.runs, 0.05, false, false,
                                                            false);
                    benchmark.benchmark(request);
                    const auto &sub = benchmark.getRecordedExperimentData();
                    if (experiment.setupInfo.empty())
                    {
                        experiment.setupInfo = sub.setupInfo;
                        experiment.host = sub.host;
                        experiment.cpuInfo = sub.cpuInfo;
                        experiment.maxMem = sub.maxMem;
                        experiment.startTime = sub.startTime;
                    }
                    const bool tracesMatch = traces.size() == groupConfigs.size() * options.runs;
                    for (std::size_t i = 0; i < sub.planners.size() && i < groupConfigs.size(); ++i)
                    {
                        auto &merged = experiment.planners[plannerIndex[groupConfigs[i].name()]];
                        const auto &pe = sub.planners[i];
                        if (merged.common.empty())
                        {
                            merged.common = pe.common;
                        }
                        merged.runs.insert(merged.runs.end(), pe.runs.begin(), pe.runs.end());
                        for (std::size_t j = 0; j < pe.runs.size(); ++j)
                        {
                            const auto timeIt = pe.runs[j].find("time REAL");
                            const double runTime =
                                timeIt == pe.runs[j].end() ? options.time : std::atof(timeIt->second.c_str());
                            merged.runsProgressData.push_back(withMetricProgress(
                                j < pe.runsProgressData.size() ? pe.runsProgressData[j]
                                                               : ompl::tools::Benchmark::RunProgressData{},
                                tracesMatch ? traces[i * options.runs + j] : RunTrace{}, runTime));
                        }
                    }
                }
            }
            experiment.totalDuration = std::chrono::duration<double>(Clock::now() - suiteStart).count();
            for (auto &pe : experiment.planners)
            {
                // The log names the progress properties once per planner: every row gets every key (a run too
                // short for the progress collector has only the rows made from its trace), missing values empty.
                std::map<std::string, bool> keys;
                for (const auto &rows : pe.runsProgressData)
                {
                    for (const auto &row : rows)
                    {
                        for (const auto &kv : row)
                        {
                            keys[kv.first] = true;
                        }
                    }
                }
                pe.progressPropertyNames.clear();
                for (const auto &k : keys)
                {
                    pe.progressPropertyNames.push_back(k.first);
                }
                for (auto &rows : pe.runsProgressData)
                {
                    for (auto &row : rows)
                    {
                        for (const auto &k : keys)
                        {
                            row.emplace(k.first, "");
                        }
                    }
                }
            }
            return result;
        }

        void writeBenchmarkLog(const BenchmarkSuiteResult &result, const std::string &filename)
        {
            std::ofstream out(filename);
            if (!out)
            {
                throw util::Exception("benchmark log '" + filename + "'", "cannot be written");
            }
            ompl::geometric::SimpleSetup setup(std::make_shared<ompl::base::RealVectorStateSpace>(1));
            const SuiteBenchmark writer(setup, result.experiment);
            if (!writer.saveResultsToStream(out) || !out)
            {
                throw util::Exception("benchmark log '" + filename + "'",
                                      "cannot be written (no runs, or a write error)");
            }
        }
    }  // namespace catalogue
}  // namespace ompl_kef
