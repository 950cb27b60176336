/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_COLLISION_LIBRARY_H
#define OMPL_KEF_CATALOGUE_COLLISION_LIBRARY_H

#include <ompl_kef/collision/CollisionChecker.h>

#include <string>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief How a robot's collision checking is set up beyond its geometry. */
        struct CollisionSetup
        {
            /** \brief An SRDF file whose `<disable_collisions>` give the allowed-collision matrix; "" for the
                matrix shipped with the robot (franka, franka_nohand), else adjacent links only. */
            std::string srdf;
            /** \brief Link padding against obstacles and between links. */
            collision::CollisionOptions margins;
        };

        /** \brief The collision geometry of \p model, a robot loaded by catalogue::loadRobot(\p spec): the geometry
            function of its catalogue entry (planar2: capsules of radius 0.05 m), else the `<collision>` elements of
            the description \p model was built from (RobotModel::description(); the URDF is not read again),
            else capsules for any PlanarArm, else the `<collision>` elements of the URDF \p spec names.
            \throws ompl_kef::util::Exception for a robot without geometry or a bad mesh. */
        collision::RobotGeometry loadRobotGeometry(const std::string &spec, const robots::RobotModel &model);

        /** \brief The SRDF shipped beside the description of robot \p spec (franka, franka_nohand:
            robots/franka_panda/franka_panda.srdf), or "" when it has none. */
        std::string shippedSrdfFile(const std::string &spec);

        /** \brief The allowed-collision matrix of robot \p spec: adjacent links, plus the pairs that \p srdf
            disables (or, with \p srdf "", the shipped SRDF's; links of the shipped file that \p model lacks are
            skipped, as franka_nohand lacks the hand). \throws ompl_kef::util::Exception from
            AllowedCollisionMatrix::parseSrdf(). */
        std::shared_ptr<const collision::AllowedCollisionMatrix> loadAllowedCollisions(const std::string &spec,
                                                                                       const robots::RobotModel &model,
                                                                                       const std::string &srdf = "");

        /** \brief A collision checker for robot \p spec (loaded as \p model) in \p scene, with its geometry, the
            allowed-collision matrix of \p setup.srdf (see loadAllowedCollisions()) and its margins. */
        std::shared_ptr<collision::CollisionChecker> makeCollisionChecker(
            const std::string &spec, const robots::RobotModelConstPtr &model, const collision::Scene &scene,
            const CollisionSetup &setup = CollisionSetup{});
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
