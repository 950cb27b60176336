/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/geometric/KefSetup.h>
#include <ompl_kef/geometric/MetricPathRefiner.h>
#include <ompl_kef/io/PathCsv.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <ostream>
#include <random>

#include "Command.h"
#include "Json.h"
#include "OutputFile.h"
#include "RobotOptions.h"
#include "SceneOptions.h"
#include "Statistics.h"

namespace kef
{
    namespace
    {
        unsigned int integer(const ParsedArgs &args, const std::string &name, unsigned int lo, unsigned int hi)
        {
            const double v = args.number(name);
            if (!(v >= lo && v <= hi) || v != std::floor(v))
            {
                throw UsageError("--" + name + " " + args.value(name) + ": expected an integer in [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
            }
            return static_cast<unsigned int>(v);
        }

        JsonObject distribution(const std::vector<double> &v)
        {
            JsonObject o;
            o.add("min", quantile(v, 0.0))
                .add("p05", quantile(v, 0.05))
                .add("median", quantile(v, 0.5))
                .add("p95", quantile(v, 0.95))
                .add("max", quantile(v, 1.0));
            return o;
        }

        ompl_kef::robots::DiscreteGeodesicOptions geodesicOptions(const ParsedArgs &args)
        {
            ompl_kef::robots::DiscreteGeodesicOptions o;
            o.segments = integer(args, "segments", 1, 100000);
            o.subdivisions = integer(args, "subdivisions", 0, 10);
            return o;
        }

        /** `--random-pairs N`: straight line against the discrete geodesic from it, collisions ignored. */
        int runRandomPairs(const ParsedArgs &args, std::ostream &out)
        {
            if (args.has("path") || args.has("scene") || args.has("out") || args.has("metric-only"))
            {
                throw UsageError(
                    "--random-pairs takes no --path, --scene, --out or --metric-only (it measures the metric only)");
            }
            refuseCollisionOptions(args, "--random-pairs measures the metric only");
            const unsigned int pairs = integer(args, "random-pairs", 1, 100000);
            const unsigned int seed = integer(args, "seed", 0, 4294967295u);
            const double margin = args.number("margin");
            const auto robot = loadRobotFromArgs(args);
            const Eigen::VectorXd lo = robot->lowerBounds().array() + margin;
            const Eigen::VectorXd hi = robot->upperBounds().array() - margin;
            if (!(margin >= 0.0) || !((hi - lo).minCoeff() > 0.0))
            {
                throw UsageError("--margin " + args.value("margin") + ": expected a non-negative margin smaller " +
                                 "than half of every joint range of robot '" + robot->name() + "'");
            }
            ompl_kef::robots::DiscreteGeodesicOptions options = geodesicOptions(args);
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            std::unique_ptr<OutputFile> pairsFile;  // written pair by pair, closed (and checked) after the last
            if (args.has("pairs-out"))
            {
                pairsFile = std::make_unique<OutputFile>("pairs-out", args.value("pairs-out"));
                pairsFile->stream()
                    << "# kef refine --random-pairs " << pairs << " --seed " << seed << " --margin " << margin
                    << " --robot " << robot->name()
                    << "\n# pair, start (n), goal (n), straight_metric_length, geodesic_metric_length\n";
            }
            std::vector<double> straight, geodesic, ratio, times, cpuTimes;
            std::vector<std::vector<double>> rows;
            unsigned int converged = 0, iterations = 0;
            for (unsigned int p = 0; p < pairs; ++p)
            {
                Eigen::VectorXd a(robot->dimension()), b(robot->dimension());
                for (unsigned int k = 0; k < robot->dimension(); ++k)
                {
                    a[k] = lo[k] + unit(rng) * (hi[k] - lo[k]);
                }
                for (unsigned int k = 0; k < robot->dimension(); ++k)
                {
                    b[k] = lo[k] + unit(rng) * (hi[k] - lo[k]);
                }
                const std::clock_t cpu0 = std::clock();
                const auto r = ompl_kef::robots::minimizeDiscreteGeodesic(*robot, {a, b}, options);
                cpuTimes.push_back(static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
                straight.push_back(r.initialMetricLength);
                geodesic.push_back(r.metricLength);
                ratio.push_back(r.metricLength / r.initialMetricLength);
                times.push_back(r.time);
                converged += r.converged ? 1 : 0;
                iterations += r.iterations;
                rows.push_back({r.initialMetricLength, r.metricLength, ratio.back(), r.time, cpuTimes.back(),
                                static_cast<double>(r.iterations), r.converged ? 1.0 : 0.0});
                std::cerr << "pair " << p + 1 << "/" << pairs << ": straight " << r.initialMetricLength << ", geodesic "
                          << r.metricLength << " (ratio " << ratio.back() << "), " << r.iterations << " iterations, "
                          << r.time << " s (cpu " << cpuTimes.back() << " s)\n"
                          << std::flush;
                if (pairsFile)
                {
                    std::ostream &row = pairsFile->stream();
                    row << p;
                    for (const Eigen::VectorXd *q : {&a, &b})
                    {
                        for (Eigen::Index k = 0; k < q->size(); ++k)
                        {
                            row << "," << ompl_kef::io::formatDouble((*q)[k]);
                        }
                    }
                    row << "," << ompl_kef::io::formatDouble(r.initialMetricLength) << ","
                        << ompl_kef::io::formatDouble(r.metricLength) << "\n";
                }
            }
            if (pairsFile)
            {
                pairsFile->close();
            }
            double total = 0.0;
            for (double t : times)
            {
                total += t;
            }
            if (args.has("json"))
            {
                JsonObject json;
                json.add("robot", robot->name())
                    .add("pairs", pairs)
                    .add("seed", seed)
                    .add("margin", margin)
                    .add("segments", options.segments)
                    .add("subdivisions", options.subdivisions)
                    .add("ratio", distribution(ratio))
                    .add("straight_metric_length", distribution(straight))
                    .add("geodesic_metric_length", distribution(geodesic))
                    .add("time_s", distribution(times))
                    .add("cpu_time_s", distribution(cpuTimes))
                    .add("total_time_s", total)
                    .add("converged", converged)
                    .add("iterations", iterations)
                    .add("columns", std::string("straight_metric_length,geodesic_metric_length,ratio,time_s,cpu_time_s,"
                                                "iterations,converged"))
                    .add("results", rows);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setprecision(6);
                const auto row = [&out](const std::string &k) -> std::ostream & { return out << std::setw(26) << k; };
                row("robot") << robot->name() << "\n";
                row("pairs") << pairs << " (seed " << seed << ", margin " << margin << " rad)\n";
                row("ratio geodesic/straight") << "min " << quantile(ratio, 0) << ", median " << quantile(ratio, 0.5)
                                               << ", max " << quantile(ratio, 1) << "\n";
                row("time per pair (s)") << "median " << quantile(times, 0.5) << ", max " << quantile(times, 1)
                                         << " (cpu: median " << quantile(cpuTimes, 0.5) << ", max "
                                         << quantile(cpuTimes, 1) << ")\n";
                row("converged") << converged << " of " << pairs << "\n";
            }
            return EXIT_OK;
        }

        int runPathFile(const ParsedArgs &args, std::ostream &out)
        {
            if (!args.has("path"))
            {
                throw UsageError("kef refine needs --path FILE (or --random-pairs N)");
            }
            refuseOptionsThatDoNotApply(args, {"margin", "pairs-out"}, false,
                                        "applies to --random-pairs only, not to --path");
            const double seconds = timeOption(args, "time");
            const double resolution = resolutionOption(args);
            const unsigned int seed = integer(args, "seed", 0, 4294967295u);
            if (seed != 0)
            {
                ompl::RNG::setSeed(seed);
            }
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const auto robot = loadRobotFromArgs(args);
            const ompl_kef::io::PathFile file = ompl_kef::io::readPathCsv(args.value("path"), robot->dimension());
            ompl_kef::io::checkPathForRobot(file, *robot);
            const bool metricOnly = args.has("metric-only");
            if (metricOnly && args.has("scene"))
            {
                throw UsageError("--metric-only takes no --scene (it checks joint bounds only)");
            }
            ompl_kef::geometric::KefSetup ks(robot);
            const auto si = ks.getSpaceInformation();
            if (metricOnly)
            {
                refuseCollisionOptions(args, "--metric-only checks joint bounds only");
                ks.setStateValidityChecker([](const ompl::base::State *) { return true; });
            }
            else
            {
                const auto collision = loadCollisionFromArgs(args, robot);
                for (std::size_t i = 0; i < file.points.size(); ++i)
                {
                    requireValid(*collision, file.points[i],
                                 file.source + ":" + std::to_string(file.lines[i]) + ": point " + std::to_string(i));
                }
                ks.setStateValidityChecker(
                    std::make_shared<ompl_kef::collision::CollisionValidityChecker>(si, collision));
            }
            si->setStateValidityCheckingResolution(resolution);
            si->setup();
            ompl_kef::geometric::MetricPathRefinerOptions options;
            options.timeLimit = seconds;
            options.geodesic = geodesicOptions(args);
            ompl_kef::geometric::MetricPathRefiner refiner(si, robot, options);
            const std::string problem = refiner.checkPath(file.points);
            if (!problem.empty())
            {
                throw ompl_kef::Exception(file.source, problem);
            }
            ompl_kef::robots::JointPath path = file.points;
            const ompl_kef::geometric::MetricPathRefinerReport r = refiner.refine(path);
            if (args.has("out"))
            {
                writeOutputFile(
                    "out", args.value("out"),
                    [&](std::ostream &f)
                    { ompl_kef::io::writePathCsv(f, path, "kef refine: " + robot->name() + " from " + file.source); });
            }
            if (args.has("json"))
            {
                JsonObject json;
                json.add("robot", robot->name())
                    .add("metric_length", r.metricLength)
                    .add("euclidean_length", r.euclideanLength)
                    .add("points", static_cast<unsigned long>(r.points))
                    .add("valid", r.valid)
                    .add("input_metric_length", r.initialMetricLength)
                    .add("input_euclidean_length", r.initialEuclideanLength)
                    .add("input_points", static_cast<unsigned long>(file.points.size()))
                    .add("shortcut_metric_length", r.shortcutMetricLength)
                    .add("shortcuts", r.shortcuts)
                    .add("iterations", r.iterations)
                    .add("converged", r.converged)
                    .add("time_s", r.time)
                    .add("collision_checked", !metricOnly);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setprecision(10);
                const auto row = [&out](const std::string &k) -> std::ostream & { return out << std::setw(24) << k; };
                row("robot") << robot->name() << "\n";
                row("input metric length") << r.initialMetricLength << "\n";
                row("after shortcuts") << r.shortcutMetricLength << " (" << r.shortcuts << " shortcuts)\n";
                row("metric length") << r.metricLength << "\n";
                row("euclidean length") << r.euclideanLength << "\n";
                row("points") << r.points << "\n";
                row("valid") << (r.valid ? "yes" : "no") << "\n";
                row("iterations") << r.iterations << (r.converged ? " (converged)" : "") << "\n";
                row("time (s)") << r.time << "\n";
            }
            return EXIT_OK;
        }
    }  // namespace

    Command makeRefineCommand()
    {
        Command c;
        c.name = "refine";
        c.summary =
            "Shorten a valid path in metric length (Eq. (1) of the KEF paper): metric-aware shortcuts, then the "
            "discrete geodesic under collision constraints; never invalid or longer. --random-pairs measures the "
            "straight line against the discrete geodesic (the locally optimal ground truth) on random pairs.";
        c.options = robotOptionSpecs();
        const std::vector<OptionSpec> own = {
            {"path", "FILE", "CSV path to refine, one configuration per line"},
            sceneOptionSpec(),
            {"out", "FILE", "write the refined path as CSV"},
            {"metric-only", "", "no collision checks (joint bounds only): the discrete geodesic from --path"},
            {"time", "SECONDS", "refinement time budget (at most 1000000)", false, "1"},
            {"resolution", "F",
             "state validity checking resolution: motions are checked every F of the joint-space extent", false,
             "0.002"},
            {"segments", "N", "discrete geodesic: segments of the subdivided path before optimising", false, "32"},
            {"subdivisions", "N", "discrete geodesic: times every segment is halved after converging", false, "1"},
            {"random-pairs", "N", "instead of --path: N random start-goal pairs, straight line vs discrete geodesic"},
            {"margin", "RAD", "--random-pairs: distance of the pairs from every joint limit", false, "0.2"},
            {"pairs-out", "FILE", "--random-pairs: write the pairs and both lengths as CSV"},
            {"seed", "N", "random seed (shortcuts; the pairs of --random-pairs)", false, "1"},
            {"json", "",
             "print one JSON object (metric_length, euclidean_length, points, valid, input_metric_length, ...; "
             "with --random-pairs: ratio, time_s distributions and per-pair results)"},
        };
        c.options.insert(c.options.end(), own.begin(), own.end());
        const std::vector<OptionSpec> collisionSetup = collisionOptionSpecs();
        c.options.insert(c.options.end(), collisionSetup.begin(), collisionSetup.end());
        c.run = [](const ParsedArgs &args, std::ostream &out)
        { return args.has("random-pairs") ? runRandomPairs(args, out) : runPathFile(args, out); };
        return c;
    }
}  // namespace kef
