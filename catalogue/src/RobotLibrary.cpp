/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            const char *const FRANKA_URDF = "robots/franka_panda/franka_panda.urdf";

            robots::KinematicTreeOptions treeOptions(const RobotLoadOptions &options)
            {
                robots::KinematicTreeOptions out;
                out.plannedJoints = options.joints;
                out.tipLink = options.tip;
                out.armature = options.armature;
                out.lockedValues = options.locked;
                return out;
            }

            robots::RobotModelConstPtr loadFranka(const std::string &name, bool hand, const RobotLoadOptions &options)
            {
                robots::RobotDescription description = robots::parseUrdfFile(util::findDataFile(FRANKA_URDF));
                if (!hand)
                {
                    description = robots::removeSubtree(description, "panda_hand");
                }
                robots::KinematicTreeOptions tree = treeOptions(options);
                if (tree.plannedJoints.empty() && tree.tipLink.empty())
                {
                    tree.tipLink = "panda_link8";  // the seven arm joints; the fingers stay locked at 0
                }
                return std::make_shared<robots::KinematicTree>(description, tree, name);
            }

            bool isUrdfPath(const std::string &spec)
            {
                const std::string ext = ".urdf";
                return spec.find('/') != std::string::npos ||
                       (spec.size() >= ext.size() && spec.compare(spec.size() - ext.size(), ext.size(), ext) == 0);
            }
        }  // namespace

        std::vector<std::string> builtinRobotNames()
        {
            return {"planar2", "franka", "franka_nohand"};
        }

        robots::RobotModelConstPtr loadRobot(const std::string &spec, const RobotLoadOptions &options)
        {
            if (spec == "planar2")
            {
                if (!options.joints.empty() || !options.tip.empty() || !options.armature.empty() ||
                    !options.locked.empty())
                {
                    throw util::Exception("robot 'planar2'", "takes no joints, tip, armature or locked-joint options");
                }
                return robots::PlanarArm::paper2Link();
            }
            if (spec == "franka" || spec == "franka_nohand")
            {
                return loadFranka(spec, spec == "franka", options);
            }
            if (isUrdfPath(spec))
            {
                return std::make_shared<robots::KinematicTree>(robots::parseUrdfFile(spec), treeOptions(options));
            }
            std::string accepted;
            for (const std::string &name : builtinRobotNames())
            {
                accepted += (accepted.empty() ? "" : ", ") + name;
            }
            throw util::Exception("robot '" + spec + "'",
                                  "unknown; expected one of: " + accepted + ", or a path to a .urdf file");
        }

        std::string robotDescriptionFile(const std::string &spec)
        {
            if (spec == "planar2")
            {
                return "";
            }
            if (spec == "franka" || spec == "franka_nohand")
            {
                return util::findDataFile(FRANKA_URDF);
            }
            if (isUrdfPath(spec))
            {
                return spec;
            }
            loadRobot(spec);  // throws the unknown-robot error
            return "";
        }
    }  // namespace catalogue
}  // namespace ompl_kef
