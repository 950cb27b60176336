/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Metric length of a 1,000-segment path on planar2 (target: under 1 ms), and of M(q) alone.

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/MetricLength.h>

#include <cmath>

namespace
{
    /** A smooth 1,000-segment path over most of planar2's joint box. */
    ompl_kef::robots::JointPath curvedPath(std::size_t segments)
    {
        ompl_kef::robots::JointPath path;
        for (std::size_t i = 0; i <= segments; ++i)
        {
            const double s = static_cast<double>(i) / static_cast<double>(segments);
            path.emplace_back(Eigen::Vector2d(-2.5 + 5.0 * s, 2.5 * std::sin(2.0 * M_PI * s)));
        }
        return path;
    }

    void BM_PathMetricLength1000Segments(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("planar2");
        auto data = robot->createData();
        const auto path = curvedPath(1000);
        double length = 0.0;
        for (auto _ : state)
        {
            length = ompl_kef::robots::pathMetricLength(*robot, *data, path);
            benchmark::DoNotOptimize(length);
        }
        state.counters["metric_length"] = length;
        state.counters["segments_per_s"] = benchmark::Counter(1000.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_PathMetricLength1000Segments)->Unit(benchmark::kMicrosecond);

    void BM_Planar2MassMatrix(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("planar2");
        auto data = robot->createData();
        Eigen::Vector2d q(0.3, -0.7);
        for (auto _ : state)
        {
            q[1] += 1e-9;
            benchmark::DoNotOptimize(ompl_kef::robots::computeMassMatrix(*robot, *data, q).data());
        }
    }
    BENCHMARK(BM_Planar2MassMatrix);

    void BM_Planar2MassMatrixDerivatives(benchmark::State &state)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("planar2");
        auto data = robot->createData();
        Eigen::Vector2d q(0.3, -0.7);
        for (auto _ : state)
        {
            q[1] += 1e-9;
            benchmark::DoNotOptimize(ompl_kef::robots::computeMassMatrixDerivatives(*robot, *data, q).data());
        }
    }
    BENCHMARK(BM_Planar2MassMatrixDerivatives);
}  // namespace

BENCHMARK_MAIN();
