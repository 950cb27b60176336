/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "SceneOptions.h"

#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/CollisionLibrary.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/io/PathCsv.h>
#include <ompl_kef/util/PerThread.h>

namespace kef
{
    OptionSpec sceneOptionSpec()
    {
        return {"scene", "FILE", "YAML scene: workspace obstacles and cspace_obstacles (default: none; "
                                 "self-collision is always checked)"};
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
        return ompl_kef::collision::makeCollisionChecker(args.value("robot"), robot, scene);
    }

    std::function<bool(const Eigen::VectorXd &)> validityPredicate(
        std::shared_ptr<const ompl_kef::collision::CollisionChecker> checker)
    {
        auto data = std::make_shared<ompl_kef::util::PerThread<ompl_kef::collision::CollisionData>>(
            [c = checker.get()] { return c->createData(); });
        return [checker, data](const Eigen::VectorXd &q) {
            return checker->robot()->isWithinBounds(q) && !checker->isColliding(data->local(), q);
        };
    }

    void requireValid(const ompl_kef::collision::CollisionChecker &checker, const Eigen::VectorXd &q,
                      const std::string &what)
    {
        std::string text;
        for (Eigen::Index k = 0; k < q.size(); ++k)
        {
            text += (k ? "," : "") + ompl_kef::io::formatDouble(q[k]);
        }
        const std::string where = what + " (" + text + ")";
        const ompl_kef::robots::RobotModel &robot = *checker.robot();
        if (q.size() != static_cast<Eigen::Index>(robot.dimension()))
        {
            throw ompl_kef::Exception(where, "has " + std::to_string(q.size()) + " joints; expected " +
                                                 std::to_string(robot.dimension()) + " for robot '" + robot.name() +
                                                 "'");
        }
        if (!robot.isWithinBounds(q))
        {
            throw ompl_kef::Exception(where, "is outside the joint bounds of robot '" + robot.name() + "'");
        }
        auto data = checker.createData();
        ompl_kef::collision::CollisionReport report;
        if (checker.isColliding(*data, q, &report))
        {
            throw ompl_kef::Exception(where, "is in collision: " + checker.describe(report));
        }
    }
}  // namespace kef
