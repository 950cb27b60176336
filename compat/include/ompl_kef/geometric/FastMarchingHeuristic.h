/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release (ompl_kef 0.2): include <ompl_kef/planners/FastMarchingHeuristic.h> instead.
 */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_FASTMARCHINGHEURISTIC_H
#define OMPL_KEF_COMPAT_GEOMETRIC_FASTMARCHINGHEURISTIC_H

#include <ompl_kef/planners/FastMarchingHeuristic.h>

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::planners::buildFastMarchingHeuristic;
        using ompl_kef::planners::FastMarchingHeuristicOptions;
        using ompl_kef::planners::jointGrid;
        using ompl_kef::planners::validityMask;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
