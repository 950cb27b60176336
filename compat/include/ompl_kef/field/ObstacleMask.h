/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/base/ObstacleMask.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_OBSTACLEMASK_H
#define OMPL_KEF_COMPAT_FIELD_OBSTACLEMASK_H

#include <ompl_kef/base/ObstacleMask.h>
#include <ompl_kef/field/Grid.h>  // as in 0.1

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::base::ObstacleMask;
    }  // namespace field
}  // namespace ompl_kef

#endif
