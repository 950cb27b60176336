/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The discrete geodesic (robots::minimizeDiscreteGeodesic) from the straight line: planar2's issue query and
// 20 Franka pairs 0.2 rad inside every joint limit, drawn as `kef refine --random-pairs 20 --seed 1` draws them
// (std::mt19937_64, start then goal, joint by joint). Counters: metric lengths, ratios, time per pair.

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <random>

namespace
{
    using ompl_kef::robots::JointPath;

    void BM_Planar2StraightLineGeodesic(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("planar2");
        const JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
        ompl_kef::robots::DiscreteGeodesicResult r;
        for (auto _ : state)
        {
            r = ompl_kef::robots::minimizeDiscreteGeodesic(*robot, line);
            benchmark::DoNotOptimize(r.metricLength);
        }
        state.counters["metric_length"] = r.metricLength;
        state.counters["straight_metric_length"] = r.initialMetricLength;
        state.counters["iterations"] = r.iterations;
    }
    BENCHMARK(BM_Planar2StraightLineGeodesic)->Unit(benchmark::kMillisecond);

    std::vector<JointPath> frankaPairs(const ompl_kef::robots::RobotModel &robot, unsigned int count)
    {
        std::mt19937_64 rng(1);
        const Eigen::VectorXd lo = robot.lowerBounds().array() + 0.2;
        const Eigen::VectorXd hi = robot.upperBounds().array() - 0.2;
        std::vector<JointPath> pairs;
        for (unsigned int p = 0; p < count; ++p)
        {
            const Eigen::VectorXd a = ompl_kef::util::uniformInBox(rng, lo, hi);
            const Eigen::VectorXd b = ompl_kef::util::uniformInBox(rng, lo, hi);
            pairs.push_back({a, b});
        }
        return pairs;
    }

    void BM_FrankaTwentyPairsGeodesic(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("franka_nohand");
        const std::vector<JointPath> pairs = frankaPairs(*robot, 20);
        std::vector<double> ratios;
        for (auto _ : state)
        {
            ratios.clear();
            for (const JointPath &line : pairs)
            {
                const auto r = ompl_kef::robots::minimizeDiscreteGeodesic(*robot, line);
                ratios.push_back(r.metricLength / r.initialMetricLength);
            }
        }
        std::sort(ratios.begin(), ratios.end());
        state.counters["ratio_min"] = ratios.front();
        state.counters["ratio_median"] = 0.5 * (ratios[9] + ratios[10]);
        state.counters["ratio_max"] = ratios.back();
        state.counters["pairs_per_s"] = benchmark::Counter(20.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_FrankaTwentyPairsGeodesic)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
