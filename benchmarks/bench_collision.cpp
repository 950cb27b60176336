/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Collision-checking throughput (targets of the collision issue):
//  - Franka with the shipped meshes, self-collision plus a scene of 10 boxes (benchmarks/scenes/franka_10_boxes.yaml),
//    over 10,000 random configurations; reports checks per second and the fraction in collision;
//  - the 401 x 401 obstacle mask of planar2 with a 3-obstacle scene on 2 threads.

#include <benchmark/benchmark.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/base/ObstacleMask.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/util/Random.h>

#include <random>

namespace
{
    const std::string SCENES = OMPL_KEF_BENCHMARK_SCENES;

    void BM_FrankaValidity10Boxes(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("franka");
        const auto scene = ompl_kef::collision::loadScene(SCENES + "/franka_10_boxes.yaml");
        const auto checker = ompl_kef::catalogue::makeCollisionChecker("franka", robot, scene);
        auto data = checker->createData();
        std::mt19937_64 rng(42);
        std::vector<Eigen::VectorXd> samples(10000, Eigen::VectorXd(robot->dimension()));
        for (auto &q : samples)
        {
            q = ompl_kef::util::uniformInBox(rng, robot->lowerBounds(), robot->upperBounds());
        }
        std::size_t i = 0, colliding = 0, checks = 0;
        for (auto _ : state)
        {
            colliding += checker->isColliding(*data, samples[i]) ? 1 : 0;
            ++checks;
            i = (i + 1) % samples.size();
        }
        state.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kIsRate);
        state.counters["colliding_fraction"] = static_cast<double>(colliding) / static_cast<double>(checks);
    }
    BENCHMARK(BM_FrankaValidity10Boxes)
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(10000)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);

    void BM_Planar2Mask401(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("planar2");
        const auto scene = ompl_kef::collision::loadScene(SCENES + "/planar2_3_obstacles.yaml");
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
        space->setBounds(-M_PI, M_PI);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        auto validity = std::make_shared<ompl_kef::collision::CollisionValidityChecker>(
            si, ompl_kef::catalogue::makeCollisionChecker("planar2", robot, scene));
        si->setStateValidityChecker(validity);
        si->setup();
        const ompl_kef::field::Grid grid(robot->lowerBounds(), robot->upperBounds(), {401, 401});
        std::size_t blocked = 0;
        for (auto _ : state)
        {
            const auto mask = ompl_kef::base::ObstacleMask::compute(grid, space, *validity, 2);
            blocked = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
        }
        state.counters["blocked_fraction"] = static_cast<double>(blocked) / static_cast<double>(grid.size());
    }
    BENCHMARK(BM_Planar2Mask401)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
