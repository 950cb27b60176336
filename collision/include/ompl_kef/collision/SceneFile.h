/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_SCENE_FILE_H
#define OMPL_KEF_COLLISION_SCENE_FILE_H

#include <ompl_kef/collision/Scene.h>

#include <string>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace collision
    {
        /** \brief Reads a YAML scene file (the `--scene` of every `kef` subcommand):
            \code
            obstacles:            # workspace obstacles in the robot base frame, metres and radians
              - {type: box, size: [x, y, z], position: [x, y, z], rpy: [r, p, y], name: table}
              - {type: sphere, radius: r, position: [x, y, z]}
              - {type: cylinder, radius: r, length: l, position: [x, y, z], rpy: [r, p, y]}
              - {type: mesh, file: relative/or/absolute.stl, scale: [sx, sy, sz], position: [...], rpy: [...]}
            allowed_contacts:     # a link and a named obstacle that may touch (fixtures, grasped parts)
              - [panda_link0, table]
            cspace_obstacles:     # configuration-space obstacles, in joint space
              - {type: ball, center: [q1, ..., qn], radius: r}
              - {type: box, lower: [...], upper: [...]}
            \endcode
            `position`, `rpy` and `scale` are optional (zero, zero, one); relative mesh paths are resolved
            against the scene file's folder; every list is optional. Any obstacle may also have a `name` (unique
            in the file) and `touch_links: [link, ...]`, links that may touch it (MoveIt's touch links). Link and
            obstacle names are checked against the robot by the CollisionChecker.
            \throws ompl_kef::util::Exception naming the file, the obstacle ("obstacles[2]") and the key, with what was
            expected: invalid YAML (with its line), unknown keys or types, wrong sizes, non-positive dimensions, a
            missing or unreadable mesh file. */
        Scene loadScene(const std::string &filename);

        /** \brief Parses scene text (see loadScene()); \p source names it in errors and \p baseDirectory
            resolves relative mesh paths. */
        Scene parseScene(const std::string &text, const std::string &source, const std::string &baseDirectory);

        /** \brief Checks that the scene's configuration-space obstacles have the robot's dimension.
            \throws ompl_kef::util::Exception naming the scene file and the robot. */
        void checkSceneForRobot(const Scene &scene, const robots::RobotModel &robot);
    }  // namespace collision
}  // namespace ompl_kef

#endif
