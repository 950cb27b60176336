/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Two threads plan at once with one shared robot model, one shared FCL collision checker (scene) and one shared
// fast-marching field heuristic, as the README's "Thread safety" section allows: OMPL's ParallelPlan on one
// setup, two threads each with its own KefSetup, and two threads each running an ompl::tools::Benchmark.
// scripts/test-tsan runs this executable under ThreadSanitizer; in the normal suite it checks the results.

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/planners/BenchmarkProperties.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/robots/MetricLength.h>

#include <array>
#include <thread>

#include "TestTimeScale.h"

using namespace ompl_kef;

namespace
{
    /** What the threads share: the robot, the collision checker of one scene, and one field heuristic. */
    struct Shared
    {
        robots::RobotModelConstPtr robot = catalogue::loadRobot("planar2");
        // A sphere that the arm's tip would cross halfway along the straight joint-space line.
        collision::Scene scene = collision::parseScene(
            "obstacles:\n  - {type: sphere, radius: 0.3, position: [1.02, 3.68, 0]}\n", "tip.yaml", "");
        std::shared_ptr<collision::CollisionChecker> checker = catalogue::makeCollisionChecker("planar2", robot, scene);
        Eigen::VectorXd start = Eigen::Vector2d(-0.5, -0.8), goal = Eigen::Vector2d(2.5, 2.0);
        base::FieldHeuristicPtr field;

        Shared()
        {
            auto probe = setup("RRTstar");
            probe->setup();
            planners::FastMarchingHeuristicOptions o;
            o.nodesPerJoint = 101;
            field = planners::buildFastMarchingHeuristic(probe->getSpaceInformation(), *robot, start, goal, o);
        }

        /** A setup of this thread's own, on the shared robot and checker. */
        std::shared_ptr<catalogue::KefSetup> setup(const std::string &planner) const
        {
            auto ks = std::make_shared<catalogue::KefSetup>(robot);
            ks->setStartAndGoal(start, goal);
            ks->setObjectiveName("energy");
            ks->setPlannerName(planner);
            ks->setStateValidityChecker(
                std::make_shared<collision::CollisionValidityChecker>(ks->getSpaceInformation(), checker));
            ks->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
            if (field)
            {
                ks->setHeuristic(base::HeuristicMode::FIELD, field);
            }
            return ks;
        }
    };

    /** Whether every state of \p path, interpolated, is collision-free for the shared checker. */
    bool pathIsCollisionFree(const Shared &shared, ompl::geometric::PathGeometric path)
    {
        collision::CollisionValidityChecker validity(
            std::make_shared<ompl::base::SpaceInformation>(path.getSpaceInformation()->getStateSpace()),
            shared.checker);
        path.interpolate();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const auto *v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            if (!validity.isValid(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v, 2))))
            {
                return false;
            }
        }
        return true;
    }

    constexpr double STRAIGHT_LINE_LENGTH = 16.8497;  // the blocked straight line's metric length
}  // namespace

TEST(ThreadSafety, ParallelPlanOnOneSharedSetup)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Shared shared;
    auto ks = shared.setup("RRTstar");
    ks->setup();
    const auto si = ks->getSpaceInformation();
    ompl::tools::ParallelPlan pp(ks->getProblemDefinition());
    pp.addPlanner(catalogue::allocatePlanner("RRTstar", si));
    pp.addPlanner(catalogue::allocatePlanner("InformedRRTstar", si));
    ASSERT_EQ(pp.solve(kef_test::planTime(0.5), false), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto path =
        std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(ks->getProblemDefinition()->getSolutionPath());
    ASSERT_TRUE(path);
    EXPECT_TRUE(path->check());
    EXPECT_TRUE(pathIsCollisionFree(shared, *path));
    EXPECT_GE(ks->getProblemDefinition()->getSolutionCount(), 1u);
}

TEST(ThreadSafety, TwoThreadsEachWithOwnSetupShareRobotSceneAndField)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Shared shared;
    const std::array<std::string, 2> planners{"BITstar", "RRTstar"};
    std::array<std::shared_ptr<catalogue::KefSetup>, 2> setups;
    std::array<ompl::base::PlannerStatus, 2> status;
    std::array<std::thread, 2> threads;
    for (std::size_t t = 0; t < 2; ++t)
    {
        setups[t] = shared.setup(planners[t]);
        threads[t] = std::thread([&, t] { status[t] = setups[t]->solve(kef_test::planTime(0.5)); });
    }
    for (auto &thread : threads)
    {
        thread.join();
    }
    for (std::size_t t = 0; t < 2; ++t)
    {
        ASSERT_EQ(status[t], ompl::base::PlannerStatus::EXACT_SOLUTION) << planners[t];
        EXPECT_TRUE(pathIsCollisionFree(shared, setups[t]->getSolutionPath())) << planners[t];
        EXPECT_LT(setups[t]->solutionMetricLength(), STRAIGHT_LINE_LENGTH) << planners[t];
    }
}

TEST(ThreadSafety, TwoBenchmarksAtOnceShareRobotSceneAndField)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Shared shared;
    std::array<std::shared_ptr<catalogue::KefSetup>, 2> setups;
    std::array<std::unique_ptr<ompl::tools::Benchmark>, 2> benchmarks;
    std::array<std::thread, 2> threads;
    for (std::size_t t = 0; t < 2; ++t)
    {
        setups[t] = shared.setup("RRTstar");
        setups[t]->setup();
        benchmarks[t] = std::make_unique<ompl::tools::Benchmark>(*setups[t], "thread" + std::to_string(t));
        benchmarks[t]->addPlanner(catalogue::allocatePlanner("InformedRRTstar", setups[t]->getSpaceInformation()));
        planners::addMetricLengthProperties(*benchmarks[t], shared.robot);
        threads[t] = std::thread(
            [&, t]
            {
                ompl::tools::Benchmark::Request req(kef_test::planTime(0.5), 1000.0, 2, 0.05, false, false, false);
                benchmarks[t]->benchmark(req);
            });
    }
    for (auto &thread : threads)
    {
        thread.join();
    }
    for (std::size_t t = 0; t < 2; ++t)
    {
        const auto &runs = benchmarks[t]->getRecordedExperimentData().planners.at(0).runs;
        ASSERT_EQ(runs.size(), 2u);
        for (const auto &run : runs)
        {
            EXPECT_EQ(run.at("solved BOOLEAN"), "1");
            const double length = std::stod(run.at("metric length REAL"));
            EXPECT_GT(length, 0.99 * 12.8803);  // never below the geodesic of the obstacle-free problem
            EXPECT_LT(length, STRAIGHT_LINE_LENGTH);
        }
    }
}
