/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_ROBOT_GEOMETRY_H
#define OMPL_KEF_COLLISION_ROBOT_GEOMETRY_H

#include <ompl_kef/collision/TriangleMesh.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
        class PlanarArm;
        struct RobotDescription;
    }  // namespace robots

    namespace collision
    {
        /** \brief One collision shape, attached to a link of a robot or placed in the world. */
        struct Shape
        {
            /** \brief Kind of shape. */
            enum class Type
            {
                BOX,
                SPHERE,
                CYLINDER,
                CAPSULE,
                MESH
            };

            Type type{Type::BOX};
            /** \brief Box edge lengths. */
            Eigen::Vector3d size{Eigen::Vector3d::Zero()};
            /** \brief Radius of a sphere, cylinder or capsule. */
            double radius{0.0};
            /** \brief Length of a cylinder, or of a capsule's axis between its sphere centres; along local z. */
            double length{0.0};
            /** \brief The triangles of a MESH, already scaled; shared between every checker and thread. */
            std::shared_ptr<const TriangleMesh> mesh;
            /** \brief Where the mesh came from, for messages. */
            std::string meshFile;
            /** \brief Pose of the shape in its link frame (or in the world for an obstacle). */
            Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
        };

        /** \brief The collision geometry of a robot: shapes attached to its links (RobotModel::linkNames()). */
        struct RobotGeometry
        {
            /** \brief A shape on a link. */
            struct LinkShape
            {
                /** \brief Index in RobotModel::linkNames(). */
                int link;
                Shape shape;
            };

            std::vector<LinkShape> shapes;
        };

        /** \brief Geometry of a planar arm: each link a capsule of radius \p radius around the segment from its
            joint to the next (the arm lies in the x-y plane, base at the origin). */
        RobotGeometry planarArmGeometry(const robots::PlanarArm &arm, double radius = 0.05);

        /** \brief The collision geometry that \p description records (LinkDescription::collisions): `<box>`,
            `<sphere>`, `<cylinder>` and `<mesh filename scale>` (STL, OBJ, DAE, ... through assimp). Mesh paths:
            `package://NAME/rest` is looked up as DIR/NAME/rest for each DIR of \p packagePath (then as
            FOLDER/rest and FOLDER/../rest, the layouts of a checked-out package, where FOLDER is the folder of
            RobotDescription::source), `file://` and absolute paths are used as they are, relative paths are
            resolved against FOLDER. Each mesh file is loaded once. Links of \p description that \p model does not
            have are skipped.
            \throws ompl_kef::util::Exception naming RobotDescription::source, the link and the file: a missing or
            unreadable mesh, a non-positive dimension. */
        RobotGeometry loadUrdfGeometry(const robots::RobotDescription &description, const robots::RobotModel &model,
                                       const std::vector<std::string> &packagePath = {});

        /** \brief The collision geometry of the URDF file \p urdfFile: robots::parseUrdfFile(), then the
            overload above on its description.
            \throws ompl_kef::util::Exception naming the URDF, the link and the file: an unreadable URDF, one that
            robots::parseUrdfFile() refuses, a missing or unreadable mesh, a non-positive dimension. */
        RobotGeometry loadUrdfGeometry(const std::string &urdfFile, const robots::RobotModel &model,
                                       const std::vector<std::string> &packagePath = {});
    }  // namespace collision
}  // namespace ompl_kef

#endif
