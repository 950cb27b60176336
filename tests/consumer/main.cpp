// Uses the installed ompl_kef: loads planar2 and scores the straight line (expected 16.8497), then loads the
// shipped Franka Panda, whose URDF must be found in the installed share folder next to the library.
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/util/DataFiles.h>

#include <cmath>
#include <cstdio>

int main()
{
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    auto data = robot->createData();
    const ompl_kef::robots::JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
    const double length = ompl_kef::robots::pathMetricLength(*robot, *data, line);
    std::printf("metric length %.6f\n", length);
    if (std::abs(length - 16.8497) >= 1e-3)
    {
        return 1;
    }
    const std::string urdf = ompl_kef::util::findDataFile("robots/franka_panda/franka_panda.urdf");
    std::printf("franka description %s\n", urdf.c_str());
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    // The installed collision meshes and allowed-collision matrix load, and the ready pose is free.
    const auto checker = ompl_kef::catalogue::makeCollisionChecker("franka", franka, ompl_kef::collision::Scene{});
    auto cdata = checker->createData();
    Eigen::VectorXd ready(7);
    ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    const bool readyFree = !checker->isColliding(*cdata, ready);
    std::printf("franka ready pose collision-free: %d\n", readyFree);
    return urdf.find("/share/ompl_kef/") != std::string::npos && franka->dimension() == 7 && readyFree ? 0 : 1;
}
