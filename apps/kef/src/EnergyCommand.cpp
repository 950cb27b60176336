/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PathCsv.h>

#include <ostream>

#include "Command.h"
#include "Report.h"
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
            const ompl_kef::robots::PathFile path =
                ompl_kef::robots::readPathCsv(args.value("path"), robot->dimension());
            ompl_kef::robots::checkPathForRobot(path, *robot);
            auto data = robot->createData();
            const double metric = ompl_kef::robots::pathMetricLength(*robot, *data, path.points);
            const double euclidean = ompl_kef::robots::pathEuclideanLength(path.points);
            Report report(18);
            report.add("robot", robot->name(), "robot", robot->name())
                .row("path", path.source)
                .add("points", static_cast<unsigned long>(path.points.size()), "points",
                     std::to_string(path.points.size()))
                .add("metric_length", metric, "metric length", numberText(metric, 10))
                .add("euclidean_length", euclidean, "euclidean length", numberText(euclidean, 10));
            report.print(out, args.has("json"));
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
