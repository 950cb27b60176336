/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_BENCHMARK_LOG_H
#define OMPL_KEF_CATALOGUE_BENCHMARK_LOG_H

#include <ompl_kef/catalogue/SuiteRunner.h>

#include <string>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief Writes \p result as an OMPL benchmark log (the format ompl_benchmark_statistics reads).
            \throws ompl_kef::util::Exception when \p filename cannot be written. */
        void writeBenchmarkLog(const BenchmarkSuiteResult &result, const std::string &filename);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
