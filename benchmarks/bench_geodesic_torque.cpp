/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The paper's statement, measured: a geodesic traversed at constant speed without gravity needs (almost) no
// torque, the straight joint-space line at the same duration does. Each case times both curves at constant kinetic
// energy over T = 2 s with gravity off (trajectory::PathTimer, 1 kHz samples) and reports the ratio of their RMS
// torques (target of the trajectory issue: under 1%).
// - BM_GeodesicTorqueFrankaRandomPairs: the pairs of `kef refine --robot franka --random-pairs 10` (seed 1, margin
//   0.2 rad: the same generator and draws), the discrete geodesic from the straight line with kef refine's options
//   (32 segments) and N subdivisions (64, 128, 256 segments). A pair whose geodesic runs along a joint limit is
//   counted apart (at_limit): the limit pushes the curve, and that push is a torque.
// - BM_GeodesicTorquePlanar2/N: planar2 (2.5, 2.0) -> (-0.5, -0.8): the fast-marching geodesic of an N^2 field as
//   backtracked, and that geodesic relaxed into a discrete geodesic on 64 segments.

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/Geodesic.h>
#include <ompl_kef/field/Grid.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/trajectory/PathTimer.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
    using namespace ompl_kef;

    /** RMS torque of \p path at constant kinetic energy over 2 s, gravity off, on \p timer. */
    double rmsTorque(const trajectory::PathTimer &timer, const robots::JointPath &path)
    {
        trajectory::TimingRequest request;
        request.mode = trajectory::TimingMode::CONSTANT_ENERGY;
        request.duration = 2.0;
        request.rateHz = 1000.0;
        request.options.gravity.setZero();
        return timer.time(path, request).figures.torqueRms;
    }

    /** A timer without limits: the duration is given, so none is needed. */
    trajectory::PathTimer unlimitedTimer(const robots::RobotModelConstPtr &robot)
    {
        robots::JointLimits limits = robots::jointLimits(*robot);
        const double inf = std::numeric_limits<double>::infinity();
        limits.velocity.setConstant(inf);
        limits.acceleration.setConstant(inf);
        limits.effort.setConstant(inf);
        return trajectory::PathTimer(robot, limits);
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    void BM_GeodesicTorqueFrankaRandomPairs(benchmark::State &state)
    {
        const auto robot = catalogue::loadRobot("franka");
        const trajectory::PathTimer timer = unlimitedTimer(robot);
        const Eigen::VectorXd lo = robot->lowerBounds().array() + 0.2, hi = robot->upperBounds().array() - 0.2;
        std::vector<double> ratios, interior;
        int atLimit = 0;
        for (auto _ : state)
        {
            ratios.clear();
            interior.clear();
            atLimit = 0;
            std::mt19937_64 rng(1);
            for (int p = 0; p < 10; ++p)
            {
                const Eigen::VectorXd a = util::uniformInBox(rng, lo, hi), b = util::uniformInBox(rng, lo, hi);
                robots::DiscreteGeodesicOptions options;  // kef refine's: 32 segments, then state.range(0) halvings
                options.subdivisions = static_cast<unsigned int>(state.range(0));
                const robots::JointPath geodesic = robots::minimizeDiscreteGeodesic(*robot, {a, b}, options).path;
                ratios.push_back(rmsTorque(timer, geodesic) / rmsTorque(timer, {a, b}));
                // A geodesic that runs along a joint limit is one of the box, not of the free manifold: the limit
                // pushes it, and that push is a torque.
                const bool touches = std::any_of(geodesic.begin(), geodesic.end(),
                                                 [&](const Eigen::VectorXd &q) {
                                                     return std::min((q - robot->lowerBounds()).minCoeff(),
                                                                     (robot->upperBounds() - q).minCoeff()) < 1e-9;
                                                 });
                atLimit += touches ? 1 : 0;
                if (!touches)
                    interior.push_back(ratios.back());
            }
        }
        state.counters["ratio_median"] = median(ratios);
        state.counters["ratio_max"] = *std::max_element(ratios.begin(), ratios.end());
        state.counters["at_limit"] = atLimit;
        if (!interior.empty())
        {
            state.counters["interior_median"] = median(interior);
            state.counters["interior_max"] = *std::max_element(interior.begin(), interior.end());
        }
    }
    BENCHMARK(BM_GeodesicTorqueFrankaRandomPairs)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1);

    void BM_GeodesicTorquePlanar2(benchmark::State &state)
    {
        const auto robot = catalogue::loadRobot("planar2");
        const trajectory::PathTimer timer = unlimitedTimer(robot);
        const auto n = static_cast<unsigned int>(state.range(0));
        const Eigen::Vector2d seed(-0.5, -0.8), goal(2.5, 2.0);
        double field = 0.0, relaxed = 0.0, straight = 0.0;
        for (auto _ : state)
        {
            const field::Grid grid(robot->lowerBounds(), robot->upperBounds(), {n, n});
            const robots::JointPath backtracked =
                field::backtrackGeodesic(*field::fastMarch(*robot, grid, {seed}), *robot, goal).path;
            robots::JointPath initial;
            for (std::size_t k = 0; k < backtracked.size(); k += std::max<std::size_t>(1, backtracked.size() / 32))
                initial.push_back(backtracked[k]);
            initial.back() = backtracked.back();
            robots::DiscreteGeodesicOptions options;
            options.segments = 0;
            options.subdivisions = static_cast<unsigned int>(state.range(1));
            options.energyTolerance = options.gradientTolerance = 1e-10;
            straight = rmsTorque(timer, {backtracked.front(), backtracked.back()});
            field = rmsTorque(timer, backtracked);
            relaxed = rmsTorque(timer, robots::minimizeDiscreteGeodesic(*robot, initial, options).path);
        }
        state.counters["straight_Nm"] = straight;
        state.counters["field_ratio"] = field / straight;
        state.counters["relaxed_ratio"] = relaxed / straight;
    }
    BENCHMARK(BM_GeodesicTorquePlanar2)
        ->Args({401, 1})
        ->Args({801, 1})
        ->Args({801, 3})
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
