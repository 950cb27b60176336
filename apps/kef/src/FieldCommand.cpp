/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/FieldCsv.h>
#include <ompl_kef/field/Geodesic.h>
#include <ompl_kef/field/ObstacleMask.h>
#include <ompl_kef/io/PathCsv.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <fstream>
#include <functional>
#include <iomanip>
#include <ostream>

#include "Command.h"
#include "Json.h"
#include "OutputFile.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    namespace
    {
        /** --grid N (every axis) or N1,N2[,N3]: integers in 2..10^8, digits only (no sign, space or empty entry). */
        std::vector<unsigned int> parseGrid(const std::string &text, unsigned int dimension)
        {
            std::vector<unsigned int> counts;
            for (const std::string &item : splitCommaList(text, "--grid", "node counts separated by commas"))
            {
                const bool digits =
                    std::all_of(item.begin(), item.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
                unsigned long n = 0;
                const auto r = std::from_chars(item.data(), item.data() + item.size(), n);
                if (!digits || r.ec != std::errc() || r.ptr != item.data() + item.size() || n < 2 || n > 100000000ul)
                {
                    throw UsageError("--grid: '" + item + "' is not a node count; expected an integer in 2..100000000");
                }
                counts.push_back(static_cast<unsigned int>(n));
            }
            if (counts.size() == 1)
            {
                counts.assign(dimension, counts[0]);
            }
            if (counts.size() != dimension)
            {
                throw UsageError("--grid: '" + text + "' has " + std::to_string(counts.size()) +
                                 " node counts; expected 1 or " + std::to_string(dimension) + " (the robot's joints)");
            }
            return counts;
        }

        std::string vectorText(const Eigen::VectorXd &q)
        {
            std::string s;
            for (Eigen::Index i = 0; i < q.size(); ++i)
            {
                s += (i ? "," : "") + ompl_kef::io::formatDouble(q[i]);
            }
            return s;
        }

        /** The robot's joint vector option, checked against its dimension and joint box. */
        Eigen::VectorXd jointVector(const ParsedArgs &args, const std::string &name,
                                    const ompl_kef::robots::RobotModel &robot)
        {
            const Eigen::VectorXd q = args.vector(name);
            if (q.size() != static_cast<Eigen::Index>(robot.dimension()))
            {
                throw UsageError("--" + name + ": " + std::to_string(q.size()) + " values; expected " +
                                 std::to_string(robot.dimension()) + " (the joints of robot '" + robot.name() + "')");
            }
            if (!robot.isWithinBounds(q))
            {
                throw UsageError("--" + name + ": (" + vectorText(q) + ") is outside the joint box of robot '" +
                                 robot.name() + "'");
            }
            return q;
        }
    }  // namespace

    Command makeFieldCommand()
    {
        Command c;
        c.name = "field";
        c.summary =
            "Solve the kinetic energy field U (||grad U||_{M^-1} = 1, U(source) = 0; Sec. III-A of the KEF paper) by "
            "Riemannian fast marching on a grid over the joint box; query U and backtrack geodesics.";
        c.options = robotOptionSpecs();
        c.options.insert(
            c.options.end(),
            {
                {"source", "Q", "the field's seed q_s, comma-separated joint values (any point of the box)", true},
                {"grid", "N|N1,N2", "nodes per axis (both ends included; continuous joints wrap)", false, "201"},
                {"order", "1|2", "finite differences: 1 first order, 2 second order", false, "2"},
                {"factor", "none|near|full", "source factorisation: none, near the source (radius 1), whole grid",
                 false, "full"},
                {"scene", "FILE",
                 "YAML scene: nodes where the robot collides with its obstacles or itself (the planner's own "
                 "validity check) become forbidden"},
                {"query", "FILE", "CSV of configurations at which to report U"},
                {"geodesic", "Q", "backtrack the geodesic from this goal to the source"},
                {"out", "FILE", "write the field: CSV q...,U,v...,forbidden per node, v = M^-1 grad U"},
                {"path-out", "FILE", "write the geodesic as a path CSV (goal first, source last)"},
                {"json", "", "print one JSON object {grid, nodes, solve_time_s, queries, geodesic, ...}"},
            });
        // The collision set-up options go with --scene, right after it.
        auto at =
            std::find_if(c.options.begin(), c.options.end(), [](const OptionSpec &s) { return s.name == "scene"; });
        for (OptionSpec s : collisionOptionSpecs())
        {
            s.help += "; with --scene";
            at = c.options.insert(at + 1, s);
        }
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            using namespace ompl_kef;
            if (args.has("path-out") && !args.has("geodesic"))
            {
                throw UsageError("--path-out needs --geodesic");  // before the solve and before --out is written
            }
            if (args.has("path-out") && args.has("out") && args.value("path-out") == args.value("out"))
            {
                // The path was written over the field.
                throw UsageError("--path-out '" + args.value("path-out") + "': the file of --out; expected another");
            }
            const auto robot = loadRobotFromArgs(args);
            const unsigned int dim = robot->dimension();
            if (dim != 2 && dim != 3)
            {
                throw UsageError("robot '" + robot->name() + "' has " + std::to_string(dim) +
                                 " planned joints; kef field solves 2 or 3 (choose them with --joints or --lock)");
            }
            const Eigen::VectorXd source = jointVector(args, "source", *robot);
            const std::vector<unsigned int> counts = parseGrid(args.value("grid"), dim);
            field::FastMarchingOptions options;
            const std::string order = args.value("order");
            if (order != "1" && order != "2")
            {
                throw UsageError("--order: '" + order + "'; expected 1 or 2");
            }
            options.order = order == "1" ? 1u : 2u;
            try
            {
                options.factorisation = field::parseFactorisation(args.value("factor"));
            }
            catch (const Exception &e)
            {
                throw UsageError(std::string("--factor: ") + e.what());
            }
            std::vector<bool> periodic(dim);
            for (unsigned int k = 0; k < dim; ++k)
            {
                periodic[k] = robot->isContinuous(k);
            }
            io::PathFile queries;
            if (args.has("query"))
            {
                queries = io::readPathCsv(args.value("query"), dim);
                for (std::size_t i = 0; i < queries.points.size(); ++i)
                {
                    if (!robot->isWithinBounds(queries.points[i]))
                    {
                        throw UsageError("--query: '" + queries.source + "' line " + std::to_string(queries.lines[i]) +
                                         ": (" + vectorText(queries.points[i]) +
                                         ") is outside the joint box of robot '" + robot->name() +
                                         "'; expected configurations the field covers");
                    }
                }
            }

            const field::Grid grid(robot->lowerBounds(), robot->upperBounds(), counts, periodic);
            field::FastMarching fm(*robot, grid, options);  // refuses a grid that does not fit in memory

            std::optional<Eigen::VectorXd> goal;
            if (args.has("geodesic"))
            {
                goal = jointVector(args, "geodesic", *robot);
            }
            std::size_t forbiddenNodes = 0;
            if (!args.has("scene"))
            {
                refuseCollisionOptions(args, "the field avoids collisions only with --scene");
            }
            else
            {
                // The same collision model as kef plan's validity checker: robot geometry, allowed collisions, scene.
                const auto collision = loadCollisionFromArgs(args, robot);
                requireValid(*collision, source, "--source");
                if (goal)
                {
                    requireValid(*collision, *goal, "--geodesic");
                }
                std::vector<std::uint8_t> mask = field::ObstacleMask::compute(grid, validityPredicate(collision), 2);
                for (auto m : mask)
                {
                    forbiddenNodes += m;
                }
                fm.setObstacleMask(std::move(mask));
            }
            fm.addSeed(source);
            const auto start = std::chrono::steady_clock::now();
            const field::GridFieldPtr f = fm.solve();
            const double solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

            std::vector<JsonObject> queryJson;
            for (const Eigen::VectorXd &q : queries.points)
            {
                JsonObject item;
                item.add("q", q).add("U", f->value(q));
                queryJson.push_back(item);
            }

            auto data = robot->createData();
            field::GeodesicResult geodesic;
            double metricLength = 0.0, straightLength = 0.0;
            if (goal)
            {
                field::GeodesicOptions gopts;
                gopts.stopRadius = field::Geodesic::gridStopRadius(*f);
                geodesic = field::Geodesic(*f, *robot).backtrack(*goal, gopts);
                if (!geodesic.reachedSeed)
                {
                    throw Exception("--geodesic (" + vectorText(*goal) + ")",
                                    "backtracking stalled before reaching the source (" +
                                        std::to_string(geodesic.acceptedSteps) +
                                        " steps); expected a goal the "
                                        "field's flow connects to it");
                }
                metricLength = robots::pathMetricLength(*robot, *data, geodesic.path);
                straightLength = robots::segmentMetricLength(*robot, *data, *goal, source);
            }
            const std::string header = "robot " + robot->name() + "\norder " + std::to_string(options.order) +
                                       "\nfactorisation " + field::toString(options.factorisation) +
                                       (args.has("scene") ? "\nscene " + args.value("scene") : std::string());
            if (args.has("out"))
            {
                field::writeFieldCsv(args.value("out"), *f, *robot, header);
            }
            if (args.has("path-out"))
            {
                writeOutputFile("path-out", args.value("path-out"),
                                [&](std::ostream &file)
                                {
                                    io::writePathCsv(file, geodesic.path,
                                                     "kef field geodesic, robot " + robot->name() + ", goal " +
                                                         vectorText(*goal) + " -> source " + vectorText(source));
                                });
            }

            const auto &stats = f->statistics();
            std::vector<double> gridCounts(counts.begin(), counts.end());
            if (args.has("json"))
            {
                JsonObject json;
                json.add("robot", robot->name())
                    .add("source", source)
                    .add("grid", gridCounts)
                    .add("nodes", static_cast<unsigned long>(grid.size()))
                    .add("order", options.order)
                    .add("factorisation", field::toString(options.factorisation))
                    .add("solve_time_s", solveSeconds)
                    .add("stencil_time_s", stats.stencilSeconds)
                    .add("march_time_s", stats.marchSeconds)
                    .add("nodes_per_s", static_cast<double>(grid.size()) / solveSeconds)
                    .add("bytes_per_node", static_cast<unsigned long>(stats.bytesPerNode))
                    .add("forbidden_nodes", static_cast<unsigned long>(forbiddenNodes))
                    .add("accepted_nodes", static_cast<unsigned long>(stats.acceptedNodes))
                    .add("queries", queryJson);
                if (goal)
                {
                    JsonObject g;
                    g.add("goal", *goal)
                        .add("U", geodesic.goalValue)
                        .add("metric_length", metricLength)
                        .add("straight_metric_length", straightLength)
                        .add("points", static_cast<unsigned long>(geodesic.path.size()));
                    json.add("geodesic", g);
                }
                out << json.str() << "\n";
                return EXIT_OK;
            }
            out << std::left << std::setprecision(10);
            out << std::setw(24) << "robot" << robot->name() << "\n"
                << std::setw(24) << "source" << vectorText(source) << "\n"
                << std::setw(24) << "grid" << args.value("grid") << " (" << grid.size() << " nodes)\n"
                << std::setw(24) << "scheme"
                << "order " << options.order << ", factorisation " << field::toString(options.factorisation) << "\n"
                << std::setw(24) << "solve time (s)" << solveSeconds << " (stencils " << stats.stencilSeconds
                << ", marching " << stats.marchSeconds << ")\n"
                << std::setw(24) << "forbidden nodes" << forbiddenNodes << "\n";
            for (const Eigen::VectorXd &q : queries.points)
            {
                out << std::setw(24) << ("U(" + vectorText(q) + ")") << f->value(q) << "\n";
            }
            if (goal)
            {
                out << std::setw(24) << "geodesic goal" << vectorText(*goal) << "\n"
                    << std::setw(24) << "U(goal)" << geodesic.goalValue << "\n"
                    << std::setw(24) << "geodesic metric length" << metricLength << " (" << geodesic.path.size()
                    << " points)\n"
                    << std::setw(24) << "straight metric length" << straightLength << "\n";
            }
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
