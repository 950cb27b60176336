/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Energy-aware goal choice (issue target: on 100 random reachable Franka pose goals from random starts, the
// median metric length of the refined path at least 10% below that of the first IK solution and of the
// joint-space-nearest one). Each query: a start and a goal configuration uniform 0.1 rad inside the joint limits
// (std::mt19937_64 seed 1, start then goal), the goal's panda_hand_tcp pose as the target (full pose), and K = 8
// IK solutions of it from random starts (robots::solveInverseKinematics, default tolerances, same generator).
// Goals: the first solution, the solution nearest the start in joint space, and planners::chooseEnergyAwareGoal()
// over the K solutions (shipped neural field; BM_EnergyAwareGoalNoField: the straight-line fallback;
// BM_EnergyAwareGoalNoStartSeed: without the candidate of its own seeded from the start;
// BM_EnergyAwareGoalFreeToolAxis: rotation about the tool's z axis free, in the IK and the choice). The refined
// path to each goal is the discrete geodesic from the start (robots::minimizeDiscreteGeodesic(), default options,
// collisions ignored). Each benchmark iteration is one query. Counters: the medians and quartiles (q1, q3) of
// length(energy) / length(first) and length(energy) / length(nearest), the median lengths, and the median time of
// one choice (ms), and the fractions of goals from the start seed and moved by the geodesic refinement, and of
// start seeds that reached the pose.
// Run: build/bin/bench_energy_goal

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/planners/EnergyAwareGoal.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/util/Random.h>
#include <ompl_kef/util/Statistics.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace
{
    using ompl_kef::util::quantile;
    namespace rb = ompl_kef::robots;
    namespace pl = ompl_kef::planners;

    constexpr int QUERIES = 100;
    constexpr std::size_t SOLUTIONS = 8;
    constexpr double MARGIN = 0.1;
    const char *const TOOL = "panda_hand_tcp";

    struct Query
    {
        Eigen::VectorXd start;
        rb::LinkPose target;
        std::vector<Eigen::VectorXd> solutions;  // in the order found
    };

    std::vector<Query> makeQueries(const rb::RobotModel &robot, int tool, rb::FreeAxis axis)
    {
        const auto data = robot.createData();
        std::mt19937_64 rng(1);
        const Eigen::VectorXd lo = robot.lowerBounds().array() + MARGIN;
        const Eigen::VectorXd hi = robot.upperBounds().array() - MARGIN;
        std::vector<Query> queries;
        for (int k = 0; k < QUERIES; ++k)
        {
            Query q;
            q.start = ompl_kef::util::uniformInBox(rng, lo, hi);
            q.target = rb::computeLinkPose(robot, *data, tool, ompl_kef::util::uniformInBox(rng, lo, hi));
            for (int attempt = 0; attempt < 4 * int(SOLUTIONS) && q.solutions.size() < SOLUTIONS; ++attempt)
            {
                rb::IkOptions ik;
                ik.freeAxis = axis;
                const rb::IkResult r = rb::solveInverseKinematics(robot, *data, tool, q.target, ik, rng);
                if (r.solved)
                {
                    q.solutions.push_back(r.q);
                }
            }
            queries.push_back(q);
        }
        return queries;
    }

    const Eigen::VectorXd &nearest(const Query &q)
    {
        return *std::min_element(q.solutions.begin(), q.solutions.end(),
                                 [&q](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
                                 { return (a - q.start).norm() < (b - q.start).norm(); });
    }

    double refinedLength(const rb::RobotModel &robot, const Eigen::VectorXd &start, const Eigen::VectorXd &goal)
    {
        return rb::minimizeDiscreteGeodesic(robot, {start, goal}).metricLength;
    }

    void report(benchmark::State &state, const std::map<std::string, std::vector<double>> &figures)
    {
        for (const auto &name : {"energy_over_first", "energy_over_nearest"})
        {
            const std::vector<double> &v = figures.at(name);
            state.counters[std::string(name) + "_q1"] = quantile(v, 0.25);
            state.counters[std::string(name) + "_median"] = quantile(v, 0.5);
            state.counters[std::string(name) + "_q3"] = quantile(v, 0.75);
        }
        for (const auto &name : {"length_first", "length_nearest", "length_energy", "choice_ms"})
        {
            state.counters[std::string(name) + "_median"] = quantile(figures.at(name), 0.5);
        }
        for (const auto &name : {"from_start_seed", "start_seed_on_pose", "geodesic_refined"})
        {
            const std::vector<double> &v = figures.at(name);
            state.counters[std::string(name) + "_fraction"] =
                std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
        }
        state.counters["queries"] = double(figures.at("choice_ms").size());
    }

    void runEnergyGoal(benchmark::State &state, const ompl_kef::field::PairwiseEnergyField *field,
                       bool seedFromStart = true, rb::FreeAxis axis = rb::FreeAxis::NONE)
    {
        const auto robot = ompl_kef::catalogue::loadRobot("franka");
        const int tool = rb::linkIndexOrThrow(*robot, TOOL);
        const std::vector<Query> queries = makeQueries(*robot, tool, axis);
        pl::EnergyAwareGoalOptions options;
        options.candidates = SOLUTIONS;
        options.seedFromStart = seedFromStart;
        std::map<std::string, std::vector<double>> f;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const Query &q = queries[i++ % queries.size()];
            if (q.solutions.empty())
            {
                continue;
            }
            const auto begin = std::chrono::steady_clock::now();
            const pl::EnergyAwareGoal g =
                pl::chooseEnergyAwareGoal(*robot, tool, q.target, axis, q.start, q.solutions, field, {}, options);
            f["choice_ms"].push_back(1e3 *
                                     std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
            state.PauseTiming();
            const double first = refinedLength(*robot, q.start, q.solutions.front());
            const double near = refinedLength(*robot, q.start, nearest(q));
            const double energy = refinedLength(*robot, q.start, g.goal);
            f["length_first"].push_back(first);
            f["length_nearest"].push_back(near);
            f["length_energy"].push_back(energy);
            f["energy_over_first"].push_back(energy / first);
            f["energy_over_nearest"].push_back(energy / near);
            f["from_start_seed"].push_back(g.fromStartSeed ? 1.0 : 0.0);
            f["start_seed_on_pose"].push_back(g.startSeed.size() > 0 ? 1.0 : 0.0);
            f["geodesic_refined"].push_back(g.geodesicRefined ? 1.0 : 0.0);
            state.ResumeTiming();
        }
        report(state, f);
    }

    void BM_EnergyAwareGoal(benchmark::State &state)
    {
        const ompl_kef::neural::NeuralModel model =
            ompl_kef::catalogue::loadNeuralModel(ompl_kef::catalogue::findNeuralModel("franka"), "franka");
        runEnergyGoal(state, model.field.get());
    }
    BENCHMARK(BM_EnergyAwareGoal)->Iterations(QUERIES)->Unit(benchmark::kMillisecond);

    void BM_EnergyAwareGoalNoField(benchmark::State &state)
    {
        runEnergyGoal(state, nullptr);
    }
    BENCHMARK(BM_EnergyAwareGoalNoField)->Iterations(QUERIES)->Unit(benchmark::kMillisecond);

    /** The neural field, without the candidate seeded from the start: the K solutions alone. */
    void BM_EnergyAwareGoalNoStartSeed(benchmark::State &state)
    {
        const ompl_kef::neural::NeuralModel model =
            ompl_kef::catalogue::loadNeuralModel(ompl_kef::catalogue::findNeuralModel("franka"), "franka");
        runEnergyGoal(state, model.field.get(), false);
    }
    BENCHMARK(BM_EnergyAwareGoalNoStartSeed)->Iterations(QUERIES)->Unit(benchmark::kMillisecond);

    /** The neural field, rotation about the tool's z axis free (a symmetric tool) for the IK solutions and the
        choice: a two-dimensional self-motion. */
    void BM_EnergyAwareGoalFreeToolAxis(benchmark::State &state)
    {
        const ompl_kef::neural::NeuralModel model =
            ompl_kef::catalogue::loadNeuralModel(ompl_kef::catalogue::findNeuralModel("franka"), "franka");
        runEnergyGoal(state, model.field.get(), true, rb::FreeAxis::Z);
    }
    BENCHMARK(BM_EnergyAwareGoalFreeToolAxis)->Iterations(QUERIES)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
