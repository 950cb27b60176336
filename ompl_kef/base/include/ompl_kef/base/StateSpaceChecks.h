/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_STATE_SPACE_CHECKS_H
#define OMPL_KEF_BASE_STATE_SPACE_CHECKS_H

#include <ompl/base/StateSpace.h>

namespace ompl_kef
{
    namespace base
    {
        /** \brief The checks of ompl::base::StateSpace::sanityChecks(zero, eps, flags) on \p pairs random state
            pairs instead of OMPL's fixed 1,000: for a space whose distance is costly (a quadrature of M(q), about
            20 us in 7-D), which OMPL's Benchmark runs at every Benchmark::benchmark() call (SimpleSetup::print()).
            \p flags are ompl::base::StateSpace::SanityChecks bits; checked on each pair (s1, s2) of states drawn
            by the space's default sampler:
            - STATESPACE_DISTANCE_DIFFERENT_STATES: d(s1, s1) <= zero and, for s1 != s2, d(s1, s2) > zero;
            - STATESPACE_DISTANCE_SYMMETRIC: |d(s1, s2) - d(s2, s1)| <= eps;
            - STATESPACE_INTERPOLATION: interpolate() at 0 and 1 gives s1 and s2 (distance <= eps);
            - STATESPACE_TRIANGLE_INEQUALITY: d(s1, s3) <= d(s1, s2) + d(s2, s3) + eps with s3 the next pair's s1;
            - STATESPACE_DISTANCE_BOUND: d(s1, s2) <= getMaximumExtent() + eps;
            - STATESPACE_RESPECT_BOUNDS: every drawn state satisfiesBounds();
            - STATESPACE_ENFORCE_BOUNDS_NO_OP: enforceBounds() leaves a drawn state equal to itself;
            - STATESPACE_SERIALIZATION: deserialize(serialize(s1)) equals s1.
            \throws ompl::Exception (as OMPL's checks do) naming the first check that fails and its figures. */
        void checkStateSpace(const ompl::base::StateSpace &space, double zero, double eps, unsigned int flags,
                             unsigned int pairs);
    }  // namespace base
}  // namespace ompl_kef

#endif
