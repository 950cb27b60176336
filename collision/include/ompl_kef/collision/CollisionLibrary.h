/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_COLLISION_LIBRARY_H
#define OMPL_KEF_COLLISION_COLLISION_LIBRARY_H

#include <ompl_kef/collision/CollisionChecker.h>

#include <string>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief The collision geometry of a robot loaded by robots::loadRobot(\p spec): capsules of radius
            0.05 m for planar2, the URDF's `<collision>` elements otherwise (the Franka's shipped meshes). */
        RobotGeometry loadRobotGeometry(const std::string &spec, const robots::RobotModel &model);

        /** \brief The allowed-collision matrix shipped beside a robot's description (franka:
            robots/franka_panda/franka_panda_acm.yaml), else adjacent links only. */
        std::shared_ptr<const AllowedCollisionMatrix> loadAllowedCollisions(const std::string &spec,
                                                                            const robots::RobotModel &model);

        /** \brief A collision checker for robot \p spec (loaded as \p model) in \p scene, with its geometry and
            allowed-collision matrix. */
        std::shared_ptr<CollisionChecker> makeCollisionChecker(const std::string &spec,
                                                               const robots::RobotModelConstPtr &model,
                                                               const Scene &scene);
    }  // namespace collision
}  // namespace ompl_kef

#endif
