/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Planner targets of issue 4 on planar2, start (-0.5, -0.8), goal (2.5, 2.0): median metric length over seeds
// per planner, heuristic and time budget, and its gap to the converged geodesic g = 12.8803. Run by hand:
//   build/bin/bench_planar2_planners [--planners A,B] [--heuristics admissible,field] [--times 0.1,1,5]
//                                    [--seeds 10] [--discs]
// --discs adds the two C-space discs (centres (1.0, 0.5), (-1.5, 1.5), radii 0.6, 0.5); the gap is
// then to --reference (the obstacle-aware geodesic), if given. `field` needs a fast-marching field and is
// built once per problem (goal and start seeds; --goal-field-only for the goal alone; --scale S; --grid N nodes
// per joint, default 201). --cpu: the time budget is the planning thread's CPU time (figures that do not depend
// on the machine's load). --guide F, --tube R: the share of informed samples drawn around the field's geodesic
// and the tube's radius in cells (FastMarchingHeuristicOptions; --guide 0 turns the guide off).

#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "BenchArguments.h"
#include "PlanarProblems.h"

namespace
{
    std::vector<std::string> split(const std::string &s)
    {
        std::vector<std::string> out;
        std::stringstream ss(s);
        std::string item;
        while (std::getline(ss, item, ','))
        {
            out.push_back(item);
        }
        return out;
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n == 0 ? 0.0 : (n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string planners = "BITstar,ABITstar,AITstar,RRTstar,InformedRRTstar";
    std::string heuristics = "admissible";
    std::string times = "0.1,1,5";
    int seeds = 10;
    bool discs = false;
    double reference = 0.0;
    double scale = ompl_kef::base::FieldHeuristic::DEFAULT_SCALE;
    bool seedStart = true;
    bool cpuTime = false;
    unsigned int grid = 201;
    double guideFraction = -1.0, guideRadius = -1.0;
    std::vector<std::pair<std::string, std::string>> params;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--planners" && hasValue)
        {
            planners = argv[++i];
        }
        else if (a == "--heuristics" && hasValue)
        {
            heuristics = argv[++i];
        }
        else if (a == "--times" && hasValue)
        {
            times = argv[++i];
        }
        else if (a == "--seeds" && hasValue)
        {
            seeds = static_cast<int>(kef_bench::numberArgument(argv[++i], "--seeds", 1, 100000, true));
        }
        else if (a == "--reference" && hasValue)
        {
            reference = kef_bench::numberArgument(argv[++i], "--reference", 0.0, 1e6);
        }
        else if (a == "--scale" && hasValue)
        {
            scale = kef_bench::numberArgument(argv[++i], "--scale", 1e-6, 1.0);
        }
        else if (a == "--goal-field-only")
        {
            seedStart = false;
        }
        else if (a == "--param" && hasValue)
        {
            const std::string p = argv[++i];
            const auto eq = p.find('=');
            params.emplace_back(p.substr(0, eq), eq == std::string::npos ? "" : p.substr(eq + 1));
        }
        else if (a == "--cpu")
        {
            cpuTime = true;
        }
        else if (a == "--grid" && hasValue)
        {
            grid = static_cast<unsigned int>(kef_bench::numberArgument(argv[++i], "--grid", 3, 4001, true));
        }
        else if (a == "--guide" && hasValue)
        {
            guideFraction = kef_bench::numberArgument(argv[++i], "--guide", 0.0, 1.0);
        }
        else if (a == "--tube" && hasValue)
        {
            guideRadius = kef_bench::numberArgument(argv[++i], "--tube", 1e-6, 1e6);
        }
        else if (a == "--discs")
        {
            discs = true;
        }
        else
        {
            std::fprintf(stderr,
                         "usage: %s [--planners A,B] [--heuristics H,..] [--times T,..] [--seeds N] "
                         "[--discs] [--reference G] [--scale S] [--goal-field-only] [--param NAME=VALUE] [--cpu] "
                         "[--grid N] [--guide FRACTION] [--tube CELLS]\n",
                         argv[0]);
            return 2;
        }
    }
    // LOG_NONE: OMPL reports every reseeding after the first run as an error; the reseeding still works.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    if (reference == 0.0)
    {
        // No obstacles: the fast-marching issue's reference. Discs: the obstacle-aware geodesic from a fine
        // (801 x 801) fast-marching field of the same obstacle mask, U(start).
        reference = discs ? kef_bench::planar2Reference(true, 801) : kef_bench::GEODESIC_LENGTH;
    }
    ompl_kef::base::FieldHeuristicPtr field;
    if (heuristics.find("field") != std::string::npos)
    {
        field = kef_bench::planar2Field(discs, scale, seedStart, grid, guideFraction, guideRadius);
    }
    std::printf("# planar2 (-0.5,-0.8) -> (2.5,2.0)%s, %d seeds, reference %.6g\n", discs ? " with two discs" : "",
                seeds, reference);
    std::printf("%-16s %-11s %7s %12s %9s %12s %7s\n", "planner", "heuristic", "time_s", "median_len", "gap_%",
                "median_first", "valid");
    for (const std::string &heuristic : split(heuristics))
    {
        for (const std::string &planner : split(planners))
        {
            for (const std::string &t : split(times))
            {
                const double seconds = kef_bench::numberArgument(t.c_str(), "--times entry", 1e-3, 1e6);
                std::vector<double> lengths, firsts;
                int valid = 0;
                bool unavailable = false;
                std::string refused;
                for (int seed = 1; seed <= seeds; ++seed)
                {
                    const kef_bench::RunResult r = kef_bench::runPlanar2(
                        planner, heuristic, seconds, static_cast<unsigned>(seed), discs, field, params, cpuTime);
                    if (r.unavailable)
                    {
                        unavailable = true;
                        break;
                    }
                    if (!r.refused.empty())
                    {
                        refused = r.refused;
                        break;
                    }
                    lengths.push_back(r.metricLength);
                    firsts.push_back(r.firstLength);
                    valid += r.valid ? 1 : 0;
                }
                if (!refused.empty())
                {
                    std::printf("%-16s %-11s %7s refused: %s\n", planner.c_str(), heuristic.c_str(), t.c_str(),
                                refused.c_str());
                    break;
                }
                if (unavailable)
                {
                    std::printf("%-16s %-11s %7s unknown planner parameter\n", planner.c_str(), heuristic.c_str(),
                                t.c_str());
                    break;
                }
                const double m = median(lengths);
                std::printf("%-16s %-11s %7s %12.5f %9.3f %12.5f %4d/%d\n", planner.c_str(), heuristic.c_str(),
                            t.c_str(), m, 100.0 * (m / reference - 1.0), median(firsts), valid, seeds);
                std::fflush(stdout);
            }
        }
    }
    return 0;
}
