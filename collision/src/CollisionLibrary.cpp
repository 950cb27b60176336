/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/CollisionLibrary.h>
#include <ompl_kef/robots/DataFiles.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/RobotLibrary.h>

namespace ompl_kef
{
    namespace collision
    {
        RobotGeometry loadRobotGeometry(const std::string &spec, const robots::RobotModel &model)
        {
            if (const auto *arm = dynamic_cast<const robots::PlanarArm *>(&model))
            {
                return planarArmGeometry(*arm);
            }
            const std::string urdf = robots::robotDescriptionFile(spec);
            if (urdf.empty())
            {
                throw Exception("robot '" + spec + "'", "has no collision geometry");
            }
            return loadUrdfGeometry(urdf, model);
        }

        std::string shippedSrdfFile(const std::string &spec)
        {
            if (spec == "franka" || spec == "franka_nohand")
            {
                return robots::findDataFile("robots/franka_panda/franka_panda.srdf");
            }
            return "";
        }

        std::shared_ptr<const AllowedCollisionMatrix> loadAllowedCollisions(const std::string &spec,
                                                                            const robots::RobotModel &model,
                                                                            const std::string &srdf)
        {
            auto acm = std::make_shared<AllowedCollisionMatrix>(model);
            if (!srdf.empty())
            {
                acm->loadSrdf(srdf);
            }
            else if (const std::string shipped = shippedSrdfFile(spec); !shipped.empty())
            {
                acm->loadSrdf(shipped, true);
            }
            return acm;
        }

        std::shared_ptr<CollisionChecker> makeCollisionChecker(const std::string &spec,
                                                               const robots::RobotModelConstPtr &model,
                                                               const Scene &scene, const CollisionSetup &setup)
        {
            return std::make_shared<CollisionChecker>(model, loadRobotGeometry(spec, *model), scene,
                                                      loadAllowedCollisions(spec, *model, setup.srdf),
                                                      setup.margins);
        }
    }  // namespace collision
}  // namespace ompl_kef
