/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the path CSV parser (robots::parsePathCsv), then the metric length of what it accepts on planar2.
// Bad input must end in ompl_kef::util::Exception; anything else (another exception, a crash, a sanitizer report) is a
// finding.

#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const auto robot = ompl_kef::catalogue::paper2LinkArm();
    static const auto robotData = robot->createData();
    std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
    try
    {
        const ompl_kef::robots::PathFile path = ompl_kef::robots::parsePathCsv(in, "fuzz.csv");
        if (path.points.size() != path.lines.size())
        {
            std::abort();  // every point must know its line
        }
        ompl_kef::robots::checkPathForRobot(path, *robot);
        const double length = ompl_kef::robots::pathMetricLength(*robot, *robotData, path.points);
        if (!(length >= 0.0) || !std::isfinite(length))
        {
            std::abort();  // a checked path has finite, in-bounds points: its length is finite and non-negative
        }
    }
    catch (const ompl_kef::util::Exception &)
    {
    }
    return 0;
}
