/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/util/Random.h> instead. */

#ifndef OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALRANDOM_H
#define OMPL_KEF_COMPAT_FIELD_NEURAL_NEURALRANDOM_H

#include <ompl_kef/util/Random.h>

namespace ompl_kef
{
    namespace field
    {
        using ompl_kef::util::SplitMix64;
    }  // namespace field
}  // namespace ompl_kef

#endif
