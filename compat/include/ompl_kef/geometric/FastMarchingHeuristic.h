/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/planners/FastMarchingHeuristic.h> instead.
 */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_FASTMARCHINGHEURISTIC_H
#define OMPL_KEF_COMPAT_GEOMETRIC_FASTMARCHINGHEURISTIC_H

#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/base/FieldHeuristic.h>  // as in 0.1
#include <ompl_kef/field/Grid.h>  // as in 0.1
#include <ompl_kef/field/ObstacleMask.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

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
