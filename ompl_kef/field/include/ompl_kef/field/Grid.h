/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_GRID_H
#define OMPL_KEF_FIELD_GRID_H

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

namespace ompl_kef
{
    namespace field
    {
        /** \brief A Cartesian grid over a box of joint space, the domain of the fast-marching solver.

            Axis k has n_k nodes. A bounded axis has its nodes at lower_k + i h_k, i = 0..n_k-1, with
            h_k = (upper_k - lower_k) / (n_k - 1): both ends are nodes. A periodic axis (a continuous joint) has
            period P_k = upper_k - lower_k and its nodes at lower_k + i h_k with h_k = P_k / n_k: upper_k is the
            same point as lower_k, and node n_k - 1 neighbours node 0.

            Nodes are numbered with axis 0 fastest: index = sum_k i_k stride_k. Dimensions 1 to MAX_DIMENSION
            are representable; the solver handles 2 and 3. Immutable after construction, so shared freely. */
        class Grid
        {
        public:
            /** \brief The largest dimension a grid can have. */
            static constexpr unsigned int MAX_DIMENSION = 4;

            /** \brief A grid over [lower, upper] with \p counts nodes per axis.
                \param[in] lower, upper the box (finite, lower < upper on every axis)
                \param[in] counts nodes per axis (>= 2 on a bounded axis, >= 3 on a periodic one)
                \param[in] periodic which axes wrap (empty: none)
                \throws ompl_kef::util::Exception naming the axis and what was expected, or when the node count
                overflows. */
            Grid(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper, const std::vector<unsigned int> &counts,
                 const std::vector<bool> &periodic = {});

            /** \brief Number of axes. */
            unsigned int dimension() const { return dim_; }

            /** \brief Total number of nodes. */
            std::size_t size() const { return size_; }

            /** \brief Nodes on axis \p k. */
            unsigned int count(unsigned int k) const { return counts_[k]; }

            /** \brief Node spacing on axis \p k. */
            double spacing(unsigned int k) const { return h_[k]; }

            /** \brief Lower end of axis \p k. */
            double lower(unsigned int k) const { return lower_[k]; }

            /** \brief Upper end of axis \p k (for a periodic axis, lower + period). */
            double upper(unsigned int k) const { return upper_[k]; }

            /** \brief Whether axis \p k wraps around. */
            bool periodic(unsigned int k) const { return periodic_[k]; }

            /** \brief Index step of one node along axis \p k. */
            std::size_t stride(unsigned int k) const { return stride_[k]; }

            /** \brief The node counts, as a vector (for printing). */
            std::vector<unsigned int> counts() const;

            /** \brief Per-axis node indices of node \p index into \p multi (dimension() entries). */
            void multiIndex(std::size_t index, int *multi) const;

            /** \brief The node with per-axis indices \p multi (each within [0, count)). */
            std::size_t index(const int *multi) const;

            /** \brief Coordinate of node \p i on axis \p k. */
            double coordinate(unsigned int k, int i) const { return lower_[k] + static_cast<double>(i) * h_[k]; }

            /** \brief The configuration of node \p index (allocates; use multiIndex() and coordinate() in hot
                paths). */
            Eigen::VectorXd point(std::size_t index) const;

            /** \brief Whether \p q (dimension() entries, finite) lies in the box; periodic axes accept any finite
                value. */
            bool contains(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief The cell of \p q for multilinear interpolation: per axis the lower corner's index \p cell[k]
                and the fraction \p frac[k] in [0, 1] towards the next node (on a periodic axis the next node
                of n_k - 1 is 0). Returns false, leaving the outputs unspecified, when \p q is outside the box or
                not finite. Allocation-free. */
            bool locate(const double *q, int *cell, double *frac) const;

            /** \brief Wraps \p d, a difference of coordinates on axis \p k, to the shortest one when the axis is
                periodic (into [-P/2, P/2]); returns it unchanged otherwise. */
            double wrapDifference(unsigned int k, double d) const;

        private:
            unsigned int dim_;
            std::size_t size_;
            std::array<unsigned int, MAX_DIMENSION> counts_{};
            std::array<std::size_t, MAX_DIMENSION> stride_{};
            std::array<double, MAX_DIMENSION> lower_{};
            std::array<double, MAX_DIMENSION> upper_{};
            std::array<double, MAX_DIMENSION> h_{};
            std::array<bool, MAX_DIMENSION> periodic_{};
        };
    }  // namespace field
}  // namespace ompl_kef

#endif
