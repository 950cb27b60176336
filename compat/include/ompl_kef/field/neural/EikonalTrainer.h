/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/neural/EikonalTrainer.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_EIKONALTRAINER_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_EIKONALTRAINER_H

#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/field/neural/NeuralEnergyField.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::neural::ANCHOR_SEED_SALT;
        using ompl_kef::neural::anchorGradientLoss;
        using ompl_kef::neural::anchorLoss;
        using ompl_kef::neural::DistanceAnchors;
        using ompl_kef::neural::eikonalLoss;
        using ompl_kef::neural::eikonalResiduals;
        using ompl_kef::neural::geodesicAnchors;
        using ompl_kef::neural::meanMassMatrix;
        using ompl_kef::neural::PairDistance;
        using ompl_kef::neural::parsePairDistance;
        using ompl_kef::neural::trainEikonalField;
        using ompl_kef::neural::TrainingOptions;
        using ompl_kef::neural::TrainingProgress;
        using ompl_kef::neural::typicalMetricSpeed;
    }  // namespace field
}  // namespace ompl_kef

#endif
