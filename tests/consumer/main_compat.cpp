// The same kind of program written against ompl_kef 0.1's include paths and namespaces: it must keep compiling
// and running through the forwarding headers of compat/ (kept for one release, listed in the README).
#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/CollisionLibrary.h>
#include <ompl_kef/field/neural/NeuralModelFile.h>
#include <ompl_kef/field/neural/NeuralRandom.h>
#include <ompl_kef/geometric/KEF.h>
#include <ompl_kef/geometric/KefSetup.h>
#include <ompl_kef/geometric/PlannerFactory.h>
#include <ompl_kef/io/PathCsv.h>
#include <ompl_kef/robots/DataFiles.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <cstdio>
#include <sstream>

int main()
{
    const auto robot = ompl_kef::robots::loadRobot("planar2");
    auto data = robot->createData();
    const ompl_kef::robots::JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
    std::ostringstream csv;
    ompl_kef::io::writePathCsv(csv, line);
    const auto model = ompl_kef::field::loadNeuralModel(ompl_kef::robots::findDataFile("models/planar2.kefnn"));
    ompl_kef::field::SplitMix64 rng(1);
    ompl_kef::geometric::KefSetup setup(robot);
    setup.setPlanner(ompl_kef::geometric::allocatePlanner("KEF", setup.getSpaceInformation()));
    bool refused = false;
    try
    {
        ompl_kef::robots::loadRobot("no_such_robot");
    }
    catch (const ompl_kef::Exception &)
    {
        refused = true;
    }
    const auto checker = ompl_kef::collision::makeCollisionChecker("planar2", robot, ompl_kef::collision::Scene{});
    std::printf("compat: metric length %.4f, model of %s, random %.3f, planner %s, unknown robot refused %d\n",
                ompl_kef::robots::pathMetricLength(*robot, *data, line), model.field->robotName().c_str(),
                rng.uniform(), setup.getPlanner()->getName().c_str(), refused);
    return refused && checker != nullptr && model.field->robotName() == "planar2" ? 0 : 1;
}
