/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/planners/KEF.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_KEF_H
#define OMPL_KEF_COMPAT_GEOMETRIC_KEF_H

#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/field/Geodesic.h>  // as in 0.1
#include <ompl_kef/field/GridField.h>  // as in 0.1
#include <ompl_kef/field/KineticEnergyField.h>  // as in 0.1

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::planners::KEF;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
