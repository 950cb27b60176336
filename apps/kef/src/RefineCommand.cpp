/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>
#include <ompl_kef/util/Statistics.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <ostream>
#include <random>

#include "Command.h"
#include "OutputFile.h"
#include "Report.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    using ompl_kef::util::quantile;

    namespace
    {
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
            o.segments = args.count("segments");
            o.subdivisions = args.count("subdivisions");
            return o;
        }

        /** The options of `--random-pairs` read before the robot is loaded. */
        struct RandomPairsOptions
        {
            unsigned int pairs{0};
            unsigned int seed{0};
            double margin{0.0};
        };

        RandomPairsOptions readRandomPairsOptions(const ParsedArgs &args)
        {
            if (args.has("path") || args.has("scene") || args.has("out") || args.has("metric-only"))
            {
                throw UsageError(
                    "--random-pairs takes no --path, --scene, --out or --metric-only (it measures the metric only)");
            }
            refuseCollisionOptions(args, "--random-pairs measures the metric only");
            RandomPairsOptions o;
            o.pairs = args.count("random-pairs");
            o.seed = args.count("seed");
            o.margin = args.number("margin");
            return o;
        }

        /** The figures of the random pairs, one entry per pair. */
        struct PairFigures
        {
            std::vector<double> straight, geodesic, ratio, times, cpuTimes;
            std::vector<std::vector<double>> rows;
            unsigned int converged{0}, iterations{0};
        };

        /** The pairs file of `--pairs-out`, its header written; null without the option. */
        std::unique_ptr<OutputFile> openPairsFile(const ParsedArgs &args, const RandomPairsOptions &o,
                                                  const std::string &robotName)
        {
            if (!args.has("pairs-out"))
            {
                return nullptr;
            }
            auto file = std::make_unique<OutputFile>("pairs-out", args.value("pairs-out"));
            file->stream() << "# kef refine --random-pairs " << o.pairs << " --seed " << o.seed << " --margin "
                           << o.margin << " --robot " << robotName
                           << "\n# pair, start (n), goal (n), straight_metric_length, geodesic_metric_length\n";
            return file;
        }

        /** Pair \p p of the pairs file: its index, start, goal and both lengths. */
        void writePairRow(std::ostream &row, unsigned int p, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                          const ompl_kef::robots::DiscreteGeodesicResult &r)
        {
            row << p;
            for (const Eigen::VectorXd *q : {&a, &b})
            {
                for (Eigen::Index k = 0; k < q->size(); ++k)
                {
                    row << "," << ompl_kef::robots::formatDouble((*q)[k]);
                }
            }
            row << "," << ompl_kef::robots::formatDouble(r.initialMetricLength) << ","
                << ompl_kef::robots::formatDouble(r.metricLength) << "\n";
        }

        /** The discrete geodesic of the pair (\p a, \p b) from its straight line, added to \p f and said on
            stderr. */
        ompl_kef::robots::DiscreteGeodesicResult scorePair(const ompl_kef::robots::RobotModel &robot,
                                                           const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                                                           const ompl_kef::robots::DiscreteGeodesicOptions &options,
                                                           unsigned int p, unsigned int pairs, PairFigures &f)
        {
            const std::clock_t cpu0 = std::clock();
            const auto r = ompl_kef::robots::minimizeDiscreteGeodesic(robot, {a, b}, options);
            f.cpuTimes.push_back(static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
            f.straight.push_back(r.initialMetricLength);
            f.geodesic.push_back(r.metricLength);
            f.ratio.push_back(r.metricLength / r.initialMetricLength);
            f.times.push_back(r.time);
            f.converged += r.converged ? 1 : 0;
            f.iterations += r.iterations;
            f.rows.push_back({r.initialMetricLength, r.metricLength, f.ratio.back(), r.time, f.cpuTimes.back(),
                              static_cast<double>(r.iterations), r.converged ? 1.0 : 0.0});
            std::cerr << "pair " << p + 1 << "/" << pairs << ": straight " << r.initialMetricLength << ", geodesic "
                      << r.metricLength << " (ratio " << f.ratio.back() << "), " << r.iterations << " iterations, "
                      << r.time << " s (cpu " << f.cpuTimes.back() << " s)\n"
                      << std::flush;
            return r;
        }

        /** The result of `--random-pairs`: distributions as JSON, medians and extremes as a table. */
        Report randomPairsReport(const std::string &robotName, const RandomPairsOptions &o,
                                 const ompl_kef::robots::DiscreteGeodesicOptions &options, const PairFigures &f)
        {
            double total = 0.0;
            for (double t : f.times)
            {
                total += t;
            }
            const auto num = [](double v) { return numberText(v, 6); };
            Report report(26);
            report.add("robot", robotName, "robot", robotName)
                .add("pairs", o.pairs, "pairs",
                     std::to_string(o.pairs) + " (seed " + std::to_string(o.seed) + ", margin " + num(o.margin) +
                         " rad)")
                .json("seed", o.seed)
                .json("margin", o.margin)
                .json("segments", options.segments)
                .json("subdivisions", options.subdivisions)
                .add("ratio", distribution(f.ratio), "ratio geodesic/straight",
                     "min " + num(quantile(f.ratio, 0)) + ", median " + num(quantile(f.ratio, 0.5)) + ", max " +
                         num(quantile(f.ratio, 1)))
                .json("straight_metric_length", distribution(f.straight))
                .json("geodesic_metric_length", distribution(f.geodesic))
                .add("time_s", distribution(f.times), "time per pair (s)",
                     "median " + num(quantile(f.times, 0.5)) + ", max " + num(quantile(f.times, 1)) + " (cpu: median " +
                         num(quantile(f.cpuTimes, 0.5)) + ", max " + num(quantile(f.cpuTimes, 1)) + ")")
                .json("cpu_time_s", distribution(f.cpuTimes))
                .json("total_time_s", total)
                .add("converged", f.converged, "converged",
                     std::to_string(f.converged) + " of " + std::to_string(o.pairs))
                .json("iterations", f.iterations)
                .json("columns", std::string("straight_metric_length,geodesic_metric_length,ratio,time_s,cpu_time_s,"
                                             "iterations,converged"))
                .json("results", f.rows);
            return report;
        }

        /** `--random-pairs N`: straight line against the discrete geodesic from it, collisions ignored. */
        int runRandomPairs(const ParsedArgs &args, std::ostream &out)
        {
            const RandomPairsOptions o = readRandomPairsOptions(args);
            const auto robot = loadRobotFromArgs(args);
            const Eigen::VectorXd lo = robot->lowerBounds().array() + o.margin;
            const Eigen::VectorXd hi = robot->upperBounds().array() - o.margin;
            if (!(o.margin >= 0.0) || !((hi - lo).minCoeff() > 0.0))
            {
                throw UsageError("--margin " + args.value("margin") + ": expected a non-negative margin smaller " +
                                 "than half of every joint range of robot '" + robot->name() + "'");
            }
            const ompl_kef::robots::DiscreteGeodesicOptions options = geodesicOptions(args);
            std::mt19937_64 rng(o.seed);
            // Written pair by pair, closed (and checked) after the last.
            std::unique_ptr<OutputFile> pairsFile = openPairsFile(args, o, robot->name());
            PairFigures figures;
            for (unsigned int p = 0; p < o.pairs; ++p)
            {
                const Eigen::VectorXd a = ompl_kef::util::uniformInBox(rng, lo, hi);
                const Eigen::VectorXd b = ompl_kef::util::uniformInBox(rng, lo, hi);
                const auto r = scorePair(*robot, a, b, options, p, o.pairs, figures);
                if (pairsFile)
                {
                    writePairRow(pairsFile->stream(), p, a, b, r);
                }
            }
            if (pairsFile)
            {
                pairsFile->close();
            }
            randomPairsReport(robot->name(), o, options, figures).print(out, args.has("json"));
            return EXIT_OK;
        }

        /** The validity checker of `--path`: joint bounds only with --metric-only, else the collision model of
            the options, at which every point of \p file must be valid. */
        void setPathValidityChecker(const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot,
                                    const ompl_kef::robots::PathFile &file, bool metricOnly,
                                    ompl_kef::catalogue::KefSetup &ks)
        {
            const auto si = ks.getSpaceInformation();
            if (metricOnly)
            {
                refuseCollisionOptions(args, "--metric-only checks joint bounds only");
                ks.setStateValidityChecker([](const ompl::base::State *) { return true; });
                return;
            }
            const auto collision = loadCollisionFromArgs(args, robot);
            for (std::size_t i = 0; i < file.points.size(); ++i)
            {
                requireValid(*collision, file.points[i],
                             file.source + ":" + std::to_string(file.lines[i]) + ": point " + std::to_string(i));
            }
            ks.setStateValidityChecker(std::make_shared<ompl_kef::collision::CollisionValidityChecker>(si, collision));
        }

        /** The result of `--path`: the refiner's report and the input's figures. */
        Report pathRefineReport(const std::string &robotName, const ompl_kef::planners::MetricPathRefinerReport &r,
                                std::size_t inputPoints, bool metricOnly)
        {
            const auto num = [](double v) { return numberText(v, 10); };
            Report report(24);
            report.add("robot", robotName, "robot", robotName)
                .row("input metric length", num(r.initialMetricLength))
                .row("after shortcuts",
                     num(r.shortcutMetricLength) + " (" + std::to_string(r.shortcuts) + " shortcuts)")
                .add("metric_length", r.metricLength, "metric length", num(r.metricLength))
                .add("euclidean_length", r.euclideanLength, "euclidean length", num(r.euclideanLength))
                .add("points", static_cast<unsigned long>(r.points), "points", std::to_string(r.points))
                .add("valid", r.valid, "valid", r.valid ? "yes" : "no")
                .json("input_metric_length", r.initialMetricLength)
                .json("input_euclidean_length", r.initialEuclideanLength)
                .json("input_points", static_cast<unsigned long>(inputPoints))
                .json("shortcut_metric_length", r.shortcutMetricLength)
                .json("shortcuts", r.shortcuts)
                .add("iterations", r.iterations, "iterations",
                     std::to_string(r.iterations) + (r.converged ? " (converged)" : ""))
                .json("converged", r.converged)
                .add("time_s", r.time, "time (s)", num(r.time))
                .json("collision_checked", !metricOnly);
            return report;
        }

        /** `--path FILE`: the refined path, never invalid or longer. */
        int runPathFile(const ParsedArgs &args, std::ostream &out)
        {
            if (!args.has("path"))
            {
                throw UsageError("kef refine needs --path FILE (or --random-pairs N)");
            }
            refuseOptionsThatDoNotApply(args, {"margin", "pairs-out"}, false,
                                        "applies to --random-pairs only, not to --path");
            const double seconds = args.real("time");
            const double resolution = args.real("resolution");
            const unsigned int seed = args.count("seed");
            if (seed != 0)
            {
                ompl::RNG::setSeed(seed);
            }
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const auto robot = loadRobotFromArgs(args);
            const ompl_kef::robots::PathFile file =
                ompl_kef::robots::readPathCsv(args.value("path"), robot->dimension());
            ompl_kef::robots::checkPathForRobot(file, *robot);
            const bool metricOnly = args.has("metric-only");
            if (metricOnly && args.has("scene"))
            {
                throw UsageError("--metric-only takes no --scene (it checks joint bounds only)");
            }
            ompl_kef::catalogue::KefSetup ks(robot);
            const auto si = ks.getSpaceInformation();
            setPathValidityChecker(args, robot, file, metricOnly, ks);
            si->setStateValidityCheckingResolution(resolution);
            si->setup();
            ompl_kef::planners::MetricPathRefinerOptions options;
            options.timeLimit = seconds;
            options.geodesic = geodesicOptions(args);
            ompl_kef::planners::MetricPathRefiner refiner(si, robot, options);
            const std::string problem = refiner.checkPath(file.points);
            if (!problem.empty())
            {
                throw ompl_kef::util::Exception(file.source, problem);
            }
            ompl_kef::robots::JointPath path = file.points;
            const ompl_kef::planners::MetricPathRefinerReport r = refiner.refine(path);
            if (args.has("out"))
            {
                writeOutputFile("out", args.value("out"),
                                [&](std::ostream &f) {
                                    ompl_kef::robots::writePathCsv(
                                        f, path, "kef refine: " + robot->name() + " from " + file.source);
                                });
            }
            pathRefineReport(robot->name(), r, file.points.size(), metricOnly).print(out, args.has("json"));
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
            {"time", "SECONDS", "refinement time budget (at most 1000000)", false, "1", timeSeconds()},
            {"resolution", "F",
             "state validity checking resolution: motions are checked every F of the joint-space extent", false,
             "0.002", resolutionFraction()},
            {"segments", "N", "discrete geodesic: segments of the subdivided path before optimising", false, "32",
             integerIn(1, 100000)},
            {"subdivisions", "N", "discrete geodesic: times every segment is halved after converging", false, "1",
             integerIn(0, 10)},
            {"random-pairs", "N", "instead of --path: N random start-goal pairs, straight line vs discrete geodesic",
             false, "", integerIn(1, 100000)},
            {"margin", "RAD", "--random-pairs: distance of the pairs from every joint limit", false, "0.2"},
            {"pairs-out", "FILE", "--random-pairs: write the pairs and both lengths as CSV"},
            {"seed", "N", "random seed (shortcuts; the pairs of --random-pairs)", false, "1",
             integerIn(0, 4294967295u)},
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
