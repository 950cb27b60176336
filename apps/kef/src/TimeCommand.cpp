/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/trajectory/PathTimer.h>

#include <ostream>
#include <string>

#include "Command.h"
#include "Report.h"
#include "RobotOptions.h"
#include "TrajectoryOutput.h"

namespace kef
{
    namespace
    {
        namespace rb = ompl_kef::robots;
        namespace tj = ompl_kef::trajectory;

        int runTime(const ParsedArgs &args, std::ostream &out)
        {
            const tj::TimingRequest request = timingRequestFromArgs(args, "mode");
            const auto robot = loadRobotFromArgs(args);
            const rb::PathFile path = rb::readPathCsv(args.value("path"), robot->dimension());
            rb::checkPathForRobot(path, *robot);
            // A path across a continuous joint's seam (as `kef plan --out` writes it, wrapped into the joint's period)
            // is timed as the motion it is: the short way round each step (PathTimer unwraps it).
            const tj::PathTimer timer(robot, timingLimitsFromArgs(args, *robot, args.value("robot")));
            const tj::TimedPath timed = timePathForOptions(timer, path.points, request, args, "mode");
            Report report(26);
            report.add("robot", robot->name(), "robot", robot->name());
            addTrajectoryFigures(report, request.mode, timed);
            if (args.has("out"))
            {
                writeTrajectoryFile("out", args.value("out"), timed, *robot, request);
                report.row("trajectory", args.value("out"));
            }
            if (args.has("poses-out"))
            {
                writePosesFile("poses-out", args.value("poses-out"), timed.trajectory, *robot);
                report.row("poses", args.value("poses-out"));
            }
            report.print(out, args.has("json"));
            return EXIT_OK;
        }
    }  // namespace

    Command makeTimeCommand()
    {
        Command c;
        c.name = "time";
        c.summary =
            "Time a joint-space path: a C2 spline through its points, timed time-optimally (TOPP-RA, rest to rest) "
            "or at constant kinetic energy, under velocity, acceleration and torque limits; prints its energy "
            "figures and writes the sampled trajectory (t, q, qd, qdd, tau).";
        c.options = robotOptionSpecs();
        c.options.insert(
            c.options.end(),
            {
                {"path", "FILE", "CSV path, one configuration per line (at least two points)", true},
                {"mode", "MODE", "time-optimal (fastest under the limits, rest to rest) or constant-energy", false,
                 tj::toString(tj::TimingMode::TIME_OPTIMAL)},
            });
        const std::vector<OptionSpec> timing = timingOptionSpecs();
        c.options.insert(c.options.end(), timing.begin(), timing.end());
        c.options.insert(
            c.options.end(),
            {
                {"out", "FILE", "write the trajectory as CSV: t, q_J.., qd_J.., qdd_J.., tau_J.. per sample"},
                {"poses-out", "FILE",
                 "write the kinetic energy and the world position of every link origin at each sample as CSV: t, "
                 "kinetic_energy, LINK.x, LINK.y, LINK.z, ... (for drawing the arm)"},
                {"json", "",
                 "print one JSON object {robot, mode, duration_s, samples, action, kinetic_energy_max, "
                 "kinetic_energy_mean, work_J, work_no_gravity_J, peak_velocity_ratio, peak_acceleration_ratio, "
                 "peak_torque_ratio, limits_respected}"},
            });
        c.run = runTime;
        return c;
    }
}  // namespace kef
