/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/neural/NeuralEnergyField.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALENERGYFIELD_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALENERGYFIELD_H

#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/field/KineticEnergyField.h>  // as in 0.1
#include <ompl_kef/field/neural/EikonalNetwork.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1
#include <ompl_kef/util/PerThread.h>  // as in 0.1

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::neural::NeuralEnergyField;
        using ompl_kef::neural::softplus;
        using ompl_kef::neural::softplusDerivative;
    }  // namespace field
}  // namespace ompl_kef

#endif
