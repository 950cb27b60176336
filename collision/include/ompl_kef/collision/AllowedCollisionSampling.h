/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_ALLOWED_COLLISION_SAMPLING_H
#define OMPL_KEF_COLLISION_ALLOWED_COLLISION_SAMPLING_H

#include <ompl_kef/collision/CollisionChecker.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief How sampleAllowedCollisions() samples. */
        struct AllowedCollisionSampling
        {
            /** \brief Uniformly random configurations in the joint box (at least 1). */
            std::uint64_t samples{100000};
            /** \brief Seed of the sampler (std::mt19937_64, 53-bit uniforms: the same on every platform). */
            std::uint64_t seed{1};
            /** \brief Called with (done, total) from the calling thread, about every 1% of the samples. */
            std::function<void(std::uint64_t, std::uint64_t)> progress;
        };

        /** \brief Hits of one link pair over the samples. */
        struct LinkPairCount
        {
            int linkA;
            int linkB;
            std::uint64_t collisions;
        };

        /** \brief What sampleAllowedCollisions() found. */
        struct AllowedCollisionSamples
        {
            /** \brief The checker's matrix, with every sampled pair that never collided disabled as NEVER and every
                one that always collided as ALWAYS. */
            AllowedCollisionMatrix matrix;
            /** \brief Each pair the checker's matrix checked, with its number of colliding samples. */
            std::vector<LinkPairCount> counts;
            std::uint64_t samples{0};
        };

        /** \brief Computes an allowed-collision matrix as MoveIt's Setup Assistant does: every link pair that
            \p checker checks is tested at options.samples uniformly random configurations of the robot's joint
            box; pairs never in collision and pairs always in collision are disabled. Pairs the checker's matrix
            already disables (adjacent links, a given SRDF's entries) stay as they are. A pair that collides with
            probability p is missed (disabled as NEVER) with probability (1 - p)^samples.
            \throws ompl_kef::util::Exception for options.samples 0. */
        AllowedCollisionSamples sampleAllowedCollisions(const CollisionChecker &checker,
                                                        const AllowedCollisionSampling &options);
    }  // namespace collision
}  // namespace ompl_kef

#endif
