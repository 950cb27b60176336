/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <chrono>
#include <ostream>
#include <random>
#include <string>

#include "Command.h"
#include "Report.h"
#include "RobotOptions.h"

namespace kef
{
    namespace
    {
        namespace rb = ompl_kef::robots;

        /** --pose x,y,z,qw,qx,qy,qz as a checked pose (quaternion normalised as rb::makeLinkPose() does).
            \throws UsageError naming --pose on a wrong count, a non-number or a quaternion far from unit norm. */
        rb::LinkPose poseFromArgs(const ParsedArgs &args)
        {
            const Eigen::VectorXd v = args.vector("pose");
            if (v.size() != 7)
            {
                throw UsageError("--pose '" + args.value("pose") + "': expected 7 numbers x,y,z,qw,qx,qy,qz, got " +
                                 std::to_string(v.size()));
            }
            try
            {
                return rb::makeLinkPose(v.head<3>(), Eigen::Quaterniond(v[3], v[4], v[5], v[6]), "--pose");
            }
            catch (const ompl_kef::util::Exception &e)
            {
                throw UsageError(e.what());
            }
        }

        /** The solver options of --position-tolerance, --orientation-tolerance and --free-axis. */
        rb::IkOptions ikOptionsFromArgs(const ParsedArgs &args)
        {
            rb::IkOptions options;
            options.positionTolerance = args.real("position-tolerance");
            options.orientationTolerance = args.real("orientation-tolerance");
            try
            {
                options.freeAxis = rb::parseFreeAxis(args.value("free-axis"));
            }
            catch (const ompl_kef::util::Exception &)
            {
                throw UsageError("--free-axis '" + args.value("free-axis") + "': expected none, x, y or z");
            }
            return options;
        }

        /** --start Q, checked against the robot (its size and its joint bounds, as kef plan checks --start).
            \throws UsageError naming --start. */
        Eigen::VectorXd startFromArgs(const ParsedArgs &args, const rb::RobotModel &robot)
        {
            const Eigen::VectorXd q = args.vector("start");
            if (q.size() != static_cast<Eigen::Index>(robot.dimension()))
            {
                throw UsageError("--start: " + std::to_string(q.size()) + " values; expected " +
                                 std::to_string(robot.dimension()) + " (the joints of robot '" + robot.name() + "')");
            }
            if (!robot.isWithinBounds(q))
            {
                throw UsageError(
                    "--start: a joint is outside its bounds; expected a configuration within the limits "
                    "of robot '" +
                    robot.name() + "'");
            }
            return q;
        }

        std::string joined(const Eigen::VectorXd &v)
        {
            std::string text;
            for (Eigen::Index k = 0; k < v.size(); ++k)
            {
                text += (k == 0 ? "" : ",") + rb::formatDouble(v[k]);
            }
            return text;
        }

        Report ikReport(const rb::RobotModel &robot, int link, const Eigen::VectorXd &pose, const rb::IkResult &r,
                        double seconds)
        {
            const auto num = [](double v) { return numberText(v, 10); };
            const std::string &linkName = robot.linkNames()[static_cast<std::size_t>(link)];
            Report report(24);
            report.add("robot", robot.name(), "robot", robot.name())
                .add("link", linkName, "link", linkName)
                .add("pose", pose, "pose", joined(pose))
                .row("solved", r.solved ? "yes" : "no")
                .add("configuration", r.q, "configuration", joined(r.q))
                .add("position_error", r.positionError, "position error (m)", num(r.positionError))
                .add("orientation_error", r.orientationError, "orientation error (rad)", num(r.orientationError))
                .add("iterations", r.iterations, "iterations", std::to_string(r.iterations))
                .row("restarts", std::to_string(r.restarts))
                .add("time_s", seconds, "time (s)", num(seconds))
                .json("solved", r.solved);
            return report;
        }

        /** `kef ik`: every option checked, then one solve. Prints the report; an unreachable pose is then refused
            as bad input (exit 2) with the best errors found. */
        int runIk(const ParsedArgs &args, std::ostream &out)
        {
            const rb::LinkPose target = poseFromArgs(args);
            const rb::IkOptions options = ikOptionsFromArgs(args);
            const unsigned int seed = args.count("seed");
            const auto robot = loadRobotFromArgs(args);
            const int link = placedLinkFromArgs(args, *robot, "link");
            std::mt19937_64 rng(seed != 0 ? seed : std::random_device{}());
            const auto data = robot->createData();
            const Eigen::VectorXd start =
                args.has("start") ? startFromArgs(args, *robot)
                                  : ompl_kef::util::uniformInBox(rng, robot->lowerBounds(), robot->upperBounds());
            const auto begin = std::chrono::steady_clock::now();
            const rb::IkResult r = rb::solveInverseKinematics(*robot, *data, link, target, start, options, rng);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

            Eigen::VectorXd pose(7);
            pose << target.position, target.orientation.w(), target.orientation.x(), target.orientation.y(),
                target.orientation.z();
            ikReport(*robot, link, pose, r, seconds).print(out, args.has("json"));
            if (!r.solved)
            {
                throw ompl_kef::util::Exception(
                    "--pose", "not reached within the tolerances after " + std::to_string(r.restarts) +
                                  " restarts; best position error " + rb::formatDouble(r.positionError) +
                                  " m, orientation error " + rb::formatDouble(r.orientationError) + " rad");
            }
            return EXIT_OK;
        }
    }  // namespace

    Command makeIkCommand()
    {
        Command c;
        c.name = "ik";
        c.summary =
            "Inverse kinematics: a joint configuration within the limits that puts a link (default: the robot's "
            "tool frame) at a pose, by damped least squares with random restarts.";
        c.options = robotOptionSpecs();
        const std::vector<OptionSpec> own = {
            {"pose", "X,Y,Z,QW,QX,QY,QZ", "target pose in the world frame: position (m) and unit quaternion", true},
            {"link", "LINK",
             "link to place (default: --tip, else the robot's tool frame: panda_hand_tcp for franka, else its last "
             "link)"},
            {"start", "Q", "first configuration the solver starts from (default: random within the limits)"},
            {"free-axis", "none|x|y|z",
             "rotation about this axis of the link frame is free (only its direction counts)", false, "none"},
            {"position-tolerance", "M", "largest position error of a solution (m)", false, "0.0001",
             realIn(0.0, NO_LIMIT, true, false, "a tolerance > 0 (m)")},
            {"orientation-tolerance", "RAD", "largest orientation error of a solution (rad)", false, "0.001",
             realIn(0.0, NO_LIMIT, true, false, "a tolerance > 0 (rad)")},
            {"seed", "N", "random seed of the starts (0: nondeterministic)", false, "1", integerIn(0, 4294967295u)},
            {"json", "",
             "print one JSON object (robot, link, pose, configuration, position_error, orientation_error, "
             "iterations, time_s, solved)"},
        };
        c.options.insert(c.options.end(), own.begin(), own.end());
        c.run = runIk;
        return c;
    }
}  // namespace kef
