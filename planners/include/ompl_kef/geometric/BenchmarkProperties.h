/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_GEOMETRIC_BENCHMARK_PROPERTIES_H
#define OMPL_KEF_GEOMETRIC_BENCHMARK_PROPERTIES_H

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace geometric
    {
        /** \brief Makes \p benchmark log, after every run, the solution's "metric length REAL" (the kinetic-energy
            path length, by the foundation's quadrature at its default tolerance) and "joint length REAL" (the
            Euclidean joint-space length), whatever objective the run optimised. Replaces any post-run event. */
        void addMetricLengthProperties(ompl::tools::Benchmark &benchmark, robots::RobotModelConstPtr robot);
    }  // namespace geometric
}  // namespace ompl_kef

#endif
