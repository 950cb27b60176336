/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/planners/BenchmarkProperties.h>
#include <ompl_kef/planners/CandidateRefinement.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/planners/InLoopRefinement.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/planners/NeuralGuide.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "BenchmarkLogMerge.h"
#include "SuiteFieldModel.h"
#include "SuiteGoalChoices.h"
#include "SuiteTrajectoryFigures.h"

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            using suite_detail::Clock;
            using suite_detail::neuralModelPath;
            using suite_detail::RunTrace;
            using suite_detail::usesNeuralField;

            /** Throws ompl_kef::util::Exception unless \p options has a positive time and at least one run. */
            void requireRunnable(const BenchmarkSuiteOptions &options)
            {
                if (!(options.time > 0.0) || !std::isfinite(options.time))
                {
                    throw util::Exception("benchmark time", "must be a positive number of seconds");
                }
                if (options.runs == 0)
                {
                    throw util::Exception("benchmark runs", "must be at least 1");
                }
            }

            /** The number of \p suite's queries \p options runs. */
            std::size_t runQueryCount(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                std::size_t queryCount = suite.queries.size();
                if (options.maxQueries > 0)
                {
                    queryCount = std::min<std::size_t>(queryCount, options.maxQueries);
                }
                return queryCount;
            }

            /** An (objective, heuristic) pair: the ProblemDefinition holds one objective, so each group gets its
                own Benchmark (with the objective set up for it) per query. */
            using Group = std::pair<std::string, std::string>;

            /** The groups of \p configurations, in the order of their first configuration. */
            std::vector<Group> objectiveGroups(const std::vector<BenchmarkConfiguration> &configurations)
            {
                std::vector<Group> groups;
                for (const BenchmarkConfiguration &c : configurations)
                {
                    const Group g(c.objective, c.heuristic);
                    if (std::find(groups.begin(), groups.end(), g) == groups.end())
                    {
                        groups.push_back(g);
                    }
                }
                return groups;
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

            /** One query of a suite run: its index, start and goal, its straight line's metric length, its
                fields, built by the first group that needs them, and its common trajectory duration. */
            struct QueryRun
            {
                std::size_t index;
                const BenchmarkQuery &query;
                double straight;
                QueryFields fields;
                /** The duration every run's path is timed at for its trajectory figures (NaN: none). */
                double duration{std::numeric_limits<double>::quiet_NaN()};
                /** The pose goal's chosen goal (the query's goal), null for a query with a goal configuration. */
                const suite_detail::SuiteGoal *goal{nullptr};
                /** The goal choice of the configurations that plan to it (empty: a goal configuration). */
                std::string goalChoice() const { return goal ? goal->choice : std::string(); }
            };

            /** What the events of one (query, group, run index) Benchmark share: the query, whether the group uses
                the field, the run index and its seed, the current run's trace and the traces of the runs so far, and
                the name of the planner that runs now. */
            struct GroupRun
            {
                QueryRun &query;
                bool fieldGroup;
                unsigned int run;
                std::uint32_t seed;
                std::unique_ptr<robots::RobotData> traceData;
                RunTrace trace;
                std::vector<RunTrace> traces;
                std::string planner{};
                /** The refinement inside the run (KefSetup::setInLoopRefinement()), null when off. */
                std::unique_ptr<planners::InLoopRefinement> refinement{};
                /** The run's candidate paths for the refinement after it (options.refineCandidates > 1 with
                    options.refine > 0), null otherwise. */
                std::unique_ptr<planners::CandidateRefinement> candidates{};
            };

            /** Whether a run's solution is valid, its metric length and its cost (infinite without a solution). */
            struct SolutionCheck
            {
                bool valid{false};
                double metric{std::numeric_limits<double>::infinity()};
                double cost{std::numeric_limits<double>::infinity()};
            };

            /** Whether the solution of \p pdef (none: not valid) passes the validity checks, and the metric length
                recordMetricLengthProperties() logged in \p run. */
            SolutionCheck checkSolution(const ompl::base::ProblemDefinition &pdef,
                                        const ompl::tools::Benchmark::RunProperties &run)
            {
                SolutionCheck check;
                if (pdef.hasSolution())
                {
                    const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef.getSolutionPath());
                    check.valid = path && path->check();
                    const auto it = run.find("metric length REAL");
                    check.metric = it == run.end() ? check.metric : std::atof(it->second.c_str());
                    if (path && pdef.hasOptimizationObjective())
                    {
                        check.cost = path->cost(pdef.getOptimizationObjective()).value();
                    }
                }
                return check;
            }

            /** One runBenchmarkSuite() call: the suite's experiment, set up once, then one Benchmark per query and
                group, whose pre- and post-run events record progress, traces and the suite's run properties. */
            class SuiteRun
            {
            public:
                /** A run of \p suite's configurations in \p result (benchmarkConfigurations()), filling \p result's
                    experiment. */
                SuiteRun(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options,
                         BenchmarkSuiteResult &result)
                    : suite_(suite),
                      options_(options),
                      result_(result),
                      robot_(suite.robot),
                      queryCount_(runQueryCount(suite, options)),
                      groups_(objectiveGroups(result.configurations)),
                      goalChoices_(suite_detail::configurationGoalChoices(result.configurations)),
                      useNeural_(usesNeuralField(suite, options))
                {
                }

                /** Runs every query and group into the experiment. */
                void run();

            private:
                void progress(const std::string &line) const;
                void loadNeuralField();
                void startExperiment();
                void setUpSpace();
                void runQuery(std::size_t qi);
                void runQueryGoal(std::size_t qi, const BenchmarkQuery &query, const suite_detail::SuiteGoal *goal,
                                  const std::vector<unsigned int> &runs);
                std::vector<unsigned int> shardRuns(std::size_t qi) const;
                void startQueryExperiment(std::size_t qi, std::size_t runs);
                void prepareFields(QueryRun &q, bool fieldGroup);
                void buildGridFields(QueryRun &q);
                double gridReference(const BenchmarkQuery &query) const;
                void discreteGeodesicReference(QueryRun &q) const;
                void runGroup(QueryRun &q, const Group &group, const std::vector<unsigned int> &runs);
                void runGroupRun(QueryRun &q, const Group &group, unsigned int run);
                ompl::base::PlannerPtr configuredPlanner(const BenchmarkConfiguration &c, bool fieldGroup,
                                                         const QueryFields &fields) const;
                void recordSolution(GroupRun &g, const std::vector<const ompl::base::State *> &states,
                                    const ompl::base::Cost &cost) const;
                void beforeRun(GroupRun &g, const ompl::base::PlannerPtr &planner);
                void afterRun(GroupRun &g, const ompl::base::PlannerPtr &planner,
                              ompl::tools::Benchmark::RunProperties &run);
                void setUpTrajectoryFigures();
                void recordTrajectoryFigures(const GroupRun &g, const ompl::base::Path &path, const std::string &prefix,
                                             ompl::tools::Benchmark::RunProperties &run);
                void refineSolution(const GroupRun &g, const ompl::base::ProblemDefinition &pdef,
                                    ompl::tools::Benchmark::RunProperties &run);
                void refineCandidates(const GroupRun &g, const ompl::base::ProblemDefinition &pdef,
                                      ompl::tools::Benchmark::RunProperties &run);
                void recordQueryProperties(const GroupRun &g, bool valid,
                                           ompl::tools::Benchmark::RunProperties &run) const;

                const BenchmarkSuite &suite_;
                const BenchmarkSuiteOptions &options_;
                BenchmarkSuiteResult &result_;
                const robots::RobotModelConstPtr robot_;
                const std::size_t queryCount_;
                const std::vector<Group> groups_;
                /** The goal choices of the configurations (empty on a suite with goal configurations). */
                const std::vector<std::string> goalChoices_;
                /** Whether the field is a neural model (else fast marching). */
                const bool useNeural_;
                field::PairwiseEnergyFieldConstPtr neuralField_;
                /** The experiment's planner of each configuration name. */
                std::map<std::string, std::size_t> plannerIndex_;
                std::size_t totalRuns_{0};
                /** The (query, run index) pairs of the shard. */
                std::size_t shardPairs_{0};
                /** ompl::RNG::getSeed() when the run starts: the seed runSeed() mixes with each pair. */
                std::uint32_t suiteSeed_{0};
                std::size_t runIndex_{0};
                Clock::time_point suiteStart_;
                std::unique_ptr<robots::RobotData> data_;
                /** One setup (one state space: its metric bounds over the joint box take seconds in 7-D) for every
                    query and group; each (query, group) gets its own Benchmark and fresh planners. */
                std::unique_ptr<KefSetup> setup_;
                ompl::base::SpaceInformationPtr si_;
                /** The trajectory figures of the runs (none when the robot's limits could not be loaded). */
                std::unique_ptr<suite_detail::SuiteTrajectoryFigures> trajectories_;
                /** The valid runs whose trajectory figures were asked for. */
                std::size_t timedRuns_{0};
            };

            void SuiteRun::run()
            {
                for (const std::string &note : result_.skipped)
                {
                    progress("skipped: " + note);
                }
                loadNeuralField();
                for (std::size_t qi = 0; qi < queryCount_; ++qi)
                {
                    shardPairs_ += shardRuns(qi).size();
                }
                startExperiment();
                totalRuns_ = shardPairs_ * result_.configurations.size();
                suiteStart_ = Clock::now();
                data_ = robot_->createData();
                setUpSpace();
                setUpTrajectoryFigures();
                for (std::size_t qi = 0; qi < queryCount_; ++qi)
                {
                    runQuery(qi);
                }
                if (trajectories_ && trajectories_->failures() > 0)
                {
                    progress("trajectory figures: " + std::to_string(trajectories_->failures()) + " of " +
                             std::to_string(timedRuns_) + " paths could not be timed and log none");
                }
                result_.experiment.totalDuration = std::chrono::duration<double>(Clock::now() - suiteStart_).count();
                suite_detail::completeProgressProperties(result_.experiment);
                for (auto &experiment : result_.queryExperiments)
                {
                    suite_detail::completeProgressProperties(experiment);
                }
            }

            /** The run indices of query \p qi in the shard of the options. */
            std::vector<unsigned int> SuiteRun::shardRuns(std::size_t qi) const
            {
                std::vector<unsigned int> runs;
                for (unsigned int j = 0; j < options_.runs; ++j)
                {
                    if ((qi * options_.runs + j) % options_.shardCount == options_.shardIndex - 1)
                    {
                        runs.push_back(j);
                    }
                }
                return runs;
            }

            /** A new experiment of query \p qi with \p runs runs per planner: the suite experiment's limits, seed,
                parameters and planners, its own name and "query INTEGER". */
            void SuiteRun::startQueryExperiment(std::size_t qi, std::size_t runs)
            {
                ompl::tools::Benchmark::CompleteExperiment experiment;
                const auto &suiteExperiment = result_.experiment;
                experiment.name = queryExperimentName(suite_.name, qi);
                experiment.maxTime = suiteExperiment.maxTime;
                experiment.runCount = static_cast<unsigned int>(runs);
                experiment.startTime = ompl::time::now();
                experiment.seed = suiteExperiment.seed;
                experiment.parameters = suiteExperiment.parameters;
                experiment.parameters["query INTEGER"] = std::to_string(qi);
                for (const auto &planner : suiteExperiment.planners)
                {
                    experiment.planners.emplace_back();
                    experiment.planners.back().name = planner.name;
                }
                result_.queryExperiments.push_back(experiment);
            }

            /** Passes \p line to options.progress, when there is one. */
            void SuiteRun::progress(const std::string &line) const
            {
                if (options_.progress)
                {
                    options_.progress(line);
                }
            }

            /** Loads the neural field when the field is neural and a group uses it, or the energy goal choice
                (which, without a model, takes the straight segment's metric length). */
            void SuiteRun::loadNeuralField()
            {
                if (!useNeural_)
                {
                    return;
                }
                const bool fieldGroup =
                    std::any_of(groups_.begin(), groups_.end(), [](const Group &g) { return g.second == "field"; });
                const bool energyGoal =
                    std::find(goalChoices_.begin(), goalChoices_.end(), "energy") != goalChoices_.end();
                const std::string path = fieldGroup || energyGoal ? neuralModelPath(suite_, options_) : std::string();
                if (fieldGroup || !path.empty())
                {
                    neuralField_ = catalogue::loadNeuralModel(path, robot_->name(), robot_).field;
                }
            }

            /** The experiment's name, limits, seed and parameters, and one planner entry per configuration. */
            void SuiteRun::startExperiment()
            {
                auto &experiment = result_.experiment;
                experiment.name = suite_.name;
                experiment.maxTime = options_.time;
                experiment.runCount = static_cast<unsigned int>(shardPairs_);
                experiment.startTime = ompl::time::now();
                experiment.seed = options_.seed != 0 ? options_.seed : ompl::RNG::getSeed();
                suiteSeed_ = static_cast<std::uint32_t>(experiment.seed);
                experiment.parameters["queries INTEGER"] = std::to_string(queryCount_);
                experiment.parameters["runs per query INTEGER"] = std::to_string(options_.runs);
                experiment.parameters["field grid INTEGER"] = std::to_string(options_.fieldGrid);
                experiment.parameters["refine time limit REAL"] = robots::formatDouble(options_.refine);
                experiment.parameters["refine candidates INTEGER"] = std::to_string(options_.refineCandidates);
                if (!goalChoices_.empty())
                {
                    experiment.parameters["goal candidates INTEGER"] = std::to_string(options_.goalCandidates);
                }
                for (const BenchmarkConfiguration &c : result_.configurations)
                {
                    plannerIndex_[c.name()] = experiment.planners.size();
                    experiment.planners.emplace_back();
                    experiment.planners.back().name = "geometric_" + c.name();
                }
            }

            /** The one KefSetup of the run, with the suite's collision checker at options.resolution. */
            void SuiteRun::setUpSpace()
            {
                setup_ = std::make_unique<KefSetup>(robot_);
                si_ = setup_->getSpaceInformation();
                setup_->setStateValidityChecker(
                    std::make_shared<collision::CollisionValidityChecker>(si_, suite_.collision));
                si_->setStateValidityCheckingResolution(options_.resolution);
                si_->setup();
            }

            /** Query \p qi, when the shard has runs of it: its start and goal set, its experiment, then every
                group's Benchmarks. */
            void SuiteRun::runQuery(std::size_t qi)
            {
                const std::vector<unsigned int> runs = shardRuns(qi);
                if (runs.empty())
                {
                    return;
                }
                const auto t0 = Clock::now();
                startQueryExperiment(qi, runs.size());
                const BenchmarkQuery &query = suite_.queries[qi];
                if (!query.poseGoal)
                {
                    runQueryGoal(qi, query, nullptr, runs);
                }
                for (const std::string &choice : query.poseGoal ? goalChoices_ : std::vector<std::string>())
                {
                    // The same seed for every choice: first is the first solution of nearest's candidates.
                    const suite_detail::SuiteGoal goal =
                        suite_detail::chooseSuiteGoal(suite_, qi, query, choice, si_, options_.goalCandidates,
                                                      runSeed(~suiteSeed_, qi, 0), neuralField_.get());
                    progress("query " + std::to_string(qi) + ": goal choice " + choice + " among " +
                             std::to_string(goal.chosen.candidates) + " IK solutions, " +
                             robots::formatDouble(goal.chosen.time) + " s");
                    runQueryGoal(qi, BenchmarkQuery{query.start, goal.chosen.configuration}, &goal, runs);
                }
                result_.queryExperiments.back().totalDuration =
                    std::chrono::duration<double>(Clock::now() - t0).count();
            }

            /** The runs of query \p qi to the goal configuration of \p query (for a pose goal, \p goal's): its start
                and goal set, then every group's Benchmarks of the configurations of its goal choice. */
            void SuiteRun::runQueryGoal(std::size_t qi, const BenchmarkQuery &query,
                                        const suite_detail::SuiteGoal *goal, const std::vector<unsigned int> &runs)
            {
                QueryRun q{qi, query, robots::pathMetricLength(*robot_, *data_, {query.start, query.goal}), {}};
                q.goal = goal;
                setup_->setStartAndGoal(query.start, query.goal);
                setup_->checkStartAndGoalValid();
                if (trajectories_)
                {
                    std::string why;
                    q.duration = trajectories_->commonDuration(query.start, query.goal, why);
                    if (std::isnan(q.duration))
                    {
                        progress("query " + std::to_string(qi) + ": no trajectory figures (" + why + ")");
                    }
                }
                for (const Group &group : groups_)
                {
                    runGroup(q, group, runs);
                }
            }

            /** The fields a group needs that query \p q does not have yet: the field heuristic (a field group's)
                and the reference. */
            void SuiteRun::prepareFields(QueryRun &q, bool fieldGroup)
            {
                QueryFields &fields = q.fields;
                if (!useNeural_ && fieldGroup && !fields.heuristic)
                {
                    buildGridFields(q);
                }
                if (useNeural_ && fieldGroup && !fields.heuristic)
                {
                    fields.heuristic = std::make_shared<base::FieldHeuristic>(neuralField_);
                    if (setup_->usesNeuralGuide())
                    {
                        // KefSetup's default, here so that its time counts as the field's.
                        const auto t0 = Clock::now();
                        planners::setNeuralGuide(*fields.heuristic, si_, *robot_, q.query.start, q.query.goal,
                                                 setup_->neuralGuideOptions());
                        fields.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
                    }
                }
                const unsigned int n = robot_->dimension();
                if (n <= 3 && options_.referenceGrid > 0 && std::isnan(fields.reference))
                {
                    fields.reference = gridReference(q.query);
                }
                if (n > 3 && options_.referenceGrid > 0 && std::isnan(fields.reference) && !fields.referenceTried)
                {
                    discreteGeodesicReference(q);
                }
            }

            /** The 2-D fields of the query, built once: heuristic (goal and start seeds), the KEF planner's goal
                field, and the reference geodesic, all with the planner's obstacle mask. */
            void SuiteRun::buildGridFields(QueryRun &q)
            {
                const auto t0 = Clock::now();
                planners::FastMarchingHeuristicOptions fo;
                fo.nodesPerJoint = options_.fieldGrid;
                q.fields.heuristic =
                    planners::buildFastMarchingHeuristic(si_, *robot_, q.query.start, q.query.goal, fo);
                const field::Grid grid = planners::jointGrid(*robot_, options_.fieldGrid);
                q.fields.kefField = field::fastMarch(*robot_, grid, std::vector<Eigen::VectorXd>{q.query.goal},
                                                     field::FastMarchingOptions(), planners::validityMask(si_, grid));
                q.fields.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
            }

            /** The reference geodesic of a query up to 3 joints: fast marching on a fine grid, the same mask. */
            double SuiteRun::gridReference(const BenchmarkQuery &query) const
            {
                planners::FastMarchingHeuristicOptions ro;
                ro.nodesPerJoint = options_.referenceGrid;
                ro.scale = 1.0;  // the field itself, not the planning heuristic
                ro.seedStart = false;
                return planners::buildFastMarchingHeuristic(si_, *robot_, query.start, query.goal, ro)
                    ->estimate(query.start, query.goal);
            }

            /** The reference of a query above 3 joints: the locally optimal discrete geodesic from the straight
                line under the suite's own validity checker and motion validator (MetricPathRefiner's relaxation,
                5 s budget); none when the straight line is invalid. */
            void SuiteRun::discreteGeodesicReference(QueryRun &q) const
            {
                q.fields.referenceTried = true;
                robots::JointPath line{q.query.start, q.query.goal};
                planners::MetricPathRefinerOptions ro;
                ro.timeLimit = 5.0;
                ro.shortcutAttempts = 0;
                try
                {
                    planners::MetricPathRefiner refiner(si_, robot_, ro);
                    q.fields.reference = refiner.refine(line).metricLength;
                }
                catch (const util::Exception &e)
                {
                    progress(std::string("query ") + std::to_string(q.index) + ": no discrete-geodesic reference (" +
                             e.what() + ")");
                }
            }

            /** The Benchmarks of query \p q and \p group: its fields, then one Benchmark per run index in \p runs. */
            void SuiteRun::runGroup(QueryRun &q, const Group &group, const std::vector<unsigned int> &runs)
            {
                setup_->setObjectiveName(group.first);
                const bool fieldGroup = group.second == "field";
                prepareFields(q, fieldGroup);
                setup_->setHeuristic(base::parseHeuristicMode(group.second), fieldGroup ? q.fields.heuristic : nullptr);
                setup_->setup();
                for (unsigned int run : runs)
                {
                    runGroupRun(q, group, run);
                }
            }

            /** The Benchmark of run \p run of query \p q and \p group: the run's seed, fresh planners, one run
                each, and the merge of its experiment into the suite's and the query's. */
            void SuiteRun::runGroupRun(QueryRun &q, const Group &group, unsigned int run)
            {
                const bool fieldGroup = group.second == "field";
                const std::uint32_t seed = runSeed(suiteSeed_, q.index, run);
                {
                    // OMPL complains that seeding after random numbers were drawn is not deterministic; it is
                    // here, since every RNG of the run (planners, samplers) is made after it.
                    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
                    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
                    ompl::RNG::setSeed(seed);
                    ompl::msg::setLogLevel(level);
                }
                ompl::tools::Benchmark benchmark(*setup_, suite_.name);
                std::vector<std::size_t> slots;  // the experiment's planner of each of the benchmark's planners
                for (const BenchmarkConfiguration &c : result_.configurations)
                {
                    if (c.objective != group.first || c.heuristic != group.second || c.goalChoice != q.goalChoice())
                    {
                        continue;
                    }
                    benchmark.addPlanner(configuredPlanner(c, fieldGroup, q.fields));
                    slots.push_back(plannerIndex_.at(c.name()));
                }

                GroupRun g{q, fieldGroup, run, seed, robot_->createData(), {}, {}};
                if (fieldGroup && setup_->usesInLoopRefinement() && q.fields.heuristic)
                {
                    planners::InLoopRefinementOptions io = setup_->inLoopRefinementOptions();
                    io.runTime = options_.time;  // a refinement ends with the run
                    g.refinement = std::make_unique<planners::InLoopRefinement>(si_, robot_, q.fields.heuristic, io);
                }
                if (options_.refine > 0.0 && options_.refineCandidates > 1)
                {
                    planners::CandidateRefinementOptions co;
                    co.maxCandidates = options_.refineCandidates;
                    co.timeLimit = options_.refine;
                    g.candidates = std::make_unique<planners::CandidateRefinement>(si_, robot_, co);
                }
                setup_->getProblemDefinition()->setIntermediateSolutionCallback(
                    [this, &g](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &states,
                               const ompl::base::Cost &cost) { recordSolution(g, states, cost); });
                benchmark.setPreRunEvent([this, &g](const ompl::base::PlannerPtr &planner) { beforeRun(g, planner); });
                benchmark.setPostRunEvent(
                    [this, &g](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
                    { afterRun(g, planner, run); });

                ompl::tools::Benchmark::Request request(options_.time, 4096.0, 1, 0.05, false, false, false);
                benchmark.benchmark(request);
                suite_detail::mergeGroupExperiment(result_.experiment, benchmark.getRecordedExperimentData(), slots,
                                                   g.traces, 1, options_.time);
                suite_detail::mergeGroupExperiment(result_.queryExperiments.back(),
                                                   benchmark.getRecordedExperimentData(), slots, g.traces, 1,
                                                   options_.time);
            }

            /** A new planner of configuration \p c, named after it, set up for the field heuristic in a field
                group; KEF gets the query's field (or the neural one). */
            ompl::base::PlannerPtr SuiteRun::configuredPlanner(const BenchmarkConfiguration &c, bool fieldGroup,
                                                               const QueryFields &fields) const
            {
                ompl::base::PlannerPtr planner = allocatePlanner(c.planner, si_);
                planner->setName(c.name());
                if (fieldGroup)
                {
                    planners::configureForFieldHeuristic(*planner);
                }
                if (c.planner == "KEF")
                {
                    auto kef = std::static_pointer_cast<planners::KEF>(planner);
                    kef->setGridNodes(options_.fieldGrid);
                    if (useNeural_)
                    {
                        kef->setPairwiseField(neuralField_);
                    }
                    else
                    {
                        kef->setField(fields.kefField);
                    }
                }
                return planner;
            }

            /** The intermediate-solution callback: adds the solution's time and metric length to the trace. */
            void SuiteRun::recordSolution(GroupRun &g, const std::vector<const ompl::base::State *> &states,
                                          const ompl::base::Cost &cost) const
            {
                const double t = std::chrono::duration<double>(Clock::now() - g.trace.start).count();
                const robots::JointPath path = intermediateJointPath(states, g.query.query.start, g.query.query.goal);
                const double metric = robots::pathMetricLength(*robot_, *g.traceData, path);
                g.trace.points.push_back({t, metric, cost.value()});
                if (g.refinement)
                {
                    g.refinement->onSolution(path, metric);
                }
                if (g.candidates)
                {
                    try
                    {
                        g.candidates->addCandidate(path, planners::CandidateSource::INTERMEDIATE, metric);
                    }
                    catch (const util::Exception &)
                    {
                        // Not a usable candidate (a non-finite state): skipped, the run goes on.
                    }
                }
            }

            /** The pre-run event: a progress line, and a new trace. */
            void SuiteRun::beforeRun(GroupRun &g, const ompl::base::PlannerPtr &planner)
            {
                ++runIndex_;
                const double elapsed = std::chrono::duration<double>(Clock::now() - suiteStart_).count();
                std::ostringstream line;
                line << suite_.name << ": run " << runIndex_ << " of " << totalRuns_ << " (" << planner->getName()
                     << ", query " << g.query.index + 1 << " of " << queryCount_ << "), elapsed " << std::fixed
                     << std::setprecision(1) << elapsed << " s";
                progress(line.str());
                g.trace.points.clear();
                g.trace.start = Clock::now();
                if (g.refinement)
                {
                    g.refinement->start();
                }
                if (g.candidates)
                {
                    g.candidates->clear();
                }
                g.planner = planner->getName();
            }

            /** The post-run event: the run's solution figures, its trace closed, its refinement, and the
                properties of the query. */
            void SuiteRun::afterRun(GroupRun &g, const ompl::base::PlannerPtr &planner,
                                    ompl::tools::Benchmark::RunProperties &run)
            {
                planners::recordMetricLengthProperties(planner, run, *robot_);
                const auto &pdef = planner->getProblemDefinition();
                const SolutionCheck solution = checkSolution(*pdef, run);
                // An approximate solution (RRT*'s path towards the goal) is logged, but is no first solution and is
                // not refined: figures of the query's solutions use exact ones only.
                const bool exact = pdef->hasExactSolution();
                run["exact solution BOOLEAN"] = exact ? "1" : "0";
                if (g.trace.points.empty() && exact && std::isfinite(solution.metric))
                {
                    // A planner that reports no intermediate solution (KEF): its one solution, found when its
                    // solve() returned (the benchmark's "time REAL"), not after the refinement below.
                    const auto time = run.find("time REAL");
                    g.trace.points.push_back({time != run.end()
                                                  ? std::atof(time->second.c_str())
                                                  : std::chrono::duration<double>(Clock::now() - g.trace.start).count(),
                                              solution.metric, solution.cost});
                }
                if (!suite_detail::hasProperty(run, "best cost") && exact)
                {
                    // KEF logs no best cost of its own: its solution's cost, as OMPL's anytime planners log theirs.
                    run["best cost REAL"] = robots::formatDouble(solution.cost);
                }
                if (solution.valid && exact)
                {
                    recordTrajectoryFigures(g, *pdef->getSolutionPath(), "", run);
                }
                if (options_.refine > 0.0 && solution.valid && exact)
                {
                    if (g.candidates)
                    {
                        refineCandidates(g, *pdef, run);
                    }
                    else
                    {
                        refineSolution(g, *pdef, run);
                    }
                }
                if (g.refinement)
                {
                    run["inloop refine time REAL"] = robots::formatDouble(g.refinement->refineSeconds());
                    run["inloop refinements INTEGER"] = std::to_string(g.refinement->refinements());
                }
                recordQueryProperties(g, solution.valid, run);
                if (g.query.goal)
                {
                    suite_detail::recordPoseGoalProperties(*g.query.goal, *robot_, *g.traceData, *pdef,
                                                           solution.valid && exact, run);
                }
                g.traces.push_back(g.trace);
            }

            /** Refinement as an optional step after the run, on a copy of its solution. */
            void SuiteRun::refineSolution(const GroupRun &g, const ompl::base::ProblemDefinition &pdef,
                                          ompl::tools::Benchmark::RunProperties &run)
            {
                ompl::geometric::PathGeometric refined(
                    *std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef.getSolutionPath()));
                planners::MetricPathRefinerOptions ro;
                ro.timeLimit = options_.refine;
                try
                {
                    planners::MetricPathRefiner refiner(si_, robot_, ro);
                    const planners::MetricPathRefinerReport report = refiner.refine(refined);
                    run["refined metric length REAL"] = robots::formatDouble(report.metricLength);
                    run["refined joint length REAL"] = robots::formatDouble(report.euclideanLength);
                    run["refine time REAL"] = robots::formatDouble(report.time);
                    recordTrajectoryFigures(g, refined, "refined ", run);
                }
                catch (const util::Exception &e)
                {
                    progress(std::string("refinement skipped: ") + e.what());
                }
            }

            /** Refinement after the run of its candidates (BenchmarkSuiteOptions::refineCandidates > 1): its new best
                solutions, its solution, the straight line and, in a field group on a neural field, the field's
                repaired flow; the
                best refined one logged as refineSolution() logs the solution's (its time with the flow's), with
                "refine candidates INTEGER" (kept) and "refine best not final BOOLEAN". */
            void SuiteRun::refineCandidates(const GroupRun &g, const ompl::base::ProblemDefinition &pdef,
                                            ompl::tools::Benchmark::RunProperties &run)
            {
                const auto t0 = Clock::now();
                const auto &solution =
                    *std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef.getSolutionPath());
                try
                {
                    // The flow in field configurations only: the same configuration gets the same candidates
                    // whatever else the run holds (the model is loaded only when some configuration uses it).
                    g.candidates->addFinalAndAlternatives(base::jointPath(solution, robot_->dimension()),
                                                          g.query.query.start, g.query.query.goal,
                                                          g.fieldGroup ? neuralField_.get() : nullptr);
                    robots::JointPath best;
                    const planners::CandidateRefinementReport report = g.candidates->refine(best);
                    run["refine candidates INTEGER"] = std::to_string(report.candidates.size());
                    run["refine best not final BOOLEAN"] = report.bestNotFinal ? "1" : "0";
                    run["refine time REAL"] =
                        robots::formatDouble(std::chrono::duration<double>(Clock::now() - t0).count());
                    if (report.best == planners::CandidateRefinementReport::npos)
                    {
                        progress("refinement skipped: " + report.candidates.front().error);
                        return;
                    }
                    const planners::MetricPathRefinerReport &r = report.candidates[report.best].refinement;
                    run["refined metric length REAL"] = robots::formatDouble(r.metricLength);
                    run["refined joint length REAL"] = robots::formatDouble(r.euclideanLength);
                    recordTrajectoryFigures(g, base::geometricPath(si_, best, robot_->dimension()), "refined ", run);
                }
                catch (const util::Exception &e)
                {
                    progress(std::string("refinement skipped: ") + e.what());
                }
            }

            /** The trajectory figures of the run (SuiteTrajectoryFigures), from the robot's shipped limits; none, with
                a note, when they cannot be loaded. */
            void SuiteRun::setUpTrajectoryFigures()
            {
                try
                {
                    robots::JointLimits limits = suite_.robotName.empty()
                                                     ? robots::jointLimits(*robot_)
                                                     : loadShippedJointLimits(*robot_, suite_.robotName);
                    trajectories_ = std::make_unique<suite_detail::SuiteTrajectoryFigures>(robot_, std::move(limits));
                }
                catch (const util::Exception &e)
                {
                    progress(std::string("no trajectory figures: ") + e.what());
                }
            }

            /** The trajectory figures of \p path, a valid run's solution (or its refinement: \p prefix "refined "),
                timed over its query's common duration; a note when it cannot be timed. */
            void SuiteRun::recordTrajectoryFigures(const GroupRun &g, const ompl::base::Path &path,
                                                   const std::string &prefix,
                                                   ompl::tools::Benchmark::RunProperties &run)
            {
                if (!trajectories_ || std::isnan(g.query.duration))
                {
                    return;
                }
                const auto *geometric = dynamic_cast<const ompl::geometric::PathGeometric *>(&path);
                if (geometric == nullptr)
                {
                    return;
                }
                ++timedRuns_;
                std::string why;
                if (!trajectories_->record(base::jointPath(*geometric, robot_->dimension()), g.query.duration, prefix,
                                           run, why))
                {
                    progress("query " + std::to_string(g.query.index) + ", run " + std::to_string(g.run) + " of " +
                             g.planner + ": no " + prefix + "trajectory figures (" + why + ")");
                }
            }

            /** The run's validity, and the figures of its query: straight line, field time, reference, and the
                first solution of its trace. */
            void SuiteRun::recordQueryProperties(const GroupRun &g, bool valid,
                                                 ompl::tools::Benchmark::RunProperties &run) const
            {
                const BenchmarkQuery &query = g.query.query;
                run["valid BOOLEAN"] = valid ? "1" : "0";
                run["query INTEGER"] = std::to_string(g.query.index);
                run["run INTEGER"] = std::to_string(g.run);
                run["run seed INTEGER"] = std::to_string(g.seed);
                run["straight metric length REAL"] = robots::formatDouble(g.query.straight);
                run["straight joint length REAL"] = robots::formatDouble((query.goal - query.start).norm());
                run["field time REAL"] = robots::formatDouble(g.fieldGroup ? g.query.fields.seconds : 0.0);
                if (options_.referenceGrid > 0)
                {
                    run["reference metric length REAL"] = robots::formatDouble(g.query.fields.reference);
                }
                run["first solution time REAL"] = robots::formatDouble(
                    g.trace.points.empty() ? std::numeric_limits<double>::quiet_NaN() : g.trace.points.front().time);
                run["first solution metric length REAL"] = robots::formatDouble(
                    g.trace.points.empty() ? std::numeric_limits<double>::infinity() : g.trace.points.front().metric);
            }
        }  // namespace

        std::string queryExperimentName(const std::string &suite, std::size_t query)
        {
            return suite + "/query_" + std::to_string(query);
        }

        std::uint32_t runSeed(std::uint32_t suiteSeed, std::size_t query, unsigned int run)
        {
            // splitmix64's finaliser over the three numbers in turn: nearby pairs get unrelated seeds.
            const auto mix = [](std::uint64_t x)
            {
                x += 0x9e3779b97f4a7c15ULL;
                x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
                x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
                return x ^ (x >> 31);
            };
            const std::uint64_t h = mix(mix(mix(suiteSeed) ^ query) ^ run);
            const auto seed = static_cast<std::uint32_t>(h >> 32);
            return seed == 0 ? 1u : seed;  // ompl::RNG takes no seed 0
        }

        void requireValidShard(unsigned int index, unsigned int count)
        {
            if (count == 0 || index == 0 || index > count)
            {
                throw util::Exception("shard " + std::to_string(index) + "/" + std::to_string(count),
                                      "expected I/N with N >= 1 and 1 <= I <= N");
            }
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
            requireRunnable(options);
            requireValidShard(options.shardIndex, options.shardCount);
            BenchmarkSuiteResult result;
            result.configurations = suiteRunConfigurations(suite, options, result.skipped);
            if (result.configurations.empty())
            {
                throw util::Exception("benchmark suite '" + suite.name + "'",
                                      "has no configuration left to run (" + joinedNames(result.skipped) + ")");
            }
            SuiteRun(suite, options, result).run();
            return result;
        }
    }  // namespace catalogue
}  // namespace ompl_kef
