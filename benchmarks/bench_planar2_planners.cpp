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

    /** The benchmark's command line (see the file comment). */
    struct BenchOptions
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
    };

    /** Reads the option argv[i] that takes a value, and its value (i moves to it); false when argv[i] is not such
        an option or its value is missing. A bad number ends the program (kef_bench::numberArgument()). */
    bool readValueOption(int argc, char **argv, int &i, BenchOptions &o)
    {
        const std::string a = argv[i];
        if (i + 1 >= argc)
        {
            return false;
        }
        if (a == "--planners")
        {
            o.planners = argv[++i];
        }
        else if (a == "--heuristics")
        {
            o.heuristics = argv[++i];
        }
        else if (a == "--times")
        {
            o.times = argv[++i];
        }
        else if (a == "--seeds")
        {
            o.seeds = static_cast<int>(kef_bench::numberArgument(argv[++i], "--seeds", 1, 100000, true));
        }
        else if (a == "--reference")
        {
            o.reference = kef_bench::numberArgument(argv[++i], "--reference", 0.0, 1e6);
        }
        else if (a == "--scale")
        {
            o.scale = kef_bench::numberArgument(argv[++i], "--scale", 1e-6, 1.0);
        }
        else if (a == "--param")
        {
            const std::string p = argv[++i];
            const auto eq = p.find('=');
            o.params.emplace_back(p.substr(0, eq), eq == std::string::npos ? "" : p.substr(eq + 1));
        }
        else if (a == "--grid")
        {
            o.grid = static_cast<unsigned int>(kef_bench::numberArgument(argv[++i], "--grid", 3, 4001, true));
        }
        else if (a == "--guide")
        {
            o.guideFraction = kef_bench::numberArgument(argv[++i], "--guide", 0.0, 1.0);
        }
        else if (a == "--tube")
        {
            o.guideRadius = kef_bench::numberArgument(argv[++i], "--tube", 1e-6, 1e6);
        }
        else
        {
            return false;
        }
        return true;
    }

    /** Reads the flag \p a; false when it is none. */
    bool readFlag(const std::string &a, BenchOptions &o)
    {
        if (a == "--goal-field-only")
        {
            o.seedStart = false;
        }
        else if (a == "--cpu")
        {
            o.cpuTime = true;
        }
        else if (a == "--discs")
        {
            o.discs = true;
        }
        else
        {
            return false;
        }
        return true;
    }

    /** Reads the command line into \p o; on an unknown argument prints the usage and returns false. */
    bool parseArguments(int argc, char **argv, BenchOptions &o)
    {
        for (int i = 1; i < argc; ++i)
        {
            if (!readValueOption(argc, argv, i, o) && !readFlag(argv[i], o))
            {
                std::fprintf(stderr,
                             "usage: %s [--planners A,B] [--heuristics H,..] [--times T,..] [--seeds N] "
                             "[--discs] [--reference G] [--scale S] [--goal-field-only] [--param NAME=VALUE] [--cpu] "
                             "[--grid N] [--guide FRACTION] [--tube CELLS]\n",
                             argv[0]);
                return false;
            }
        }
        return true;
    }

    /** Prints the row of \p planner with \p heuristic and the time budget \p t (seconds): median metric length
        and first-solution length over the seeds, and the gap to \p reference. \return false when the planner
        refuses the combination or a parameter, reported in the row instead (its other budgets are skipped). */
    bool printRow(const BenchOptions &o, const std::string &planner, const std::string &heuristic, const std::string &t,
                  const ompl_kef::base::FieldHeuristicPtr &field, double reference)
    {
        const double seconds = kef_bench::numberArgument(t.c_str(), "--times entry", 1e-3, 1e6);
        std::vector<double> lengths, firsts;
        int valid = 0;
        bool unavailable = false;
        std::string refused;
        for (int seed = 1; seed <= o.seeds; ++seed)
        {
            const kef_bench::RunResult r = kef_bench::runPlanar2(
                planner, heuristic, seconds, static_cast<unsigned>(seed), o.discs, field, o.params, o.cpuTime);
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
            return false;
        }
        if (unavailable)
        {
            std::printf("%-16s %-11s %7s unknown planner parameter\n", planner.c_str(), heuristic.c_str(), t.c_str());
            return false;
        }
        const double m = median(lengths);
        std::printf("%-16s %-11s %7s %12.5f %9.3f %12.5f %4d/%d\n", planner.c_str(), heuristic.c_str(), t.c_str(), m,
                    100.0 * (m / reference - 1.0), median(firsts), valid, o.seeds);
        std::fflush(stdout);
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    BenchOptions o;
    if (!parseArguments(argc, argv, o))
    {
        return 2;
    }
    // LOG_NONE: OMPL reports every reseeding after the first run as an error; the reseeding still works.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    double reference = o.reference;
    if (reference == 0.0)
    {
        // No obstacles: the fast-marching issue's reference. Discs: the obstacle-aware geodesic from a fine
        // (801 x 801) fast-marching field of the same obstacle mask, U(start).
        reference = o.discs ? kef_bench::planar2Reference(true, 801) : kef_bench::GEODESIC_LENGTH;
    }
    ompl_kef::base::FieldHeuristicPtr field;
    if (o.heuristics.find("field") != std::string::npos)
    {
        field = kef_bench::planar2Field(o.discs, o.scale, o.seedStart, o.grid, o.guideFraction, o.guideRadius);
    }
    std::printf("# planar2 (-0.5,-0.8) -> (2.5,2.0)%s, %d seeds, reference %.6g\n", o.discs ? " with two discs" : "",
                o.seeds, reference);
    std::printf("%-16s %-11s %7s %12s %9s %12s %7s\n", "planner", "heuristic", "time_s", "median_len", "gap_%",
                "median_first", "valid");
    for (const std::string &heuristic : split(o.heuristics))
    {
        for (const std::string &planner : split(o.planners))
        {
            for (const std::string &t : split(o.times))
            {
                if (!printRow(o, planner, heuristic, t, field, reference))
                {
                    break;
                }
            }
        }
    }
    return 0;
}
