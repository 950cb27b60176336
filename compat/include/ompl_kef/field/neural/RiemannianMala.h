/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/neural/RiemannianMala.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_RIEMANNIANMALA_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_RIEMANNIANMALA_H

#include <ompl_kef/neural/RiemannianMala.h>
#include <ompl_kef/field/neural/NeuralRandom.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::neural::RiemannianMala;
    }  // namespace field
}  // namespace ompl_kef

#endif
