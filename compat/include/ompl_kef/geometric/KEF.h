/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release (ompl_kef 0.2): include <ompl_kef/planners/KEF.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_KEF_H
#define OMPL_KEF_COMPAT_GEOMETRIC_KEF_H

#include <ompl_kef/planners/KEF.h>

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::planners::KEF;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
