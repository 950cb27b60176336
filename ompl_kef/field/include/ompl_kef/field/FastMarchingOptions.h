/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_FAST_MARCHING_OPTIONS_H
#define OMPL_KEF_FIELD_FAST_MARCHING_OPTIONS_H

#include <cstddef>
#include <string>

namespace ompl_kef
{
    namespace field
    {
        /** \brief Source factorisation of the fast-marching scheme: the finite differences of U are corrected
            by those of the constant-metric distance U0(q) = t_s + sqrt(dq^T M(q_s) dq), dq = q - q_s, which the
            corrected scheme reproduces exactly (Mirebeau and Portegies, IPOL 2019, Sec. 2.3). It removes the
            error of the cone singularity at the seed. */
        enum class Factorisation
        {
            /** \brief Plain scheme. */
            NONE,
            /** \brief Corrected where U0(q) - t_s <= FastMarchingOptions::factorisationRadius. */
            NEAR_SEED,
            /** \brief Corrected over the whole grid. */
            FULL
        };

        /** \brief "none", "near" or "full". */
        std::string toString(Factorisation f);

        /** \brief Parses "none", "near" or "full". \throws ompl_kef::util::Exception naming the text otherwise. */
        Factorisation parseFactorisation(const std::string &text);

        /** \brief Settings of the fast-marching solver. */
        struct FastMarchingOptions
        {
            /** \brief 1: first-order upwind differences; 2: second-order differences (3u(x) - 4u(x-e) +
                u(x-2e)) / 2 wherever x - 2e is accepted and monotone, first order elsewhere. */
            unsigned int order{2};
            /** \brief Source factorisation. */
            Factorisation factorisation{Factorisation::FULL};
            /** \brief Metric radius of Factorisation::NEAR_SEED (> 0). */
            double factorisationRadius{1.0};
            /** \brief Nodes within this many cells of a seed (on every axis) start at the seed's
                constant-metric distance t_s + |node - q_s|_{M(mid)} (M at the midpoint: third-order exact) and
                are held fixed; >= 1 so that a seed's cell is covered. */
            double seedRadius{2.0};
            /** \brief Memory the solver may use, in bytes; 0: the machine's available memory
                (/proc/meminfo MemAvailable). A grid that needs more is refused before allocating. */
            std::size_t memoryLimit{0};
        };
    }  // namespace field
}  // namespace ompl_kef

#endif
