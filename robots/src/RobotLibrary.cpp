/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/RobotLibrary.h>

namespace ompl_kef
{
    namespace robots
    {
        std::vector<std::string> builtinRobotNames()
        {
            return {"planar2"};
        }

        RobotModelConstPtr loadRobot(const std::string &spec)
        {
            if (spec == "planar2")
            {
                return PlanarArm::paper2Link();
            }
            std::string accepted;
            for (const std::string &name : builtinRobotNames())
            {
                accepted += (accepted.empty() ? "" : ", ") + name;
            }
            throw Exception("robot '" + spec + "'", "unknown; expected one of: " + accepted);
        }
    }  // namespace robots
}  // namespace ompl_kef
