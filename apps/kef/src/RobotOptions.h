/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_ROBOT_OPTIONS_H
#define OMPL_KEF_KEF_ROBOT_OPTIONS_H

#include <ompl_kef/catalogue/RobotLibrary.h>

#include <vector>

#include "ArgParser.h"

namespace kef
{
    /** \brief The options that choose a robot, shared by every subcommand that takes one:
        --robot NAME|FILE.urdf (required), --joints a,b,c, --tip LINK, --armature A[,A2,...], --lock j=v[,k=w].
        Add them to a Command's options and build the robot with loadRobotFromArgs(). */
    std::vector<OptionSpec> robotOptionSpecs();

    /** \brief The RobotLoadOptions given by the robot options in \p args.
        \throws UsageError naming the option on malformed text (empty joint names, a non-number). */
    ompl_kef::catalogue::RobotLoadOptions robotLoadOptions(const ParsedArgs &args);

    /** \brief Loads the robot chosen by the robot options in \p args.
        \throws UsageError on malformed options, ompl_kef::util::Exception on a bad robot or URDF. */
    ompl_kef::robots::RobotModelConstPtr loadRobotFromArgs(const ParsedArgs &args);
    /** \brief The link to place (`kef ik`, `kef plan --goal-pose`): the one named by --\p linkOption, else by --tip,
        else the catalogue robot's tool link (ShippedRobot::toolLink), else the model's last link.
        \throws UsageError naming the option and listing the links when the model has no such link, or has no links. */
    int placedLinkFromArgs(const ParsedArgs &args, const ompl_kef::robots::RobotModel &robot,
                           const std::string &linkOption);
}  // namespace kef

#endif
