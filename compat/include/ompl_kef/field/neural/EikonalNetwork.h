/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/neural/EikonalNetwork.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_EIKONALNETWORK_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_EIKONALNETWORK_H

#include <ompl_kef/neural/EikonalNetwork.h>

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::neural::Activation;
        using ompl_kef::neural::EikonalNetwork;
        using ompl_kef::neural::InputFeatures;
        using ompl_kef::neural::MAX_NETWORK_WIDTH;
        using ompl_kef::neural::MAX_QUERY_SCRATCH;
        using ompl_kef::neural::NetworkArchitecture;
        using ompl_kef::neural::parseActivation;
        using ompl_kef::neural::parseInputFeatures;
        using ompl_kef::neural::queryKernels;
    }  // namespace field
}  // namespace ompl_kef

#endif
