/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_ROBOT_LIBRARY_H
#define OMPL_KEF_ROBOTS_ROBOT_LIBRARY_H

#include <ompl_kef/robots/RobotModel.h>

#include <string>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief The robots shipped with ompl_kef, by the names that `kef --robot` accepts. */
        std::vector<std::string> builtinRobotNames();

        /** \brief Loads a robot by name (one of builtinRobotNames()).
            \throws ompl_kef::Exception naming \p spec and the accepted names when it is unknown. */
        RobotModelConstPtr loadRobot(const std::string &spec);
    }  // namespace robots
}  // namespace ompl_kef

#endif
