/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_NEURAL_RANDOM_NETWORK_H
#define OMPL_KEF_TESTS_NEURAL_RANDOM_NETWORK_H

#include <ompl_kef/neural/EikonalNetwork.h>
#include <ompl_kef/util/Random.h>

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace kef_test
{
    /** \brief \p n entries uniform in [-scale, scale] from \p rng. Not inlined: GCC 12 inlines it into the
        callers' fixed-size column assignments and then warns, wrongly, of a 16-byte read from 8 bytes
        (-Wstringop-overread). */
    __attribute__((noinline)) inline Eigen::VectorXd randomVector(ompl_kef::util::SplitMix64 &rng, Eigen::Index n,
                                                                  double scale = 1.0)
    {
        Eigen::VectorXd v(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            v[i] = scale * (2.0 * rng.uniform() - 1.0);
        }
        return v;
    }

    /** \brief A network of \p arch whose parameters are uniform in [-scale, scale] (seed \p seed): unlike the
        Glorot initialisation with zero biases, every term of the passes is exercised. */
    inline ompl_kef::neural::EikonalNetwork randomNetwork(const ompl_kef::neural::NetworkArchitecture &arch,
                                                          std::uint64_t seed, double scale)
    {
        ompl_kef::neural::EikonalNetwork net(arch);
        ompl_kef::util::SplitMix64 rng(seed);
        net.setParameters(randomVector(rng, static_cast<Eigen::Index>(arch.parameterCount()), scale));
        return net;
    }

    /** \brief randomNetwork() of the default architecture with \p joints joints and hidden widths \p hidden. */
    inline ompl_kef::neural::EikonalNetwork randomNetwork(unsigned int joints, std::vector<unsigned int> hidden,
                                                          std::uint64_t seed, double scale)
    {
        ompl_kef::neural::NetworkArchitecture arch;
        arch.joints = joints;
        arch.hidden = std::move(hidden);
        return randomNetwork(arch, seed, scale);
    }
}  // namespace kef_test

#endif
