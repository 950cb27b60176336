/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/catalogue/RobotLibrary.h> instead. */

#ifndef OMPL_KEF_COMPAT_ROBOTS_ROBOTLIBRARY_H
#define OMPL_KEF_COMPAT_ROBOTS_ROBOTLIBRARY_H

#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

namespace ompl_kef
{
    namespace robots
    {
        using ompl_kef::catalogue::builtinRobotNames;
        using ompl_kef::catalogue::loadRobot;
        using ompl_kef::catalogue::robotDescriptionFile;
        using ompl_kef::catalogue::RobotLoadOptions;
    }  // namespace robots
}  // namespace ompl_kef

#endif
