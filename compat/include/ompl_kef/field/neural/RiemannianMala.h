/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release (ompl_kef 0.2): include <ompl_kef/neural/RiemannianMala.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_RIEMANNIANMALA_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_RIEMANNIANMALA_H

#include <ompl_kef/neural/RiemannianMala.h>

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::neural::RiemannianMala;
    }  // namespace field
}  // namespace ompl_kef

#endif
