/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "SceneOptions.h"

#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/PerThread.h>

#include <cmath>
#include <iostream>

namespace kef
{
    OptionSpec sceneOptionSpec()
    {
        return {"scene", "FILE",
                "YAML scene: workspace obstacles and cspace_obstacles (default: none; "
                "self-collision is always checked)"};
    }

    std::vector<OptionSpec> collisionOptionSpecs()
    {
        return {
            {"srdf", "FILE",
             "SRDF whose <disable_collisions> give the allowed-collision matrix (MoveIt's format; its links must be "
             "the robot's; default: the robot's shipped one, else adjacent links only)"},
            {"padding", "METRES", "safety margin of every link against the scene's obstacles", false, "0",
             paddingMetres()},
            {"self-padding", "METRES", "safety margin between two links checked for self-collision", false, "0",
             paddingMetres()},
        };
    }

    NumericSpec paddingMetres()
    {
        return realIn(0.0, 1.0, false, false, "a distance in metres in [0, 1]");
    }

    ompl_kef::catalogue::CollisionSetup collisionSetupFromArgs(const ParsedArgs &args)
    {
        ompl_kef::catalogue::CollisionSetup setup;
        if (args.has("srdf"))
        {
            setup.srdf = args.value("srdf");
            if (setup.srdf.empty())
            {
                throw UsageError("--srdf: expected the path of an SRDF file");
            }
        }
        setup.margins.padding = args.real("padding");
        setup.margins.selfPadding = args.real("self-padding");
        return setup;
    }

    void refuseCollisionOptions(const ParsedArgs &args, const std::string &why)
    {
        for (const OptionSpec &s : collisionOptionSpecs())
        {
            if (args.has(s.name))
            {
                throw UsageError("--" + s.name + ": no collision is checked in this run; " + why);
            }
        }
    }

    std::shared_ptr<const ompl_kef::collision::CollisionChecker> loadCollisionFromArgs(
        const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot)
    {
        ompl_kef::collision::Scene scene;
        if (args.has("scene"))
        {
            scene = ompl_kef::collision::loadScene(args.value("scene"));
            ompl_kef::collision::checkSceneForRobot(scene, *robot);
        }
        else if (args.has("padding"))
        {
            throw UsageError(
                "--padding: pads the links against the obstacles of --scene; expected --scene (or "
                "--self-padding for a margin between links)");
        }
        const ompl_kef::catalogue::CollisionSetup setup = collisionSetupFromArgs(args);
        const std::string spec = args.value("robot");
        const bool urdfRobot = !ompl_kef::catalogue::robotDescriptionFile(spec).empty();
        if (setup.srdf.empty() && urdfRobot && ompl_kef::catalogue::shippedSrdfFile(spec).empty())
        {
            std::cerr << "kef: note: no SRDF given for robot '" << robot->name()
                      << "': only adjacent links are excluded from self-collision checking (make one with 'kef "
                         "acm')\n";
        }
        return ompl_kef::catalogue::makeCollisionChecker(spec, robot, scene, setup);
    }

    std::function<bool(const Eigen::VectorXd &)> validityPredicate(
        std::shared_ptr<const ompl_kef::collision::CollisionChecker> checker)
    {
        auto data = std::make_shared<ompl_kef::util::PerThread<ompl_kef::collision::CollisionData>>(
            [c = checker.get()] { return c->createData(); });
        return [checker, data](const Eigen::VectorXd &q)
        { return checker->robot()->isWithinBounds(q) && !checker->isColliding(data->local(), q); };
    }

    void requireValid(const ompl_kef::collision::CollisionChecker &checker, const Eigen::VectorXd &q,
                      const std::string &what)
    {
        std::string text;
        for (Eigen::Index k = 0; k < q.size(); ++k)
        {
            text += (k ? "," : "") + ompl_kef::robots::formatDouble(q[k]);
        }
        const std::string where = what + " (" + text + ")";
        const ompl_kef::robots::RobotModel &robot = *checker.robot();
        if (q.size() != static_cast<Eigen::Index>(robot.dimension()))
        {
            throw ompl_kef::util::Exception(where, "has " + std::to_string(q.size()) + " joints; expected " +
                                                       std::to_string(robot.dimension()) + " for robot '" +
                                                       robot.name() + "'");
        }
        if (!robot.isWithinBounds(q))
        {
            throw ompl_kef::util::Exception(where, "is outside the joint bounds of robot '" + robot.name() + "'");
        }
        auto data = checker.createData();
        ompl_kef::collision::CollisionReport report;
        if (checker.isColliding(*data, q, &report))
        {
            throw ompl_kef::util::Exception(where, "is in collision: " + checker.describe(report));
        }
    }
}  // namespace kef
