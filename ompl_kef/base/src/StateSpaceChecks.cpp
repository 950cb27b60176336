/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/ScopedState.h>
#include <ompl_kef/base/StateSpaceChecks.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            namespace ob = ompl::base;

            void require(bool ok, const std::string &check, const std::string &what)
            {
                if (!ok)
                    throw util::Exception("state space check " + check, what);
            }

            /** The distance checks of one pair; \p s3 is another drawn state (the triangle's third corner). */
            void checkDistances(const ob::StateSpace &space, const ob::State *s1, const ob::State *s2,
                                const ob::State *s3, double zero, double eps, unsigned int flags)
            {
                const double d12 = space.distance(s1, s2);
                if (flags & ob::StateSpace::STATESPACE_DISTANCE_DIFFERENT_STATES)
                {
                    require(space.distance(s1, s1) <= zero, "distance to itself", "d(s, s) is not zero");
                    require(space.equalStates(s1, s2) || d12 > zero, "distance of different states",
                            "different states are at distance " + std::to_string(d12));
                }
                if (flags & ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC)
                {
                    const double d21 = space.distance(s2, s1);
                    require(std::abs(d12 - d21) <= eps, "symmetric distance",
                            "d(a, b) = " + std::to_string(d12) + " but d(b, a) = " + std::to_string(d21));
                }
                if (flags & ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY)
                {
                    const double d13 = space.distance(s1, s3), d23 = space.distance(s2, s3);
                    require(d13 <= d12 + d23 + eps, "triangle inequality",
                            std::to_string(d13) + " > " + std::to_string(d12) + " + " + std::to_string(d23));
                }
                if (flags & ob::StateSpace::STATESPACE_DISTANCE_BOUND)
                {
                    require(d12 <= space.getMaximumExtent() + eps, "distance bound",
                            "d(a, b) = " + std::to_string(d12) + " exceeds the maximum extent " +
                                std::to_string(space.getMaximumExtent()));
                }
            }

            /** States of \p space, freed with it. */
            struct OwnedStates
            {
                const ob::StateSpace &space;
                std::vector<ob::State *> states;
                OwnedStates(const ob::StateSpace &s, std::size_t count) : space(s), states(count)
                {
                    for (ob::State *&state : states)
                        state = space.allocState();
                }
                ~OwnedStates()
                {
                    for (ob::State *state : states)
                        space.freeState(state);
                }
            };

            /** The checks of one drawn state \p s and the pair (s, \p other) that do not compare distances;
                \p work holds two scratch states. */
            void checkStates(const ob::StateSpace &space, const ob::State *s, const ob::State *other, OwnedStates &work,
                             double eps, unsigned int flags)
            {
                ob::State *a = work.states[0], *b = work.states[1];
                if (flags & ob::StateSpace::STATESPACE_RESPECT_BOUNDS)
                    require(space.satisfiesBounds(s), "sampled states", "a sampled state is outside the bounds");
                if (flags & ob::StateSpace::STATESPACE_ENFORCE_BOUNDS_NO_OP)
                {
                    space.copyState(a, s);
                    space.enforceBounds(a);
                    require(space.equalStates(a, s), "enforceBounds", "it changed a state within the bounds");
                }
                if (flags & ob::StateSpace::STATESPACE_INTERPOLATION)
                {
                    space.interpolate(s, other, 0.0, a);
                    space.interpolate(s, other, 1.0, b);
                    require(space.distance(a, s) <= eps && space.distance(b, other) <= eps, "interpolation",
                            "interpolate() at 0 and 1 does not give the end states");
                }
                if (flags & ob::StateSpace::STATESPACE_SERIALIZATION)
                {
                    std::vector<unsigned char> bytes(space.getSerializationLength());
                    space.serialize(bytes.data(), s);
                    space.deserialize(a, bytes.data());
                    require(space.equalStates(a, s), "serialization", "deserialize(serialize(s)) is not s");
                }
            }
        }  // namespace

        void checkStateSpace(const ob::StateSpace &space, double zero, double eps, unsigned int flags,
                             unsigned int pairs)
        {
            ob::StateSamplerPtr sampler = space.allocDefaultStateSampler();
            OwnedStates drawn(space, 2 * pairs + 1), work(space, 2);
            for (ob::State *s : drawn.states)
                sampler->sampleUniform(s);
            for (unsigned int i = 0; i < pairs; ++i)
            {
                const ob::State *s1 = drawn.states[2 * i], *s2 = drawn.states[2 * i + 1];
                checkDistances(space, s1, s2, drawn.states[2 * i + 2], zero, eps, flags);
                checkStates(space, s1, s2, work, eps, flags);
            }
        }
    }  // namespace base
}  // namespace ompl_kef
