/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/geometric/BenchmarkSuites.h>
#include <ompl_kef/geometric/FastMarchingHeuristic.h>
#include <ompl_kef/geometric/KEF.h>
#include <ompl_kef/geometric/KefSetup.h>
#include <ompl_kef/geometric/PlannerFactory.h>
#include <ompl_kef/io/PathCsv.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <ostream>

#include "Command.h"
#include "Json.h"
#include "NeuralModels.h"
#include "OutputFile.h"
#include "PlanRefinement.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    namespace
    {
        namespace ob = ompl::base;
        using Clock = std::chrono::steady_clock;

        double positiveNumber(const ParsedArgs &args, const std::string &name)
        {
            const double v = args.number(name);
            if (!(v > 0.0))
            {
                throw UsageError("--" + name + " " + args.value(name) + ": expected a positive number");
            }
            return v;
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
            {"goal", "Q", "goal configuration, comma-separated", true},
            sceneOptionSpec(),
            {"planner", "NAME", "one of: " + ompl_kef::geometric::joinedNames(ompl_kef::geometric::plannerNames()),
             false, "BITstar"},
            {"objective", "NAME", "energy (metric length) or length (joint-space length)", false, "energy"},
            {"heuristic", "MODE",
             "none, admissible (sqrt(lambda_min)|dq|), field (fast-marching field at the goal) or neural (the "
             "--model field U(q, goal))",
             false, "admissible"},
            {"model", "FILE|NAME",
             "neural model (a file, or planar2 / franka) for --heuristic neural, and the field the KEF planner "
             "follows by gradient flow"},
            {"field-scale", "S", "scale (0, 1] of the field heuristic", false, "0.99"},
            {"field-grid", "N", "fast-marching nodes per joint for --heuristic field", false, "201"},
            {"field-seeds", "LIST", "fields for --heuristic field: goal (cost-to-go) or goal,start (also cost-to-come)",
             false, "goal,start"},
            {"resolution", "F",
             "state validity checking resolution: motions are checked every F of the joint-space extent", false,
             "0.002"},
            {"time", "SECONDS", "planning time (at most 1000000)", false, "1"},
            {"seed", "N", "random seed (0: nondeterministic)", false, "1"},
            {"out", "FILE", "write the path as CSV, interpolated at the motion validator's resolution"},
            {"json", "",
             "print one JSON object (solved, exact, planner, objective, heuristic, metric_length, ..., trace)"},
        };
        c.options.insert(c.options.end(), own.begin(), own.end());
        const std::vector<OptionSpec> collisionSetup = collisionOptionSpecs();
        c.options.insert(c.options.end(), collisionSetup.begin(), collisionSetup.end());
        const std::vector<OptionSpec> refine = planRefineOptionSpecs();
        c.options.insert(c.options.end(), refine.begin(), refine.end());
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            const std::string plannerName = args.value("planner");
            const std::string objectiveName = args.value("objective");
            const std::string heuristicName = args.value("heuristic");
            // kef plan's own list: the library's parser knows none, admissible and field, not neural.
            if (heuristicName != "none" && heuristicName != "admissible" && heuristicName != "field" &&
                heuristicName != "neural")
            {
                throw UsageError("--heuristic '" + heuristicName +
                                 "': unknown; expected none, admissible, field or neural");
            }
            const bool neuralHeuristic = heuristicName == "neural";
            const ompl_kef::base::HeuristicMode mode = neuralHeuristic
                                                           ? ompl_kef::base::HeuristicMode::FIELD
                                                           : ompl_kef::base::parseHeuristicMode(heuristicName);
            if (neuralHeuristic && !args.has("model"))
            {
                throw UsageError("--heuristic neural needs --model FILE|NAME");
            }
            // Every option is checked here, before the (possibly long) field build and solve. Options that would
            // do nothing are refused, as --model without a neural heuristic or KEF is (they were ignored).
            refuseOptionsThatDoNotApply(args, {"refine-time"}, args.has("refine"),
                                        "applies with --refine; expected --refine too");
            refuseOptionsThatDoNotApply(args, {"field-grid", "field-seeds"}, heuristicName == "field",
                                        "applies with --heuristic field only");
            refuseOptionsThatDoNotApply(args, {"field-scale"}, heuristicName == "field" || neuralHeuristic,
                                        "applies with --heuristic field or neural only");
            refuseOptionsThatDoNotApply(args, {"model"}, neuralHeuristic || plannerName == "KEF",
                                        "used by --heuristic neural or --planner KEF only");
            const double seconds = timeOption(args, "time");
            planRefineTime(args);
            const double resolution = resolutionOption(args);
            const double fieldScale = positiveNumber(args, "field-scale");
            if (fieldScale > 1.0)
            {
                throw UsageError("--field-scale " + args.value("field-scale") + ": expected a scale in (0, 1]");
            }
            const unsigned int seed = countOption(args, "seed", 0, 4294967295u);
            const unsigned int fieldGrid = countOption(args, "field-grid", 3, 100000);
            const std::string fieldSeeds = args.value("field-seeds");
            if (fieldSeeds != "goal" && fieldSeeds != "goal,start")
            {
                throw UsageError("--field-seeds " + fieldSeeds + ": expected goal or goal,start");
            }
            if (seed != 0)
            {
                ompl::RNG::setSeed(seed);
            }
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

            const auto robot = loadRobotFromArgs(args);
            const Eigen::VectorXd start = args.vector("start");
            const Eigen::VectorXd goal = args.vector("goal");
            ompl_kef::geometric::KefSetup ks(robot);
            ks.setPlannerName(plannerName);
            ks.setObjectiveName(objectiveName);
            ks.setStartAndGoal(start, goal);
            const auto si = ks.getSpaceInformation();
            // One collision model (robot geometry, allowed collisions, scene) for the planner and the field mask.
            const auto collision = loadCollisionFromArgs(args, robot);
            requireValid(*collision, start, "--start");
            requireValid(*collision, goal, "--goal");
            ks.setStateValidityChecker(std::make_shared<ompl_kef::collision::CollisionValidityChecker>(si, collision));
            si->setStateValidityCheckingResolution(resolution);
            ks.checkStartAndGoalValid();

            double fieldTime = 0.0;
            ompl_kef::field::PairwiseEnergyFieldConstPtr neuralField;
            if (args.has("model"))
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
                neuralField = loaded.model.field;
                fieldTime = std::chrono::duration<double>(Clock::now() - t0).count();
            }
            if (neuralHeuristic)
            {
                if (objectiveName != "energy")
                {
                    throw UsageError("--heuristic neural needs --objective energy (the field measures metric length)");
                }
                ks.setHeuristic(mode, std::make_shared<ompl_kef::base::FieldHeuristic>(neuralField, fieldScale));
            }
            else if (mode == ompl_kef::base::HeuristicMode::FIELD)
            {
                if (objectiveName != "energy")
                {
                    throw UsageError("--heuristic field needs --objective energy (the field measures metric length)");
                }
                const auto t0 = Clock::now();
                ompl_kef::geometric::FastMarchingHeuristicOptions fo;
                fo.nodesPerJoint = fieldGrid;
                fo.scale = fieldScale;
                fo.seedStart = fieldSeeds == "goal,start";
                // The same obstacle mask as the planner: its own validity checker at every node.
                fo.obstacleMask = true;
                si->setup();
                ks.setHeuristic(mode, ompl_kef::geometric::buildFastMarchingHeuristic(si, *robot, start, goal, fo));
                fieldTime = std::chrono::duration<double>(Clock::now() - t0).count();
            }
            else
            {
                ks.setHeuristic(mode);
            }
            ks.setup();
            if (neuralField && plannerName == "KEF")
            {
                if (auto *kefPlanner = dynamic_cast<ompl_kef::geometric::KEF *>(ks.getPlanner().get()))
                {
                    kefPlanner->setPairwiseField(neuralField);
                }
            }

            // Cost-over-time trace from the planners' intermediate solutions, scored as metric length.
            std::vector<std::vector<double>> trace;
            auto traceData = robot->createData();
            Clock::time_point solveStart;
            const unsigned int n = robot->dimension();
            // Planners differ in what an intermediate solution holds: RRT* leaves out both end points, others
            // report goal first. Orient the path start -> goal and add missing end points before scoring it.
            auto toJointPath = [&start, &goal](const std::vector<const ob::State *> &states)
            { return ompl_kef::geometric::intermediateJointPath(states, start, goal); };
            ks.getProblemDefinition()->setIntermediateSolutionCallback(
                [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost &)
                {
                    const double t = std::chrono::duration<double>(Clock::now() - solveStart).count();
                    trace.push_back({t, ompl_kef::robots::pathMetricLength(*robot, *traceData, toJointPath(states))});
                });
            solveStart = Clock::now();
            const ob::PlannerStatus status = ks.solve(seconds);
            const double elapsed = std::chrono::duration<double>(Clock::now() - solveStart).count();
            const bool solved =
                status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
            const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;

            ompl_kef::robots::JointPath path;
            bool valid = false;
            PlanRefinement refinement;
            if (solved)
            {
                ompl::geometric::PathGeometric p = ks.getSolutionPath();
                refinement = refinePlannedPath(args, si, robot, p);
                p.interpolate();  // the states the discrete motion validator checks
                path = ompl_kef::base::jointPath(p, n);
                valid = true;
                for (std::size_t i = 0; i < p.getStateCount(); ++i)
                {
                    valid = valid && si->isValid(p.getState(i));
                }
                valid = valid && p.check();
            }
            const double metric = solved ? ks.metricLength(path) : std::numeric_limits<double>::infinity();
            const double euclidean =
                solved ? ompl_kef::robots::pathEuclideanLength(path) : std::numeric_limits<double>::infinity();
            // The trace is the planner's: before --refine.
            const double plannerMetric = refinement.applied ? refinement.report.initialMetricLength : metric;
            if (solved && (trace.empty() || std::abs(trace.back()[1] - plannerMetric) > 1e-9 * plannerMetric))
            {
                trace.push_back({elapsed, plannerMetric});
            }
            const double firstTime = trace.empty() ? std::nan("") : trace.front()[0];
            const double firstLength = trace.empty() ? std::nan("") : trace.front()[1];

            if (args.has("out") && solved)
            {
                writeOutputFile("out", args.value("out"),
                                [&](std::ostream &file)
                                {
                                    ompl_kef::io::writePathCsv(file, path,
                                                               "kef plan: " + robot->name() + " " + plannerName + " " +
                                                                   objectiveName + " " +
                                                                   ompl_kef::base::toString(mode));
                                });
            }
            else if (args.has("out"))
            {
                // Said, so that a file left from an earlier run is not taken for this one's path.
                std::cerr << "kef plan: no solution; --out '" << args.value("out") << "' was not written\n";
            }
            if (args.has("json"))
            {
                JsonObject json;
                json.add("solved", solved)
                    .add("exact", exact)
                    .add("planner", plannerName)
                    .add("objective", objectiveName)
                    .add("heuristic", neuralHeuristic ? std::string("neural") : ompl_kef::base::toString(mode))
                    .add("metric_length", metric)
                    .add("euclidean_length", euclidean)
                    .add("time_s", elapsed)
                    .add("first_solution_time_s", firstTime)
                    .add("first_solution_metric_length", firstLength)
                    .add("valid", valid)
                    .add("states", static_cast<unsigned long>(path.size()))
                    .add("field_time_s", fieldTime)
                    .add("trace", trace);
                addRefinementJson(refinement, json);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setprecision(10);
                const auto row = [&out](const std::string &k) -> std::ostream & { return out << std::setw(24) << k; };
                row("planner") << plannerName << "\n";
                row("objective") << objectiveName << "\n";
                row("heuristic") << (neuralHeuristic ? std::string("neural") : ompl_kef::base::toString(mode)) << "\n";
                row("solved") << (solved ? (exact ? "exact" : "approximate") : "no") << "\n";
                row("metric length") << metric << "\n";
                row("euclidean length") << euclidean << "\n";
                row("time (s)") << elapsed << "\n";
                row("first solution (s)") << firstTime << "\n";
                row("first metric length") << firstLength << "\n";
                row("valid") << (valid ? "yes" : "no") << "\n";
                row("states") << path.size() << "\n";
                if (refinement.requested)
                {
                    row("refined") << (refinement.applied ? "yes" : "no: " + refinement.error) << "\n";
                    row("planner metric length") << refinement.report.initialMetricLength << "\n";
                }
                if (mode == ompl_kef::base::HeuristicMode::FIELD)
                {
                    row("field time (s)") << fieldTime << "\n";
                }
            }
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
