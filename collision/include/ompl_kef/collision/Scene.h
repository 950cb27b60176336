/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_SCENE_H
#define OMPL_KEF_COLLISION_SCENE_H

#include <ompl_kef/collision/CSpaceObstacles.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief One workspace obstacle of a scene, in the robot base frame (metres, radians). Plain data:
            the collision checker turns it into FCL geometry. */
        struct WorkspaceObstacle
        {
            /** \brief The obstacle's shape. */
            enum class Type
            {
                BOX,
                SPHERE,
                CYLINDER,
                MESH
            };

            Type type{Type::BOX};
            /** \brief The obstacle's name (unique in its scene; "" for none), for messages and allowed contacts. */
            std::string name;
            /** \brief Links that may touch this obstacle (MoveIt's touch links): their contacts with it are not
                checked. */
            std::vector<std::string> touchLinks;
            /** \brief Box edge lengths (x, y, z), for BOX. */
            Eigen::Vector3d size{Eigen::Vector3d::Zero()};
            /** \brief Radius, for SPHERE and CYLINDER. */
            double radius{0.0};
            /** \brief Length along the local z axis, for CYLINDER. */
            double length{0.0};
            /** \brief Mesh file, resolved against the scene file's folder, for MESH. */
            std::string meshFile;
            /** \brief Per-axis mesh scale, for MESH. */
            Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
            /** \brief Pose of the obstacle's frame in the robot base frame (position, then roll-pitch-yaw). */
            Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
        };

        /** \brief A link and a named obstacle that may touch (a fixture, a grasped part, a mounting plate): their
            contact is not checked. */
        struct AllowedContact
        {
            std::string link;
            std::string obstacle;
            /** \brief Where it was given, for messages ("scene.yaml:12"; "" for one made in code). */
            std::string where;
        };

        /** \brief What a scene file describes: workspace obstacles and configuration-space obstacles. */
        struct Scene
        {
            /** \brief The file the scene was read from ("" for a scene built in code). */
            std::string source;
            /** \brief Workspace obstacles (the collision checker's business). */
            std::vector<WorkspaceObstacle> obstacles;
            /** \brief Pairs of a link and an obstacle (by name) that may touch. */
            std::vector<AllowedContact> allowedContacts;
            /** \brief Obstacles given directly in joint space. */
            CSpaceObstacles cspaceObstacles;
        };
    }  // namespace collision
}  // namespace ompl_kef

#endif
