/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_BENCHMARK_LOG_H
#define OMPL_KEF_CATALOGUE_BENCHMARK_LOG_H

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/catalogue/SuiteRunner.h>

#include <istream>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief Writes the merged experiment of \p result (all queries in one) as an OMPL benchmark log (the
            format ompl_benchmark_statistics reads).
            \throws ompl_kef::util::Exception when \p filename cannot be written. */
        void writeBenchmarkLog(const BenchmarkSuiteResult &result, const std::string &filename);

        /** \brief Writes \p experiment as an OMPL benchmark log, as ompl::tools::Benchmark::saveResultsToStream()
            does; ompl_benchmark_statistics reads one experiment per log file, so a suite writes one file per query
            experiment (BenchmarkSuiteResult::queryExperiments).
            \throws ompl_kef::util::Exception when \p filename cannot be written or \p experiment has no planner. */
        void writeExperimentLog(const ompl::tools::Benchmark::CompleteExperiment &experiment,
                                const std::string &filename);

        /** \brief Reads the one experiment of an OMPL 1.5 benchmark log (as writeExperimentLog() and
            ompl::tools::Benchmark write it) from \p in; \p source names it in errors.
            \throws ompl_kef::util::Exception naming \p source, the line and what was expected on a malformed log. */
        ompl::tools::Benchmark::CompleteExperiment readExperimentLog(std::istream &in, const std::string &source);

        /** \brief readExperimentLog() of the file \p filename.
            \throws ompl_kef::util::Exception when it cannot be read or is malformed. */
        ompl::tools::Benchmark::CompleteExperiment readExperimentLog(const std::string &filename);

        /** \brief Merges experiments of shards of one suite run (`kef bench SUITE --shard I/N`) into the experiments
            of one unsharded run: one per name, in query order ("SUITE/query_K"), each planner's runs sorted by
            their "run INTEGER", run counts and durations added. \p sources names each experiment in errors.
            \throws ompl_kef::util::Exception when the experiments are of different suites, seeds, time limits,
            experiment properties (but "query INTEGER") or planners, when a run of a planner comes twice, or when a run
           has no "run INTEGER". */
        std::vector<ompl::tools::Benchmark::CompleteExperiment> mergeShardExperiments(
            const std::vector<ompl::tools::Benchmark::CompleteExperiment> &experiments,
            const std::vector<std::string> &sources);

        /** \brief What \p merged (mergeShardExperiments()' result) lacks of a whole suite run, empty when nothing:
            the experiments of queries 0 to "queries INTEGER" - 1 and, in each, every planner's runs 0 to
            "runs per query INTEGER" - 1 (the experiment properties `kef bench` logs; a property that is absent is
            not checked), e.g. "franka_free/query_0 has 1 of the 2 runs per query of geometric_KEF (run 1 missing)". */
        std::string missingShardRuns(const std::vector<ompl::tools::Benchmark::CompleteExperiment> &merged);

        /** \brief The suite of an experiment named "SUITE/query_K": SUITE, or the whole name without a '/'. */
        std::string experimentSuite(const std::string &experimentName);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
