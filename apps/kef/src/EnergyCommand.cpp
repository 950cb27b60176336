/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/io/PathCsv.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <iomanip>
#include <ostream>

#include "Command.h"
#include "Json.h"
#include "RobotOptions.h"

namespace kef
{
    Command makeEnergyCommand()
    {
        Command c;
        c.name = "energy";
        c.summary =
            "Score a joint-space path: its metric length on the kinetic-energy manifold (the integral of "
            "sqrt(dq^T M(q) dq), Eq. (1) of the KEF paper) and its Euclidean joint-space length.";
        c.options = robotOptionSpecs();
        c.options.insert(
            c.options.end(),
            {
                {"path", "FILE", "CSV path, one configuration per line (# comments, blank lines allowed)", true},
                {"json", "", "print one JSON object {robot, points, metric_length, euclidean_length}"},
            });
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = loadRobotFromArgs(args);
            const ompl_kef::io::PathFile path = ompl_kef::io::readPathCsv(args.value("path"), robot->dimension());
            ompl_kef::io::checkPathForRobot(path, *robot);
            auto data = robot->createData();
            const double metric = ompl_kef::robots::pathMetricLength(*robot, *data, path.points);
            const double euclidean = ompl_kef::robots::pathEuclideanLength(path.points);
            if (args.has("json"))
            {
                JsonObject json;
                json.add("robot", robot->name())
                    .add("points", static_cast<unsigned long>(path.points.size()))
                    .add("metric_length", metric)
                    .add("euclidean_length", euclidean);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setw(18) << "robot" << robot->name() << "\n"
                    << std::setw(18) << "path" << path.source << "\n"
                    << std::setw(18) << "points" << path.points.size() << "\n"
                    << std::setw(18) << "metric length" << std::setprecision(10) << metric << "\n"
                    << std::setw(18) << "euclidean length" << euclidean << "\n";
            }
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
