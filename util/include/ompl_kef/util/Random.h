/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_RANDOM_H
#define OMPL_KEF_UTIL_RANDOM_H

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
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

        /** \brief A small explicit random generator (SplitMix64) whose streams are identical on every platform
            and standard library, so that training and sampling are reproducible for a seed. Never global:
            each user owns one. */
        class SplitMix64
        {
        public:
            /** \brief A generator seeded with \p seed. */
            explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

            /** \brief The next 64 random bits. */
            std::uint64_t next()
            {
                std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
                z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
                z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
                return z ^ (z >> 31);
            }

            /** \brief Uniform in [0, 1) with 53 random bits. */
            double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

            /** \brief Standard normal (Box-Muller; no cached second value, so the stream has no hidden state). */
            double normal()
            {
                const double u1 = 1.0 - uniform();  // in (0, 1]
                const double u2 = uniform();
                return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586476925 * u2);
            }

            /** \brief Uniform integer in [0, n). */
            std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }

        private:
            std::uint64_t state_;
        };
    }  // namespace util
}  // namespace ompl_kef

#endif
