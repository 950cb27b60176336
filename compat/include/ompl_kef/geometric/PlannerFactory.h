/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/catalogue/PlannerFactory.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_PLANNERFACTORY_H
#define OMPL_KEF_COMPAT_GEOMETRIC_PLANNERFACTORY_H

#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/planners/FieldHeuristicPlanners.h>
#include <ompl_kef/base/FieldHeuristic.h>  // as in 0.1
#include <ompl_kef/base/KineticEnergyObjective.h>  // as in 0.1

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::catalogue::acceptsFieldHeuristic;
        using ompl_kef::catalogue::allocateObjective;
        using ompl_kef::catalogue::allocatePlanner;
        using ompl_kef::catalogue::joinedNames;
        using ompl_kef::catalogue::objectiveNames;
        using ompl_kef::catalogue::plannerNames;
        using ompl_kef::planners::configureForFieldHeuristic;
        using ompl_kef::planners::FIELD_HEURISTIC_SAMPLES_PER_BATCH;
        using ompl_kef::planners::hasFieldHeuristic;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
