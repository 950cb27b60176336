/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_SCENE_OPTIONS_H
#define OMPL_KEF_KEF_SCENE_OPTIONS_H

#include "ArgParser.h"

#include <ompl_kef/collision/CollisionChecker.h>

#include <functional>

namespace kef
{
    /** \brief The `--scene FILE` option that every subcommand shares. */
    OptionSpec sceneOptionSpec();

    /** \brief The collision model of a `kef` run: the robot of `--robot` (its collision geometry and
        allowed-collision matrix: planar-arm capsules, the Franka's shipped meshes, a URDF's <collision>
        elements) in the scene of `--scene` (none: self-collision only). One model for the planner's validity
        checker and the field's obstacle mask. */
    std::shared_ptr<const ompl_kef::collision::CollisionChecker> loadCollisionFromArgs(
        const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot);

    /** \brief A thread-safe "is q valid" predicate (joint bounds, no collision) on \p checker. */
    std::function<bool(const Eigen::VectorXd &)> validityPredicate(
        std::shared_ptr<const ompl_kef::collision::CollisionChecker> checker);

    /** \brief Throws ompl_kef::Exception "WHAT (q): in collision: link 'a' touches obstacle 2 (box) of s.yaml"
        (or outside the joint bounds) when \p q is not valid. */
    void requireValid(const ompl_kef::collision::CollisionChecker &checker, const Eigen::VectorXd &q,
                      const std::string &what);
}  // namespace kef

#endif
