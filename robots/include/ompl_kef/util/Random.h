/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_RANDOM_H
#define OMPL_KEF_UTIL_RANDOM_H

#include <Eigen/Core>
#include <random>

namespace ompl_kef
{
    namespace util
    {
        /** \brief A double uniform in [0, 1) from the top 53 bits of one draw of \p rng. std::mt19937_64's output
            is fixed by the C++ standard, std::uniform_real_distribution's is not: seeded samples drawn with this
            are the same with every standard library. */
        inline double uniform01(std::mt19937_64 &rng)
        {
            return static_cast<double>(rng() >> 11) * 0x1.0p-53;
        }

        /** \brief A double uniform in [lo, hi) (lo + u (hi - lo), u = uniform01()). */
        inline double uniform(std::mt19937_64 &rng, double lo, double hi)
        {
            return lo + uniform01(rng) * (hi - lo);
        }

        /** \brief A point uniform in the box [lower, upper], one uniform() per coordinate in order. */
        inline Eigen::VectorXd uniformInBox(std::mt19937_64 &rng, const Eigen::VectorXd &lower,
                                            const Eigen::VectorXd &upper)
        {
            Eigen::VectorXd q(lower.size());
            for (Eigen::Index k = 0; k < lower.size(); ++k)
            {
                q[k] = uniform(rng, lower[k], upper[k]);
            }
            return q;
        }
    }  // namespace util
}  // namespace ompl_kef

#endif
