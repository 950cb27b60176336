/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_SCENE_OPTIONS_H
#define OMPL_KEF_KEF_SCENE_OPTIONS_H

#include <ompl_kef/catalogue/CollisionLibrary.h>

#include <functional>
#include <string>
#include <vector>

#include "ArgParser.h"

namespace kef
{
    /** \brief The `--scene FILE` option that every subcommand shares. */
    OptionSpec sceneOptionSpec();

    /** \brief The collision set-up options beside --scene: --srdf FILE, --padding M, --self-padding M. */
    std::vector<OptionSpec> collisionOptionSpecs();

    /** \brief The range of a padding option (--padding, --self-padding): a distance in metres in [0, 1]. */
    NumericSpec paddingMetres();

    /** \brief The collision set-up of the options of collisionOptionSpecs() in \p args.
        \throws UsageError for a padding that is not a finite number >= 0. */
    ompl_kef::catalogue::CollisionSetup collisionSetupFromArgs(const ParsedArgs &args);

    /** \brief Throws UsageError when an option of collisionOptionSpecs() is given to a run that checks no
        collision (\p why says when it would). */
    void refuseCollisionOptions(const ParsedArgs &args, const std::string &why);

    /** \brief The collision model of a `kef` run: the robot of `--robot` (its collision geometry and
        allowed-collision matrix: planar-arm capsules, the Franka's shipped meshes, a URDF's <collision>
        elements) in the scene of `--scene` (none: self-collision only), with the allowed-collision matrix of
        `--srdf` (default: the robot's shipped one; a URDF robot without one has adjacent links disabled only,
        which is said once on stderr) and the margins of `--padding` and `--self-padding`. One model for the
        planner's validity checker and the field's obstacle mask.
        \throws UsageError for --padding without --scene (it pads against obstacles only). */
    std::shared_ptr<const ompl_kef::collision::CollisionChecker> loadCollisionFromArgs(
        const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot);

    /** \brief A thread-safe "is q valid" predicate (joint bounds, no collision) on \p checker. */
    std::function<bool(const Eigen::VectorXd &)> validityPredicate(
        std::shared_ptr<const ompl_kef::collision::CollisionChecker> checker);

    /** \brief Throws ompl_kef::util::Exception "WHAT (q): in collision: link 'a' touches obstacle 2 (box) of s.yaml"
        (or outside the joint bounds) when \p q is not valid. */
    void requireValid(const ompl_kef::collision::CollisionChecker &checker, const Eigen::VectorXd &q,
                      const std::string &what);
}  // namespace kef

#endif
