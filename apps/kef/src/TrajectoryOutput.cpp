/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "TrajectoryOutput.h"

#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include "OutputFile.h"

namespace kef
{
    namespace
    {
        namespace rb = ompl_kef::robots;
        namespace tj = ompl_kef::trajectory;

        /** The gravity of --gravity on|off. \throws UsageError for another value. */
        Eigen::Vector3d gravityFromArgs(const ParsedArgs &args)
        {
            const std::string g = args.value("gravity");
            if (g != "on" && g != "off")
            {
                throw UsageError("--gravity '" + g + "': expected on or off");
            }
            return g == "on" ? rb::standardGravity() : Eigen::Vector3d::Zero();
        }

        /** The CSV header row "t,q_J..,qd_J..,qdd_J..,tau_J.." (J the planned joint names). */
        std::string csvHeader(const rb::RobotModel &robot)
        {
            std::string header = "t";
            for (const char *prefix : {"q_", "qd_", "qdd_", "tau_"})
            {
                for (const std::string &name : robot.jointNames())
                {
                    header += std::string(",") + prefix + name;
                }
            }
            return header;
        }

        void writeTrajectoryCsv(std::ostream &out, const tj::TimedPath &timed, const rb::RobotModel &robot,
                                const tj::TimingRequest &request)
        {
            const tj::Trajectory &trajectory = timed.trajectory;
            out << "# kef trajectory: robot " << robot.name() << ", mode " << tj::toString(request.mode) << ", curve "
                << tj::toString(timed.smoothing) << ", gravity " << (trajectory.gravity.isZero() ? "off" : "on") << "\n"
                << "# duration " << rb::formatDouble(trajectory.duration()) << " s, rate "
                << rb::formatDouble(request.rateHz) << " Hz, " << trajectory.samples()
                << " samples; SI units (s, rad or m, N m or N)\n"
                << csvHeader(robot) << "\n";
            for (Eigen::Index k = 0; k < trajectory.samples(); ++k)
            {
                out << rb::formatDouble(trajectory.time[k]);
                for (const Eigen::MatrixXd *m :
                     {&trajectory.position, &trajectory.velocity, &trajectory.acceleration, &trajectory.torque})
                {
                    for (Eigen::Index j = 0; j < m->rows(); ++j)
                    {
                        out << ',' << rb::formatDouble((*m)(j, k));
                    }
                }
                out << '\n';
            }
        }

        void writePosesCsv(std::ostream &out, const tj::Trajectory &trajectory, const rb::RobotModel &robot)
        {
            out << "# kef poses: robot " << robot.name() << ", " << trajectory.samples()
                << " samples; kinetic energy 1/2 qd^T M(q) qd (J), world position of each link's frame origin (m)\n"
                << "# parents:";
            for (std::size_t i = 0; i < robot.linkNames().size(); ++i)
            {
                const int parent = robot.linkParents()[i];
                out << ' ' << robot.linkNames()[i] << '='
                    << (parent < 0 ? std::string("-") : robot.linkNames()[parent]);
            }
            out << "\nt,kinetic_energy";
            for (const std::string &link : robot.linkNames())
            {
                out << ',' << link << ".x," << link << ".y," << link << ".z";
            }
            out << '\n';
            const auto data = robot.createData();
            for (Eigen::Index k = 0; k < trajectory.samples(); ++k)
            {
                const auto q = trajectory.position.col(k);
                const auto qd = trajectory.velocity.col(k);
                const double kinetic = 0.5 * qd.dot(rb::computeMassMatrix(robot, *data, q) * qd);
                out << rb::formatDouble(trajectory.time[k]) << ',' << rb::formatDouble(kinetic);
                for (const Eigen::Isometry3d &frame : rb::computeLinkFrames(robot, *data, q))
                {
                    for (int i = 0; i < 3; ++i)
                    {
                        out << ',' << rb::formatDouble(frame.translation()[i]);
                    }
                }
                out << '\n';
            }
        }
        /** "--MODE_OPTION M [--duration D] [--limits F] [--gravity G]": the timing options given. */
        std::string timingOptionsGiven(const ParsedArgs &args, const std::string &modeOption)
        {
            std::string given = "--" + modeOption + " " + args.value(modeOption);
            for (const char *option : {"duration", "limits", "gravity"})
            {
                if (args.has(option))
                {
                    given += std::string(" --") + option + " " + args.value(option);
                }
            }
            return given;
        }
    }  // namespace

    std::vector<OptionSpec> timingOptionSpecs()
    {
        return {
            {"duration", "SECONDS", "constant-energy only: the duration (default: the shortest that meets the limits)",
             false, "", realIn(1e-6, 1e6, false, false, "a duration of 1e-6 to 1e6 seconds")},
            {"limits", "FILE",
             "joint limits YAML (MoveIt joint_limits.yaml style) over the URDF's; default: the robot's shipped "
             "limits, else the URDF's"},
            {"gravity", "on|off", "gravity in the torques and the limits", false, "on"},
            {"rate", "HZ", "sample rate of the trajectory and its figures", false, "100",
             realIn(0.0, 1e5, true, false, "a positive rate in Hz, at most 100000")},
        };
    }

    tj::TimingRequest timingRequestFromArgs(const ParsedArgs &args, const std::string &modeOption)
    {
        tj::TimingRequest request;
        try
        {
            request.mode = tj::parseTimingMode(args.value(modeOption), "--" + modeOption);
        }
        catch (const ompl_kef::util::Exception &e)
        {
            throw UsageError(e.what());
        }
        if (request.mode == tj::TimingMode::TIME_OPTIMAL && args.has("duration"))
        {
            throw UsageError("--duration applies to --" + modeOption +
                             " constant-energy only: the time-optimal duration is the shortest the limits allow");
        }
        request.duration = args.has("duration") ? args.real("duration") : 0.0;
        request.options.gravity = gravityFromArgs(args);
        request.rateHz = args.real("rate");
        return request;
    }

    tj::TimedPath timePathForOptions(const tj::PathTimer &timer, const rb::JointPath &waypoints,
                                     const tj::TimingRequest &request, const ParsedArgs &args,
                                     const std::string &modeOption)
    {
        try
        {
            return timer.time(waypoints, request);
        }
        catch (const ompl_kef::util::Exception &e)
        {
            throw UsageError(timingOptionsGiven(args, modeOption) + ": " + e.what());
        }
    }

    void checkRequestForOptions(const tj::PathTimer &timer, const tj::TimingRequest &request, const ParsedArgs &args,
                                const std::string &modeOption)
    {
        try
        {
            timer.checkRequest(request);
        }
        catch (const ompl_kef::util::Exception &e)
        {
            throw UsageError(timingOptionsGiven(args, modeOption) + ": " + e.what());
        }
    }

    rb::JointLimits timingLimitsFromArgs(const ParsedArgs &args, const rb::RobotModel &robot,
                                         const std::string &robotSpec)
    {
        if (args.has("limits"))
        {
            return rb::loadJointLimits(robot, args.value("limits"));
        }
        return ompl_kef::catalogue::loadShippedJointLimits(robot, robotSpec);
    }

    void addTrajectoryFigures(Report &report, tj::TimingMode mode, const tj::TimedPath &timed)
    {
        const tj::TrajectoryFigures &f = timed.figures;
        const auto num = [](double v) { return numberText(v, 10); };
        const auto ratio = [](double v) { return numberText(v, 6); };
        const auto samples = static_cast<unsigned long>(timed.trajectory.samples());
        report.add("mode", tj::toString(mode), "mode", tj::toString(mode))
            .add("duration_s", f.duration, "duration (s)", num(f.duration))
            .add("samples", samples, "samples", std::to_string(samples))
            .add("action", f.action, "action (J s)", num(f.action))
            .add("kinetic_energy_max", f.kineticEnergyMax, "kinetic energy max (J)", num(f.kineticEnergyMax))
            .add("kinetic_energy_mean", f.kineticEnergyMean, "kinetic energy mean (J)", num(f.kineticEnergyMean))
            .add("work_J", f.work, "work (J)", num(f.work))
            .add("work_no_gravity_J", f.workNoGravity, "work without gravity (J)", num(f.workNoGravity))
            .add("peak_velocity_ratio", f.peakVelocityRatio, "peak velocity ratio", ratio(f.peakVelocityRatio))
            .add("peak_acceleration_ratio", f.peakAccelerationRatio, "peak acceleration ratio",
                 ratio(f.peakAccelerationRatio))
            .add("peak_torque_ratio", f.peakTorqueRatio, "peak torque ratio", ratio(f.peakTorqueRatio))
            .add("limits_respected", f.limitsRespected, "limits respected", f.limitsRespected ? "yes" : "no");
    }

    void writeTrajectoryFile(const std::string &option, const std::string &file, const tj::TimedPath &timed,
                             const rb::RobotModel &robot, const tj::TimingRequest &request)
    {
        writeOutputFile(option, file, [&](std::ostream &out) { writeTrajectoryCsv(out, timed, robot, request); });
    }
}  // namespace kef

namespace kef
{
    void writePosesFile(const std::string &option, const std::string &file, const tj::Trajectory &trajectory,
                        const rb::RobotModel &robot)
    {
        if (robot.linkNames().empty())
        {
            throw UsageError("--" + option + ": robot '" + robot.name() + "' has no links to place");
        }
        writeOutputFile(option, file, [&](std::ostream &out) { writePosesCsv(out, trajectory, robot); });
    }
}  // namespace kef
