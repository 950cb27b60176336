/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release (ompl_kef 0.2): include <ompl_kef/planners/BenchmarkProperties.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_BENCHMARKPROPERTIES_H
#define OMPL_KEF_COMPAT_GEOMETRIC_BENCHMARKPROPERTIES_H

#include <ompl_kef/planners/BenchmarkProperties.h>

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::planners::addMetricLengthProperties;
        using ompl_kef::planners::recordMetricLengthProperties;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
