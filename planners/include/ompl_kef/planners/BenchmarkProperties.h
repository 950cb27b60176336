/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_BENCHMARK_PROPERTIES_H
#define OMPL_KEF_PLANNERS_BENCHMARK_PROPERTIES_H

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Makes \p benchmark log, after every run, the solution's "metric length REAL" (the kinetic-energy
            path length, by the foundation's quadrature at its default tolerance) and "joint length REAL" (the
            Euclidean joint-space length), whatever objective the run optimised. Replaces any post-run event. */
        void addMetricLengthProperties(ompl::tools::Benchmark &benchmark, robots::RobotModelConstPtr robot);

        /** \brief Adds to \p run the "metric length REAL" and "joint length REAL" of \p planner's solution (as
            addMetricLengthProperties() does), nothing without a solution; for post-run events of one's own. */
        void recordMetricLengthProperties(const ompl::base::PlannerPtr &planner,
                                          ompl::tools::Benchmark::RunProperties &run, const robots::RobotModel &robot);
    }  // namespace planners
}  // namespace ompl_kef

#endif
