/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Inverse kinematics of the Franka's tool frame panda_hand_tcp, full pose (targets of the issue: >= 99.5% solved
// within 1 mm and 0.01 rad, median < 50 us per solve). Each benchmark iteration solves one target, the pose of a
// seeded random configuration within the joint limits, from a random start; 2000 targets, each once. Counters:
// solve_rate (solved / targets), median_us (median wall time of one solve), iterations and restarts (means).
// Run: build/bin/bench_ik

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

namespace
{
    namespace rb = ompl_kef::robots;

    constexpr int TARGETS = 2000;
    const char *const TOOL = "panda_hand_tcp";

    /** The tool poses of TARGETS configurations drawn uniformly within \p robot's joint limits (seed 1). */
    std::vector<rb::LinkPose> targets(const rb::RobotModel &robot, rb::RobotData &data)
    {
        std::mt19937_64 rng(1);
        std::vector<rb::LinkPose> out;
        for (int t = 0; t < TARGETS; ++t)
        {
            out.push_back(rb::computeLinkPose(
                robot, data, TOOL, ompl_kef::util::uniformInBox(rng, robot.lowerBounds(), robot.upperBounds())));
        }
        return out;
    }

    /** Solves every target once with \p options, timing each solve. */
    void runFrankaIk(benchmark::State &state, const rb::IkOptions &options)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("franka");
        const auto data = robot->createData();
        const int tool = rb::linkIndexOrThrow(*robot, TOOL);
        const std::vector<rb::LinkPose> poses = targets(*robot, *data);
        std::mt19937_64 rng(2);  // the random starts
        std::vector<double> seconds;
        seconds.reserve(TARGETS);
        double solved = 0.0, iterations = 0.0, restarts = 0.0;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto begin = std::chrono::steady_clock::now();
            const rb::IkResult r =
                rb::solveInverseKinematics(*robot, *data, tool, poses[i++ % poses.size()], options, rng);
            seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
            benchmark::DoNotOptimize(r.q.data());
            solved += r.solved ? 1.0 : 0.0;
            iterations += r.iterations;
            restarts += r.restarts;
        }
        const double n = static_cast<double>(seconds.size());
        std::nth_element(seconds.begin(), seconds.begin() + static_cast<long>(seconds.size() / 2), seconds.end());
        state.counters["solve_rate"] = solved / n;
        state.counters["median_us"] = 1e6 * seconds[seconds.size() / 2];
        state.counters["iterations"] = iterations / n;
        state.counters["restarts"] = restarts / n;
    }

    /** The tolerances: 1 mm and 0.01 rad. */
    void BM_FrankaIk1mm(benchmark::State &state)
    {
        rb::IkOptions options;
        options.positionTolerance = 1e-3;
        options.orientationTolerance = 1e-2;
        runFrankaIk(state, options);
    }
    BENCHMARK(BM_FrankaIk1mm)->Iterations(TARGETS)->Unit(benchmark::kMicrosecond);

    /** The default tolerances of IkOptions (0.1 mm, 1 mrad), as `kef ik` uses them. */
    void BM_FrankaIkDefaultTolerances(benchmark::State &state)
    {
        runFrankaIk(state, rb::IkOptions{});
    }
    BENCHMARK(BM_FrankaIkDefaultTolerances)->Iterations(TARGETS)->Unit(benchmark::kMicrosecond);

    /** Rotation about the tool's z axis free (a symmetric tool), default tolerances. */
    void BM_FrankaIkFreeToolAxis(benchmark::State &state)
    {
        rb::IkOptions options;
        options.freeAxis = rb::FreeAxis::Z;
        runFrankaIk(state, options);
    }
    BENCHMARK(BM_FrankaIkFreeToolAxis)->Iterations(TARGETS)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
