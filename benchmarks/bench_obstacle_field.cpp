/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The neural field's own gradient flow among obstacles: for every query of a suite, the two-way gradient-flow
// geodesic of a model (neural::twoWayGradientFlow()), each of its two flows checked for collision at joint steps of
// at most 0.01 rad with the suite's collision checker, and the shorter valid flow that reached its end scored by
// its metric length over the query's best known reference (benchmarks/references/SUITE.json, key
// queries[].best_known_metric_length). Run by hand:
//   build/bin/bench_obstacle_field [SUITE] [MODEL...]
// e.g. build/bin/bench_obstacle_field franka_table franka /tmp/tuned.kefnn (default: franka_table and the
// shipped model of the suite's robot). Prints one line per query and model, then a summary per model.

#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/neural/GradientFlowGeodesic.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/util/Exception.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace
{
    /** The largest joint step between two collision checks along a flow (rad). */
    constexpr double CHECK_STEP = 0.01;

    /** The best known metric length of each query of \p suite's reference file, by query index. */
    std::map<std::size_t, double> bestKnownLengths(const std::string &suite)
    {
        const std::string file = std::string(OMPL_KEF_BENCHMARK_REFERENCES) + "/" + suite + ".json";
        const YAML::Node root = YAML::LoadFile(file);
        std::map<std::size_t, double> out;
        for (const YAML::Node &q : root["queries"])
        {
            try
            {
                out[q["query"].as<std::size_t>()] = q["best_known_metric_length"].as<double>();
            }
            catch (const YAML::Exception &)
            {
                // a query without a best known length (NaN in the file): none
            }
        }
        return out;
    }

    /** Whether every configuration of \p path, and of its segments at steps of at most CHECK_STEP rad, is inside the
        joint limits and free of collision. */
    bool pathIsValid(const ompl_kef::collision::CollisionChecker &checker, ompl_kef::collision::CollisionData &data,
                     const ompl_kef::robots::JointPath &path)
    {
        const ompl_kef::robots::RobotModel &robot = *checker.robot();
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            const Eigen::VectorXd d = path[i + 1] - path[i];
            const int steps = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / CHECK_STEP)));
            for (int k = (i == 0 ? 0 : 1); k <= steps; ++k)
            {
                const Eigen::VectorXd q = path[i] + (static_cast<double>(k) / steps) * d;
                if (!robot.isWithinBounds(q) || checker.isColliding(data, q))
                {
                    return false;
                }
            }
        }
        return path.size() >= 2;
    }

    struct FlowFigures
    {
        /** Metric length over the best known of the shorter valid flow that reached its end (NaN: none). */
        double ratio{std::nan("")};
        bool anyReached{false};
        /** Whether the straight line from start to goal is valid (the flow's task is easy where it is). */
        bool straightValid{false};
        double seconds{0.0};
    };

    FlowFigures measureQuery(const ompl_kef::field::PairwiseEnergyField &field,
                             const ompl_kef::catalogue::BenchmarkSuite &suite,
                             const ompl_kef::catalogue::BenchmarkQuery &q, double bestKnown)
    {
        const ompl_kef::robots::RobotModel &robot = *suite.robot;
        auto data = robot.createData();
        auto cdata = suite.collision->createData();
        FlowFigures f;
        f.straightValid = pathIsValid(*suite.collision, *cdata, ompl_kef::robots::JointPath{q.start, q.goal});
        const auto t0 = std::chrono::steady_clock::now();
        const ompl_kef::neural::TwoWayGradientFlow flows =
            ompl_kef::neural::twoWayGradientFlow(field, robot, *data, q.start, q.goal);
        f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double best = std::numeric_limits<double>::infinity();
        for (const ompl_kef::field::GeodesicPath *g : {&flows.fromStart, &flows.fromGoal})
        {
            f.anyReached = f.anyReached || g->reached;
            if (g->reached && pathIsValid(*suite.collision, *cdata, g->path))
            {
                best = std::min(best, ompl_kef::robots::pathMetricLength(robot, *data, g->path));
            }
        }
        if (std::isfinite(best))
        {
            f.ratio = best / bestKnown;
        }
        return f;
    }

    void printModelSummary(const std::string &model, const std::vector<FlowFigures> &all)
    {
        std::vector<double> ratios;
        unsigned int valid = 0, within = 0, reached = 0, straight = 0, bent = 0;
        for (const FlowFigures &f : all)
        {
            reached += f.anyReached ? 1 : 0;
            straight += f.straightValid ? 1 : 0;
            bent += (!f.straightValid && std::isfinite(f.ratio)) ? 1 : 0;
            if (std::isfinite(f.ratio))
            {
                ++valid;
                within += f.ratio <= 1.05 ? 1 : 0;
                ratios.push_back(f.ratio);
            }
        }
        std::sort(ratios.begin(), ratios.end());
        const double median = ratios.empty() ? std::nan("") : ratios[ratios.size() / 2];
        std::printf(
            "%s: %zu queries; a flow reached %u; valid flow %u; valid and within 5%% of the best known %u; "
            "median over the best known of the valid ones %.4f; straight line valid %u; valid flow where the straight "
            "line is not %u\n",
            model.c_str(), all.size(), reached, valid, within, median, straight, bent);
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        const std::string suiteName = argc > 1 ? argv[1] : "franka_table";
        const auto suite = ompl_kef::catalogue::benchmarkSuite(suiteName);
        std::vector<std::string> models;
        for (int i = 2; i < argc; ++i)
        {
            models.emplace_back(argv[i]);
        }
        if (models.empty())
        {
            models.push_back(suite.robotName);
        }
        const std::map<std::size_t, double> known = bestKnownLengths(suiteName);
        std::printf("model query reached valid length_over_best_known flow_seconds straight_valid\n");
        for (const std::string &model : models)
        {
            const auto field = ompl_kef::catalogue::loadNeuralModel(ompl_kef::catalogue::findNeuralModel(model),
                                                                    suite.robot->name(), suite.robot)
                                   .field;
            std::vector<FlowFigures> all;
            for (std::size_t i = 0; i < suite.queries.size(); ++i)
            {
                const auto it = known.find(i);
                if (suite.queries[i].goal.size() == 0 || it == known.end())
                {
                    continue;  // a pose goal, or no best known length
                }
                all.push_back(measureQuery(*field, suite, suite.queries[i], it->second));
                const FlowFigures &f = all.back();
                std::printf("%s %zu %d %d %.4f %.3f %d\n", model.c_str(), i, f.anyReached ? 1 : 0,
                            std::isfinite(f.ratio) ? 1 : 0, f.ratio, f.seconds, f.straightValid ? 1 : 0);
                std::fflush(stdout);
            }
            printModelSummary(model, all);
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 2;
    }
    return 0;
}
