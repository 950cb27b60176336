/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/planners/MetricPathRefiner.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_METRICPATHREFINER_H
#define OMPL_KEF_COMPAT_GEOMETRIC_METRICPATHREFINER_H

#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::planners::MetricPathRefiner;
        using ompl_kef::planners::MetricPathRefinerOptions;
        using ompl_kef::planners::MetricPathRefinerReport;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
