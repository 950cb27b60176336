/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/field/Grid.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <ostream>

#include "Command.h"
#include "NeuralModels.h"
#include "OutputFile.h"
#include "PlanGoal.h"
#include "PlanRefinement.h"
#include "PlanTrajectory.h"
#include "Report.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    namespace
    {
        namespace ob = ompl::base;
        using Clock = std::chrono::steady_clock;

        /** The options of `kef plan`, every one checked before the robot is loaded. */
        struct PlanOptions
        {
            std::string plannerName, objectiveName, heuristicName;
            bool neuralHeuristic{false};
            ompl_kef::base::HeuristicMode mode{ompl_kef::base::HeuristicMode::NONE};
            double seconds{0.0}, resolution{0.0}, fieldScale{0.0};
            unsigned int seed{0}, fieldGrid{0};
            std::string fieldSeeds;
        };

        PlanOptions readPlanOptions(const ParsedArgs &args)
        {
            PlanOptions o;
            o.plannerName = args.value("planner");
            o.objectiveName = args.value("objective");
            o.heuristicName = args.value("heuristic");
            requireKnownName(o.plannerName, ompl_kef::catalogue::plannerNames(), "--planner");
            requireKnownName(o.objectiveName, ompl_kef::catalogue::objectiveNames(), "--objective");
            // kef plan's own list: the library's parser knows none, admissible and field, not neural.
            if (o.heuristicName != "none" && o.heuristicName != "admissible" && o.heuristicName != "field" &&
                o.heuristicName != "neural")
            {
                throw UsageError("--heuristic '" + o.heuristicName +
                                 "': unknown; expected none, admissible, field or neural");
            }
            if (ompl_kef::catalogue::isStockObjective(o.objectiveName))
            {
                // OMPL's own heuristics only: nothing of ours to choose.
                if (args.has("heuristic") && o.heuristicName != "none")
                {
                    throw UsageError("--heuristic " + o.heuristicName + ": does not apply to --objective " +
                                     o.objectiveName + " (OMPL's default heuristics); expected none");
                }
                o.heuristicName = "none";
            }
            o.neuralHeuristic = o.heuristicName == "neural";
            o.mode = o.neuralHeuristic ? ompl_kef::base::HeuristicMode::FIELD
                                       : ompl_kef::base::parseHeuristicMode(o.heuristicName);
            if (o.neuralHeuristic && !args.has("model"))
            {
                throw UsageError("--heuristic neural needs --model FILE|NAME");
            }
            // Options that would do nothing are refused, as --model without a neural heuristic or KEF is.
            refuseOptionsThatDoNotApply(args, {"refine-time", "refine-candidates"}, args.has("refine"),
                                        "applies with --refine; expected --refine too");
            refuseOptionsThatDoNotApply(args, {"field-grid", "field-seeds"}, o.heuristicName == "field",
                                        "applies with --heuristic field only");
            refuseOptionsThatDoNotApply(args, {"field-scale"}, o.heuristicName == "field" || o.neuralHeuristic,
                                        "applies with --heuristic field or neural only");
            // --refine-candidates K > 1 offers the model's repaired flow as a candidate.
            const bool flowCandidate = args.has("refine") && planRefineCandidates(args) > 1;
            refuseOptionsThatDoNotApply(
                args, {"model"},
                o.neuralHeuristic || o.plannerName == "KEF" || args.value("goal-choice") == "energy" || flowCandidate,
                "used by --heuristic neural or --planner KEF only (and by --goal-choice energy "
                "and --refine --refine-candidates K > 1)");
            o.seconds = args.real("time");
            planRefineTime(args);
            planRefineCandidates(args);
            o.resolution = args.real("resolution");
            o.fieldScale = args.real("field-scale");
            o.seed = args.count("seed");
            o.fieldGrid = args.count("field-grid");
            o.fieldSeeds = args.value("field-seeds");
            if (o.fieldSeeds != "goal" && o.fieldSeeds != "goal,start")
            {
                throw UsageError("--field-seeds " + o.fieldSeeds + ": expected goal or goal,start");
            }
            return o;
        }

        /** The planning problem of the options: planner, objective, start and goal, and the collision model
            (robot geometry, allowed collisions, scene: one model for the planner and the field mask) as the validity
            checker. For a region goal (--goal-choice region) the goal is the pose's region of up to \p samples IK
            solutions, returned; null otherwise. */
        ompl_kef::base::PoseGoalPtr setUpProblem(
            const PlanOptions &o, const std::shared_ptr<const ompl_kef::collision::CollisionChecker> &collision,
            const ompl_kef::robots::RobotModelConstPtr &robot, const Eigen::VectorXd &start, const PlanGoal &goal,
            unsigned int samples, ompl_kef::catalogue::KefSetup &ks)
        {
            ks.setPlannerName(o.plannerName);
            ks.setObjectiveName(o.objectiveName);
            const auto si = ks.getSpaceInformation();
            if (!goal.region)
            {
                ks.setStartAndGoal(start, goal.configuration);
                requireValid(*collision, goal.configuration, "--goal");
            }
            ks.setStateValidityChecker(std::make_shared<ompl_kef::collision::CollisionValidityChecker>(si, collision));
            si->setStateValidityCheckingResolution(o.resolution);
            if (!goal.region)
            {
                ks.checkStartAndGoalValid();
                return nullptr;
            }
            ob::ScopedState<> s(ks.getStateSpace());
            ompl_kef::base::stateVector(s.get(), robot->dimension()) = start;
            ks.setStartState(s);
            ompl_kef::base::PoseGoalPtr region = makeRegionGoal(si, robot, goal, samples, o.seed);
            ks.setGoal(region);
            return region;
        }

        /** The --model field, which must be of the plan's robot; adds its load time to \p fieldTime. */
        ompl_kef::field::PairwiseEnergyFieldConstPtr loadPlanModel(const ParsedArgs &args,
                                                                   const ompl_kef::robots::RobotModelConstPtr &robot,
                                                                   double &fieldTime)
        {
            const auto t0 = Clock::now();
            // With the plan's robot: a model of a URDF robot reads its metric from it.
            const LoadedNeuralModel loaded = loadNeuralModelForKef(args.value("model"), robot);
            if (loaded.model.field->robotName() != robot->name() ||
                loaded.model.field->dimension() != robot->dimension())
            {
                throw UsageError("--model " + args.value("model") + ": a model of robot '" +
                                 loaded.model.field->robotName() + "' (" +
                                 std::to_string(loaded.model.field->dimension()) + " joints); expected robot '" +
                                 robot->name() + "'");
            }
            fieldTime = std::chrono::duration<double>(Clock::now() - t0).count();
            return loaded.model.field;
        }

        /** Refuses --heuristic field for a robot of more planned joints than a fast-marching grid has axes. */
        void requireFastMarchingDimension(const PlanOptions &o, const ompl_kef::robots::RobotModel &robot)
        {
            if (o.heuristicName == "field" && robot.dimension() > ompl_kef::field::Grid::MAX_DIMENSION)
            {
                throw UsageError("--heuristic field: fast marching covers 1 to " +
                                 std::to_string(ompl_kef::field::Grid::MAX_DIMENSION) + " joints; robot '" +
                                 robot.name() + "' plans " + std::to_string(robot.dimension()) +
                                 " (--heuristic neural --model M is the field in any dimension)");
            }
        }

        /** The heuristic of --heuristic: the neural field, a fast-marching field built now (its build time in
            \p fieldTime), or the library's own. */
        void setHeuristic(const PlanOptions &o, const ompl_kef::robots::RobotModelConstPtr &robot,
                          const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                          const ompl_kef::field::PairwiseEnergyFieldConstPtr &neuralField,
                          ompl_kef::catalogue::KefSetup &ks, double &fieldTime)
        {
            if (o.neuralHeuristic)
            {
                if (o.objectiveName != "energy")
                {
                    throw UsageError("--heuristic neural needs --objective energy (the field measures metric length)");
                }
                ks.setHeuristic(o.mode, std::make_shared<ompl_kef::base::FieldHeuristic>(neuralField, o.fieldScale));
                return;
            }
            if (o.mode != ompl_kef::base::HeuristicMode::FIELD)
            {
                ks.setHeuristic(o.mode);
                return;
            }
            if (o.objectiveName != "energy")
            {
                throw UsageError("--heuristic field needs --objective energy (the field measures metric length)");
            }
            const auto t0 = Clock::now();
            ompl_kef::planners::FastMarchingHeuristicOptions fo;
            fo.nodesPerJoint = o.fieldGrid;
            fo.scale = o.fieldScale;
            fo.seedStart = o.fieldSeeds == "goal,start";
            // The same obstacle mask as the planner: its own validity checker at every node.
            fo.obstacleMask = true;
            const auto si = ks.getSpaceInformation();
            si->setup();
            ks.setHeuristic(o.mode, ompl_kef::planners::buildFastMarchingHeuristic(si, *robot, start, goal, fo));
            fieldTime = std::chrono::duration<double>(Clock::now() - t0).count();
        }

        /** The cost-over-time trace of a solve: (seconds, metric length) of the planner's intermediate solutions,
            each also offered to --refine-candidates' collector when there is one. */
        struct PlanTrace
        {
            std::vector<std::vector<double>> points;
            std::unique_ptr<ompl_kef::robots::RobotData> data;
            Clock::time_point solveStart;
            ompl_kef::planners::CandidateRefinement *candidates{nullptr};
        };

        /** An intermediate solution to a goal region as a joint path from \p start: reversed when it ends nearer to
            \p start than it begins, and \p start put first when it is missing. */
        ompl_kef::robots::JointPath regionIntermediatePath(const std::vector<const ob::State *> &states,
                                                           const Eigen::VectorXd &start)
        {
            const auto n = static_cast<unsigned int>(start.size());
            ompl_kef::robots::JointPath p;
            for (const ob::State *state : states)
            {
                p.push_back(ompl_kef::base::stateVector(state, n));
            }
            if (!p.empty() && (p.back() - start).norm() < (p.front() - start).norm())
            {
                std::reverse(p.begin(), p.end());
            }
            if (p.empty() || (p.front() - start).norm() > 1e-12)
            {
                p.insert(p.begin(), start);
            }
            return p;
        }

        /** Solves for \p seconds, recording the planner's intermediate solutions in \p trace (which must outlive
            \p ks's problem definition's use of it). \return the status and the solve time. */
        std::pair<ob::PlannerStatus, double> solveWithTrace(ompl_kef::catalogue::KefSetup &ks,
                                                            const ompl_kef::robots::RobotModelConstPtr &robot,
                                                            const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                                                            double seconds, PlanTrace &trace)
        {
            trace.data = robot->createData();
            // Planners differ in what an intermediate solution holds: RRT* leaves out both end points, others
            // report goal first. Orient the path start -> goal and add missing end points before scoring it (a
            // region goal, given empty: orient it from the start, whose end is where it reached the region).
            auto toJointPath = [&start, &goal](const std::vector<const ob::State *> &states)
            {
                return goal.size() == 0 ? regionIntermediatePath(states, start)
                                        : ompl_kef::catalogue::intermediateJointPath(states, start, goal);
            };
            ks.getProblemDefinition()->setIntermediateSolutionCallback(
                [&trace, robot, toJointPath](const ob::Planner *, const std::vector<const ob::State *> &states,
                                             const ob::Cost &)
                {
                    const double t = std::chrono::duration<double>(Clock::now() - trace.solveStart).count();
                    const ompl_kef::robots::JointPath path = toJointPath(states);
                    const double metric = ompl_kef::robots::pathMetricLength(*robot, *trace.data, path);
                    trace.points.push_back({t, metric});
                    if (trace.candidates != nullptr)
                    {
                        try
                        {
                            trace.candidates->addCandidate(path, ompl_kef::planners::CandidateSource::INTERMEDIATE,
                                                           metric);
                        }
                        catch (const ompl_kef::util::Exception &)
                        {
                            // Not a usable candidate (fewer than two states, a non-finite one): skipped.
                        }
                    }
                });
            trace.solveStart = Clock::now();
            const ob::PlannerStatus status = ks.solve(seconds);
            const double elapsed = std::chrono::duration<double>(Clock::now() - trace.solveStart).count();
            return {status, elapsed};
        }

        /** The solution path after --refine: its states, and interpolated at the motion validator's resolution. */
        struct PlannedPath
        {
            ompl_kef::robots::JointPath waypoints;
            ompl_kef::robots::JointPath path;
            bool valid{false};
            PlanRefinement refinement;
        };

        PlannedPath plannedPath(const ParsedArgs &args, ompl_kef::catalogue::KefSetup &ks,
                                const ompl_kef::robots::RobotModelConstPtr &robot,
                                ompl_kef::planners::CandidateRefinement *candidates, bool exact,
                                const ompl_kef::field::PairwiseEnergyField *field)
        {
            PlannedPath planned;
            const auto si = ks.getSpaceInformation();
            ompl::geometric::PathGeometric p = ks.getSolutionPath();
            planned.refinement = refinePlannedPath(args, si, robot, p, candidates, exact, field);
            planned.waypoints = ompl_kef::base::jointPath(p, robot->dimension());
            p.interpolate();  // the states the discrete motion validator checks
            planned.path = ompl_kef::base::jointPath(p, robot->dimension());
            planned.valid = true;
            for (std::size_t i = 0; i < p.getStateCount(); ++i)
            {
                planned.valid = planned.valid && si->isValid(p.getState(i));
            }
            planned.valid = planned.valid && p.check();
            return planned;
        }

        /** What `kef plan` prints: the solve's figures as JSON or as a table. */
        struct PlanFigures
        {
            bool solved{false}, exact{false};
            double metric{0.0}, euclidean{0.0}, elapsed{0.0}, firstTime{0.0}, firstLength{0.0}, fieldTime{0.0};
        };

        /** The lengths of the solution path and the first solution's figures; closes \p trace with the planner's
            final path (before --refine) when its last intermediate solution was not that path. */
        void completeFigures(const ompl_kef::catalogue::KefSetup &ks, const PlannedPath &planned,
                             std::vector<std::vector<double>> &trace, PlanFigures &f)
        {
            f.metric = f.solved ? ks.metricLength(planned.path) : std::numeric_limits<double>::infinity();
            f.euclidean = f.solved ? ompl_kef::robots::pathEuclideanLength(planned.path)
                                   : std::numeric_limits<double>::infinity();
            // The trace is the planner's: before --refine.
            const double plannerMetric =
                planned.refinement.applied ? planned.refinement.report.initialMetricLength : f.metric;
            if (f.solved && (trace.empty() || std::abs(trace.back()[1] - plannerMetric) > 1e-9 * plannerMetric))
            {
                trace.push_back({f.elapsed, plannerMetric});
            }
            f.firstTime = trace.empty() ? std::nan("") : trace.front()[0];
            f.firstLength = trace.empty() ? std::nan("") : trace.front()[1];
        }

        /** Writes --out: the solution path as CSV, or says on stderr that there is none. */
        void writePlannedPath(const ParsedArgs &args, const PlanOptions &o, const std::string &robotName, bool solved,
                              const ompl_kef::robots::JointPath &path)
        {
            if (args.has("out") && solved)
            {
                writeOutputFile("out", args.value("out"),
                                [&](std::ostream &file)
                                {
                                    ompl_kef::robots::writePathCsv(file, path,
                                                                   "kef plan: " + robotName + " " + o.plannerName +
                                                                       " " + o.objectiveName + " " +
                                                                       ompl_kef::base::toString(o.mode));
                                });
            }
            else if (args.has("out"))
            {
                // Said, so that a file left from an earlier run is not taken for this one's path.
                std::cerr << "kef plan: no solution; --out '" << args.value("out") << "' was not written\n";
            }
        }

        Report planReport(const PlanOptions &o, const PlanFigures &f, const PlannedPath &planned,
                          const std::vector<std::vector<double>> &trace)
        {
            const auto num = [](double v) { return numberText(v, 10); };
            const std::string heuristic = o.neuralHeuristic ? std::string("neural") : ompl_kef::base::toString(o.mode);
            Report report(26);
            report.json("solved", f.solved)
                .json("exact", f.exact)
                .add("planner", o.plannerName, "planner", o.plannerName)
                .add("objective", o.objectiveName, "objective", o.objectiveName)
                .add("heuristic", heuristic, "heuristic", heuristic)
                .row("solved", f.solved ? (f.exact ? "exact" : "approximate") : "no")
                .add("metric_length", f.metric, "metric length", num(f.metric))
                .add("euclidean_length", f.euclidean, "euclidean length", num(f.euclidean))
                .add("time_s", f.elapsed, "time (s)", num(f.elapsed))
                .add("first_solution_time_s", f.firstTime, "first solution (s)", num(f.firstTime))
                .add("first_solution_metric_length", f.firstLength, "first metric length", num(f.firstLength))
                .add("valid", planned.valid, "valid", planned.valid ? "yes" : "no")
                .add("states", static_cast<unsigned long>(planned.path.size()), "states",
                     std::to_string(planned.path.size()))
                .json("field_time_s", f.fieldTime)
                .json("trace", trace);
            addRefinementJson(planned.refinement, report.object());
            if (planned.refinement.requested)
            {
                report.row("refined", planned.refinement.applied ? "yes" : "no: " + planned.refinement.error)
                    .row("planner metric length", num(planned.refinement.report.initialMetricLength));
                addCandidateRows(planned.refinement, report);
            }
            if (o.mode == ompl_kef::base::HeuristicMode::FIELD)
            {
                report.row("field time (s)", num(f.fieldTime));
            }
            return report;
        }

        /** The problem of a plan as set up in a KefSetup: its goal, the --model field, and for --goal-choice region
            the goal region and the seconds waited for its samples. */
        struct PlanProblem
        {
            PlanGoal goal;
            ompl_kef::field::PairwiseEnergyFieldConstPtr neuralField;
            ompl_kef::base::PoseGoalPtr region;
            double regionWait{0.0};
        };

        /** Loads --model, chooses the goal, and sets up \p ks (problem, heuristic, KEF's field) for solving; a region
            goal holds its samples on return (waitForRegionSamples()). The field times go to \p f. */
        PlanProblem setUpPlanProblem(const ParsedArgs &args, const PlanOptions &o, const PlanGoalOptions &goalOptions,
                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                     const std::shared_ptr<const ompl_kef::collision::CollisionChecker> &collision,
                                     const Eigen::VectorXd &start, ompl_kef::catalogue::KefSetup &ks, PlanFigures &f)
        {
            PlanProblem p;
            if (args.has("model"))
            {
                p.neuralField = loadPlanModel(args, robot, f.fieldTime);
            }
            p.goal =
                planGoalFromArgs(args, goalOptions, robot, validityPredicate(collision), start, p.neuralField.get());
            p.region = setUpProblem(o, collision, robot, start, p.goal, goalOptions.candidates, ks);
            setHeuristic(o, robot, start, p.goal.configuration, p.neuralField, ks, f.fieldTime);
            ks.setup();
            if (p.neuralField && o.plannerName == "KEF")
            {
                if (auto *kefPlanner = dynamic_cast<ompl_kef::planners::KEF *>(ks.getPlanner().get()))
                {
                    kefPlanner->setPairwiseField(p.neuralField);
                }
            }
            if (p.region)
            {
                p.regionWait = waitForRegionSamples(*p.region, goalOptions.candidates, o.seconds);
            }
            return p;
        }

        /** `kef plan`: every option checked, then the field built (--heuristic field) and the problem solved. */
        int runPlan(const ParsedArgs &args, std::ostream &out)
        {
            // Every option is checked here, before the (possibly long) field build and solve.
            const PlanOptions o = readPlanOptions(args);
            const PlanGoalOptions goalOptions = readPlanGoalOptions(args);
            if (o.seed != 0)
            {
                ompl::RNG::setSeed(o.seed);
            }
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

            const auto robot = loadRobotFromArgs(args);
            requireFastMarchingDimension(o, *robot);
            const PlanTiming timing = planTimingFromArgs(args, robot);
            const Eigen::VectorXd start = args.vector("start");
            const auto collision = loadCollisionFromArgs(args, robot);
            requireValid(*collision, start, "--start");
            PlanFigures f;
            ompl_kef::catalogue::KefSetup ks(robot);
            PlanProblem problem = setUpPlanProblem(args, o, goalOptions, robot, collision, start, ks, f);

            PlanTrace trace;
            const auto candidates = planCandidates(args, ks.getSpaceInformation(), robot);
            trace.candidates = candidates.get();
            const auto [status, elapsed] =
                solveWithTrace(ks, robot, start, problem.goal.configuration, o.seconds, trace);
            f.elapsed = elapsed;
            f.solved = status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
            f.exact = status == ob::PlannerStatus::EXACT_SOLUTION;

            PlannedPath planned;
            if (f.solved)
            {
                planned = plannedPath(args, ks, robot, candidates.get(), f.exact, problem.neuralField.get());
            }
            if (problem.region)
            {
                completeRegionGoal(*problem.region, f.solved ? planned.waypoints.back() : Eigen::VectorXd(),
                                   problem.regionWait, problem.goal);
            }
            completeFigures(ks, planned, trace.points, f);
            writePlannedPath(args, o, robot->name(), f.solved, planned.path);
            Report report = planReport(o, f, planned, trace.points);
            addPlanGoalReport(problem.goal, report);
            const std::string timingError =
                timing.requested && f.exact && planned.valid
                    ? timePlannedPath(args, timing, ks.getSpaceInformation(), planned.waypoints, report)
                    : std::string();
            if (timing.requested && !(f.exact && planned.valid))
            {
                report.row("trajectory", "none: no exact, valid solution to time");
            }
            report.print(out, args.has("json"));
            if (!timingError.empty())
            {
                // The plan is printed (and --out written); the timing it was asked for is refused as bad input.
                throw UsageError(timingError);
            }
            return EXIT_OK;
        }
    }  // namespace

    Command makePlanCommand()
    {
        Command c;
        c.name = "plan";
        c.summary =
            "Plan a minimal-kinetic-energy (or minimal joint-length) path with an OMPL planner: the cost is the "
            "metric length on the mass-matrix manifold (Eq. (1) of the KEF paper).";
        c.options = robotOptionSpecs();
        const std::vector<OptionSpec> own = {
            {"start", "Q", "start configuration, comma-separated", true},
            sceneOptionSpec(),
            {"planner", "NAME", "one of: " + ompl_kef::catalogue::joinedNames(ompl_kef::catalogue::plannerNames()),
             false, "BITstar"},
            {"objective", "NAME",
             "energy (metric length), length (joint-space length), or the stock OMPL baselines stock-energy (a plain "
             "kinetic-energy objective) and stock-length (OMPL's PathLengthOptimizationObjective), which take "
             "OMPL's default heuristics (--heuristic none)",
             false, "energy"},
            {"heuristic", "MODE",
             "none, admissible (sqrt(lambda_min)|dq|), field (fast-marching field at the goal) or neural (the "
             "--model field U(q, goal))",
             false, "admissible"},
            {"model", "FILE|NAME",
             "neural model (a file, or planar2 / franka) for --heuristic neural, and the field the KEF planner "
             "follows by gradient flow"},
            {"field-scale", "S", "scale (0, 1] of the field heuristic", false, "0.99",
             realIn(0.0, 1.0, true, false, "a scale in (0, 1]")},
            {"field-grid", "N", "fast-marching nodes per joint for --heuristic field", false, "201",
             integerIn(3, 100000)},
            {"field-seeds", "LIST", "fields for --heuristic field: goal (cost-to-go) or goal,start (also cost-to-come)",
             false, "goal,start"},
            {"resolution", "F",
             "state validity checking resolution: motions are checked every F of the joint-space extent", false,
             "0.002", resolutionFraction()},
            {"time", "SECONDS", "planning time (at most 1000000)", false, "1", timeSeconds()},
            {"seed", "N", "random seed (0: nondeterministic)", false, "1", integerIn(0, 4294967295u)},
            {"out", "FILE", "write the path as CSV, interpolated at the motion validator's resolution"},
            {"json", "",
             "print one JSON object (solved, exact, planner, objective, heuristic, metric_length, ..., trace; with "
             "--goal-pose also goal_configuration, goal_pose_error, goal_choice, goal_candidates, goal_time_s, and "
             "for --goal-choice energy goal_geodesic_length, goal_candidate_geodesic_lengths; with --trajectory the "
             "kef time keys, or trajectory_error when the path cannot be timed)"},
        };
        c.options.insert(c.options.end(), own.begin(), own.end());
        const std::vector<OptionSpec> goal = planGoalOptionSpecs();
        c.options.insert(c.options.end(), goal.begin(), goal.end());
        const std::vector<OptionSpec> collisionSetup = collisionOptionSpecs();
        c.options.insert(c.options.end(), collisionSetup.begin(), collisionSetup.end());
        const std::vector<OptionSpec> refine = planRefineOptionSpecs();
        c.options.insert(c.options.end(), refine.begin(), refine.end());
        const std::vector<OptionSpec> timing = planTrajectoryOptionSpecs();
        c.options.insert(c.options.end(), timing.begin(), timing.end());
        c.run = runPlan;
        return c;
    }
}  // namespace kef
