/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_SRC_SUITE_FIELD_MODEL_H
#define OMPL_KEF_CATALOGUE_SRC_SUITE_FIELD_MODEL_H

// Which field a suite run uses, shared by the configuration list (SuiteConfigurations.cpp) and the runner.
#include <ompl_kef/catalogue/BenchmarkSuites.h>

#include <string>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            /** Whether \p suite's field is a neural model: one is given, or the robot has more than 3 joints. */
            bool usesNeuralField(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options);

            /** The neural model file of \p suite's field heuristic, empty when there is none. */
            std::string neuralModelPath(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options);
        }  // namespace suite_detail
    }      // namespace catalogue
}  // namespace ompl_kef

#endif
