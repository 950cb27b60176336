/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/neural/NeuralModelFile.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALMODELFILE_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALMODELFILE_H

#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/field/neural/NeuralEnergyField.h>  // as in 0.1

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::catalogue::loadNeuralModel;
        using ompl_kef::neural::fnv1a64;
        using ompl_kef::neural::NEURAL_MODEL_FORMAT_VERSION;
        using ompl_kef::neural::NeuralModel;
        using ompl_kef::catalogue::resolveNeuralModelPath;
        using ompl_kef::neural::saveNeuralModel;
    }  // namespace field
}  // namespace ompl_kef

#endif
