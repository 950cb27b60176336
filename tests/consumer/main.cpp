// Uses the installed ompl_kef: loads planar2 and scores the straight line (expected 16.8497).
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <cmath>
#include <cstdio>

int main()
{
    const auto robot = ompl_kef::robots::loadRobot("planar2");
    auto data = robot->createData();
    const ompl_kef::robots::JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
    const double length = ompl_kef::robots::pathMetricLength(*robot, *data, line);
    std::printf("metric length %.6f\n", length);
    return std::abs(length - 16.8497) < 1e-3 ? 0 : 1;
}
