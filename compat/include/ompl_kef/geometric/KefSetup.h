/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/catalogue/KefSetup.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_KEFSETUP_H
#define OMPL_KEF_COMPAT_GEOMETRIC_KEFSETUP_H

#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/base/FieldHeuristic.h>  // as in 0.1
#include <ompl_kef/base/KineticEnergyObjective.h>  // as in 0.1
#include <ompl_kef/base/RiemannianStateSpace.h>  // as in 0.1
#include <ompl_kef/geometric/PlannerFactory.h>  // as in 0.1
#include <ompl_kef/robots/MetricLength.h>  // as in 0.1

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::catalogue::KefSetup;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
