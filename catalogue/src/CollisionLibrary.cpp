/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace catalogue
    {
        collision::RobotGeometry loadRobotGeometry(const std::string &spec, const robots::RobotModel &model)
        {
            const std::optional<ShippedRobot> robot = findShippedRobot(spec);
            if (robot && robot->geometry)
            {
                return robot->geometry(model);
            }
            if (const robots::RobotDescription *description = model.description())
            {
                return collision::loadUrdfGeometry(*description, model);  // the URDF read once, by loadRobot()
            }
            if (const auto *arm = dynamic_cast<const robots::PlanarArm *>(&model))
            {
                return collision::planarArmGeometry(*arm);  // any planar arm made in code: capsules
            }
            const std::string urdf = catalogue::robotDescriptionFile(spec);
            if (urdf.empty())
            {
                throw util::Exception("robot '" + spec + "'", "has no collision geometry");
            }
            return collision::loadUrdfGeometry(urdf, model);
        }

        std::string shippedSrdfFile(const std::string &spec)
        {
            const std::optional<ShippedRobot> robot = findShippedRobot(spec);
            return robot && !robot->srdf.empty() ? catalogueDataFile(robot->srdf) : "";
        }

        std::shared_ptr<const collision::AllowedCollisionMatrix> loadAllowedCollisions(const std::string &spec,
                                                                                       const robots::RobotModel &model,
                                                                                       const std::string &srdf)
        {
            auto acm = std::make_shared<collision::AllowedCollisionMatrix>(model);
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

        std::shared_ptr<collision::CollisionChecker> makeCollisionChecker(const std::string &spec,
                                                                          const robots::RobotModelConstPtr &model,
                                                                          const collision::Scene &scene,
                                                                          const CollisionSetup &setup)
        {
            return std::make_shared<collision::CollisionChecker>(model, loadRobotGeometry(spec, *model), scene,
                                                                 loadAllowedCollisions(spec, *model, setup.srdf),
                                                                 setup.margins);
        }
    }  // namespace catalogue
}  // namespace ompl_kef
