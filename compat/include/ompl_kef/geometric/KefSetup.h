/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release (ompl_kef 0.2): include <ompl_kef/catalogue/KefSetup.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_KEFSETUP_H
#define OMPL_KEF_COMPAT_GEOMETRIC_KEFSETUP_H

#include <ompl_kef/catalogue/KefSetup.h>

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::catalogue::KefSetup;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
