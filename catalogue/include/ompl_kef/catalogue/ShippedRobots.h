/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_SHIPPED_ROBOTS_H
#define OMPL_KEF_CATALOGUE_SHIPPED_ROBOTS_H

#include <ompl_kef/collision/RobotGeometry.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/RobotModel.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief One robot of the catalogue: its name and where its pieces are. Everything that takes a robot by
            name (loadRobot(), loadRobotGeometry(), loadAllowedCollisions(), findNeuralModel(), the benchmark
            suites, `kef --robot NAME`) reads it from here, so a robot is added with one entry (addShippedRobot(),
            or the table in ShippedRobots.cpp for the robots shipped with ompl_kef). File names are absolute or
            relative to a data folder (util::findDataFile()). */
        struct ShippedRobot
        {
            /** \brief The name loadRobot() accepts: letters, digits and '_', not ending in ".urdf". */
            std::string name;
            /** \brief One line for listings. */
            std::string summary;
            /** \brief Its URDF (with `<collision>` elements); "" for a robot built in code (see build). */
            std::string urdf;
            /** \brief A link cut off with everything below it after reading the URDF ("": none). */
            std::string removedSubtree;
            /** \brief The tip of the planned chain when the caller names no joints and no tip ("": every movable
                joint that is not a mimic). */
            std::string defaultTip;
            /** \brief The link whose pose a pose goal or `kef ik` means when the caller names none: the tool frame
                ("": the last link of the model, robots::RobotModel::linkNames()). Kept apart from defaultTip, which
                chooses the planned joints: a tool frame fixed below the last joint moves no joint in or out. */
            std::string toolLink;
            /** \brief Its allowed-collision matrix in SRDF ("": adjacent links only). */
            std::string srdf;
            /** \brief Its joint-limits YAML file (robots::loadJointLimits(); "": the description's limits only). */
            std::string limits;
            /** \brief Its neural model file ("": none). */
            std::string neuralModel;
            /** \brief For a robot built in code (urdf ""): its model. */
            std::function<robots::RobotModelConstPtr()> build;
            /** \brief For a robot built in code: its collision geometry. */
            std::function<collision::RobotGeometry(const robots::RobotModel &)> geometry;
        };

        /** \brief Every robot of the catalogue, the shipped ones first, in the order they were added. */
        std::vector<ShippedRobot> shippedRobots();

        /** \brief The robot named \p name, if the catalogue has it. */
        std::optional<ShippedRobot> findShippedRobot(const std::string &name);

        /** \brief Adds \p robot to the catalogue for the rest of the process (an application's own robot, a test
            robot). Thread-safe. \throws ompl_kef::util::Exception naming the robot when its name is invalid or
            taken, or when it has neither a URDF nor a build function (or both). */
        void addShippedRobot(ShippedRobot robot);

        /** \brief The KEF paper's 2-link arm, "planar2": l1 = l2 = 2 m, point masses m1 = m2 = 1 kg at the link
            ends, joints in [-pi, pi], so M(q) = [[12 + 8 cos q2, 4 + 4 cos q2], [4 + 4 cos q2, 4]]. */
        std::shared_ptr<const robots::PlanarArm> paper2LinkArm();
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
