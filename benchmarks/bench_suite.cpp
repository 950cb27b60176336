/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// One benchmark suite (planner/BenchmarkSuites.h, the problems `kef bench` runs) with ompl::tools::Benchmark, written
// as an OMPL log for ompl_benchmark_statistics / Planner Arena. Run by hand:
//   build/bin/bench_suite SUITE [RUNS] [SECONDS] [LOG]      e.g. build/bin/bench_suite planar2_narrow 5 1

#include <ompl/util/Console.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "BenchArguments.h"

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 5)
    {
        std::fprintf(stderr, "usage: %s SUITE [RUNS] [SECONDS] [LOG]\n", argv[0]);
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        const auto suite = ompl_kef::catalogue::benchmarkSuite(argv[1]);
        ompl_kef::catalogue::BenchmarkSuiteOptions options;
        options.runs =
            argc > 2 ? static_cast<unsigned int>(kef_bench::numberArgument(argv[2], "RUNS", 1, 100000, true)) : 1;
        options.time = argc > 3 ? kef_bench::numberArgument(argv[3], "SECONDS", 1e-3, 1e6) : 1.0;
        options.progress = [](const std::string &line) { std::fprintf(stderr, "%s\n", line.c_str()); };
        const std::string log = argc > 4 ? argv[4] : suite.name + ".log";
        ompl_kef::catalogue::writeBenchmarkLog(ompl_kef::catalogue::runBenchmarkSuite(suite, options), log);
        std::printf("wrote %s (ompl_benchmark_statistics %s -d %s.db)\n", log.c_str(), log.c_str(), suite.name.c_str());
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 2;
    }
    return 0;
}
