/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_TRAJECTORY_OUTPUT_H
#define OMPL_KEF_KEF_TRAJECTORY_OUTPUT_H

#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/trajectory/PathTimer.h>

#include <ostream>
#include <string>
#include <vector>

#include "ArgParser.h"
#include "Report.h"

namespace kef
{
    /** \brief The timing options that `kef time` and `kef plan --trajectory` share: --duration, --limits,
        --gravity and --rate (the mode option is each command's own). */
    std::vector<OptionSpec> timingOptionSpecs();

    /** \brief The timing request of \p args: mode named by the option \p modeOption, then --duration, --gravity and
        --rate. \throws UsageError for an unknown mode or gravity, or --duration with a time-optimal mode. */
    ompl_kef::trajectory::TimingRequest timingRequestFromArgs(const ParsedArgs &args, const std::string &modeOption);

    /** \brief \p timer.time(\p waypoints, \p request); an ompl_kef::util::Exception it throws (a duration too short
        for the limits, limits no duration meets, a curve that leaves the valid corridor) is rethrown as a UsageError
        that starts with the timing options of \p args that were given ("--mode constant-energy --duration 0.5: ..."),
        the mode named by the option \p modeOption. */
    ompl_kef::trajectory::TimedPath timePathForOptions(const ompl_kef::trajectory::PathTimer &timer,
                                                       const ompl_kef::robots::JointPath &waypoints,
                                                       const ompl_kef::trajectory::TimingRequest &request,
                                                       const ParsedArgs &args, const std::string &modeOption);

    /** \brief \p timer.checkRequest(\p request), its ompl_kef::util::Exception rethrown as timePathForOptions() does.
     */
    void checkRequestForOptions(const ompl_kef::trajectory::PathTimer &timer,
                                const ompl_kef::trajectory::TimingRequest &request, const ParsedArgs &args,
                                const std::string &modeOption);

    /** \brief --limits FILE over the URDF's limits, else the robot's shipped limits (\p robotSpec names it), else
        the URDF's alone. */
    ompl_kef::robots::JointLimits timingLimitsFromArgs(const ParsedArgs &args,
                                                       const ompl_kef::robots::RobotModel &robot,
                                                       const std::string &robotSpec);

    /** \brief The trajectory figures as report rows, JSON keys mode, duration_s, samples, action,
        kinetic_energy_max, kinetic_energy_mean, work_J, work_no_gravity_J, peak_velocity_ratio,
        peak_acceleration_ratio, peak_torque_ratio, limits_respected, in that order. */
    void addTrajectoryFigures(Report &report, ompl_kef::trajectory::TimingMode mode,
                              const ompl_kef::trajectory::TimedPath &timed);

    /** \brief Writes --option FILE: the trajectory as CSV, `#` comment lines, then the header
        t,q_J..,qd_J..,qdd_J..,tau_J.. and one row of 1 + 4n numbers per sample.
        \throws UsageError naming the option when the file cannot be written. */
    void writeTrajectoryFile(const std::string &option, const std::string &file,
                             const ompl_kef::trajectory::TimedPath &timed, const ompl_kef::robots::RobotModel &robot,
                             const ompl_kef::trajectory::TimingRequest &request);

    /** \brief Writes --option FILE: the kinetic energy and the world position of every link origin
        (RobotModel::linkNames(), their frames by computeLinkFrames()) at each sample of \p trajectory: `#` comment
       lines, one of them
        "# parents: LINK=PARENT ..." (PARENT "-" for a link fixed to the world), the header
        t,kinetic_energy,LINK.x,LINK.y,LINK.z,... and one row per sample (s, J, m). For drawing the arm as it
        moves.
        \throws UsageError naming the option when the file cannot be written or the robot has no links. */
    void writePosesFile(const std::string &option, const std::string &file,
                        const ompl_kef::trajectory::Trajectory &trajectory, const ompl_kef::robots::RobotModel &robot);
}  // namespace kef

#endif
