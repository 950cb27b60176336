/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "PlanGoal.h"

#include <ompl_kef/planners/GoalChoice.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "RobotOptions.h"

namespace kef
{
    namespace
    {
        namespace rb = ompl_kef::robots;

        /** --goal-pose as a pose: 3 numbers (position only) or 7 (position and w, x, y, z). */
        void readPose(const ParsedArgs &args, PlanGoalOptions &o)
        {
            const Eigen::VectorXd v = args.vector("goal-pose");
            if (v.size() != 3 && v.size() != 7)
            {
                throw UsageError("--goal-pose '" + args.value("goal-pose") +
                                 "': expected 3 numbers x,y,z or 7 x,y,z,qw,qx,qy,qz, got " + std::to_string(v.size()));
            }
            o.ik.positionOnly = v.size() == 3;
            const Eigen::Quaterniond q =
                o.ik.positionOnly ? Eigen::Quaterniond::Identity() : Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
            try
            {
                o.pose = rb::makeLinkPose(v.head<3>(), q, "--goal-pose");
            }
            catch (const ompl_kef::util::Exception &e)
            {
                throw UsageError(e.what());
            }
        }

        /** --goal-choice region: refuses what plans to one goal configuration (KEF's field, the fields of
            --heuristic field and neural, the straight line of --refine-candidates). */
        void refuseWhatNeedsOneGoalConfiguration(const ParsedArgs &args)
        {
            const std::string expected = "; expected --goal-choice first, nearest or energy with it";
            if (args.value("planner") == "KEF")
            {
                throw UsageError("--goal-choice region: --planner KEF follows a field to one goal configuration" +
                                 expected);
            }
            const std::string heuristic = args.value("heuristic");
            if (heuristic == "field" || heuristic == "neural")
            {
                throw UsageError("--goal-choice region: --heuristic " + heuristic +
                                 " is a field of the distance to one goal configuration" + expected);
            }
            refuseOptionsThatDoNotApply(args, {"refine-candidates"}, false,
                                        "its candidates include the straight line to one goal configuration; not "
                                        "with --goal-choice region");
        }
    }  // namespace

    std::vector<OptionSpec> planGoalOptionSpecs()
    {
        return {
            {"goal", "Q", "goal configuration, comma-separated (or --goal-pose)"},
            {"goal-pose", "X,Y,Z[,QW,QX,QY,QZ]",
             "goal pose of --goal-link in the world frame: position (m), and unit quaternion (without it, any "
             "orientation)"},
            {"goal-link", "LINK",
             "link that --goal-pose places (default: --tip, else the robot's tool frame: panda_hand_tcp for franka, "
             "else its last link)"},
            {"position-tolerance", "M", "largest position error of a --goal-pose solution (m)", false, "0.0001",
             realIn(0.0, NO_LIMIT, true, false, "a tolerance > 0 (m)")},
            {"orientation-tolerance", "RAD", "largest orientation error of a --goal-pose solution (rad)", false,
             "0.001", realIn(0.0, NO_LIMIT, true, false, "a tolerance > 0 (rad)")},
            {"free-axis", "none|x|y|z", "--goal-pose: rotation about this axis of the link frame is free", false,
             "none"},
            {"goal-choice", "first|nearest|energy|region",
             "--goal-pose: plan to the first collision-free IK solution found, to the one nearest to --start in "
             "joint space among --goal-candidates, to the least-energy one (energy-aware IK from them: the "
             "--model field's U(q, start), else the metric length of the straight segment), or to the pose itself "
             "(region: the planner's goal is the pose's region of up to --goal-candidates collision-free IK "
             "solutions, and it chooses among them)",
             false, "nearest"},
            {"goal-candidates", "K",
             "distinct collision-free IK solutions nearest and energy choose among, or region's goal samples", false,
             "8", integerIn(1, 1000)},
        };
    }

    PlanGoalOptions readPlanGoalOptions(const ParsedArgs &args)
    {
        PlanGoalOptions o;
        o.fromPose = args.has("goal-pose");
        if (o.fromPose == args.has("goal"))
        {
            throw UsageError(o.fromPose ? "--goal and --goal-pose: expected one of them, not both"
                                        : "--goal or --goal-pose: expected one of them");
        }
        refuseOptionsThatDoNotApply(
            args,
            {"goal-link", "position-tolerance", "orientation-tolerance", "free-axis", "goal-choice", "goal-candidates"},
            o.fromPose, "applies with --goal-pose only");
        if (!o.fromPose)
        {
            return o;
        }
        readPose(args, o);
        refuseOptionsThatDoNotApply(args, {"orientation-tolerance", "free-axis"}, !o.ik.positionOnly,
                                    "applies with an orientation (--goal-pose x,y,z,qw,qx,qy,qz) only");
        o.ik.positionTolerance = args.real("position-tolerance");
        o.ik.orientationTolerance = args.real("orientation-tolerance");
        try
        {
            o.ik.freeAxis = rb::parseFreeAxis(args.value("free-axis"));
        }
        catch (const ompl_kef::util::Exception &)
        {
            throw UsageError("--free-axis '" + args.value("free-axis") + "': expected none, x, y or z");
        }
        o.choice = args.value("goal-choice");
        if (o.choice != "first" && o.choice != "nearest" && o.choice != "energy" && o.choice != "region")
        {
            throw UsageError("--goal-choice '" + o.choice + "': expected first, nearest, energy or region");
        }
        if (o.choice == "energy" && o.ik.positionOnly)
        {
            throw UsageError("--goal-choice energy: needs an orientation (--goal-pose x,y,z,qw,qx,qy,qz)");
        }
        refuseOptionsThatDoNotApply(args, {"goal-candidates"}, o.choice != "first",
                                    "applies with --goal-choice nearest, energy or region only");
        o.candidates = o.choice == "first" ? 1u : args.count("goal-candidates");
        if (o.choice == "region")
        {
            refuseWhatNeedsOneGoalConfiguration(args);
        }
        return o;
    }

    PlanGoal planGoalFromArgs(const ParsedArgs &args, const PlanGoalOptions &options,
                              const ompl_kef::robots::RobotModelConstPtr &robot,
                              const std::function<bool(const Eigen::VectorXd &)> &validity,
                              const Eigen::VectorXd &start, const ompl_kef::field::PairwiseEnergyField *field)
    {
        PlanGoal goal;
        if (!options.fromPose)
        {
            goal.configuration = args.vector("goal");
            return goal;
        }
        goal.fromPose = true;
        goal.choice = options.choice;
        ompl_kef::base::PoseTarget target;
        target.link = placedLinkFromArgs(args, *robot, "goal-link");
        target.pose = options.pose;
        target.ik = options.ik;
        goal.link = robot->linkNames()[static_cast<std::size_t>(target.link)];
        if (options.choice == "region")
        {
            goal.region = true;
            goal.target = target;
            return goal;
        }
        const unsigned int seed = args.count("seed");
        ompl_kef::planners::PoseGoalChoiceOptions choice;
        choice.mode = ompl_kef::planners::parseGoalChoice(options.choice);
        choice.candidates = options.candidates;
        choice.seed = seed != 0 ? seed : std::random_device{}();
        choice.label = "--goal-pose";
        const ompl_kef::planners::PoseGoalChoice chosen =
            ompl_kef::planners::choosePoseGoal(robot, target, validity, start, field, choice);
        goal.configuration = chosen.configuration;
        goal.error = chosen.error;
        goal.candidates = chosen.candidates;
        goal.time = chosen.time;
        goal.geodesicLength = chosen.geodesicLength;
        goal.candidateGeodesicLengths = chosen.candidateGeodesicLengths;
        return goal;
    }

    ompl_kef::base::PoseGoalPtr makeRegionGoal(const ompl::base::SpaceInformationPtr &si,
                                               const ompl_kef::robots::RobotModelConstPtr &robot, const PlanGoal &goal,
                                               unsigned int samples, unsigned int seed)
    {
        ompl_kef::base::PoseGoalOptions options;
        options.maxSamples = samples;
        options.seed = seed != 0 ? seed : std::random_device{}();
        return std::make_shared<ompl_kef::base::PoseGoal>(si, robot, goal.target, options);
    }

    double waitForRegionSamples(const ompl_kef::base::PoseGoal &region, unsigned int samples, double seconds)
    {
        const auto begin = std::chrono::steady_clock::now();
        const auto waited = [&begin]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        while (region.getStateCount() < samples && region.isSampling() && waited() < seconds)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (!region.hasStates())
        {
            throw ompl_kef::util::Exception(
                "--goal-pose", std::string("no collision-free inverse-kinematics solution ") +
                                   (region.isSampling() ? "within --time " + rb::formatDouble(seconds) + " s"
                                                        : "in " + std::to_string(region.solves()) + " solves") +
                                   "; expected a reachable pose");
        }
        return waited();
    }

    void completeRegionGoal(const ompl_kef::base::PoseGoal &region, const Eigen::VectorXd &reached, double time,
                            PlanGoal &goal)
    {
        goal.candidates = region.getStateCount();
        goal.time = time;
        goal.configuration = reached;
        if (reached.size() == 0)
        {
            goal.error = {std::nan(""), std::nan("")};  // printed as null: no path, no final state
            return;
        }
        const auto data = region.robot()->createData();
        goal.error = ompl_kef::base::poseTargetError(*region.robot(), *data, region.target(), reached);
    }

    void addPlanGoalReport(const PlanGoal &goal, Report &report)
    {
        if (!goal.fromPose)
        {
            return;
        }
        std::string q;
        for (Eigen::Index k = 0; k < goal.configuration.size(); ++k)
        {
            q += (k == 0 ? "" : ",") + rb::formatDouble(goal.configuration[k]);
        }
        JsonObject error;
        error.add("position", goal.error.position).add("orientation", goal.error.orientation);
        report.add("goal_configuration", goal.configuration, "goal configuration", q)
            .add("goal_pose_error", error, "goal pose error",
                 rb::formatDouble(goal.error.position) + " m, " + rb::formatDouble(goal.error.orientation) + " rad")
            .add("goal_choice", goal.choice, "goal choice", goal.choice + " (link " + goal.link + ")")
            .add("goal_candidates", static_cast<unsigned long>(goal.candidates), "goal candidates",
                 std::to_string(goal.candidates))
            .add("goal_time_s", goal.time, "goal choice time (s)", rb::formatDouble(goal.time));
        if (goal.choice == "energy")
        {
            report
                .add("goal_geodesic_length", goal.geodesicLength, "goal geodesic length",
                     rb::formatDouble(goal.geodesicLength))
                .json("goal_candidate_geodesic_lengths", goal.candidateGeodesicLengths);
        }
    }
}  // namespace kef
