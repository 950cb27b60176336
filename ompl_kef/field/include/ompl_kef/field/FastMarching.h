/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_FAST_MARCHING_H
#define OMPL_KEF_FIELD_FAST_MARCHING_H

#include <ompl_kef/field/FastMarchingOptions.h>
#include <ompl_kef/field/Grid.h>
#include <ompl_kef/field/GridField.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace field
    {
        /** \brief Riemannian fast marching (Sec. III-A of the KEF paper): solves ||grad U||_{M(q)^-1} = 1 on a
            Grid with U = t_s at the seeds, by Mirebeau's monotone, causal scheme on Selling-reduced stencils
            (see Stencil) and Dijkstra-like acceptance of nodes in increasing U from a binary heap.

            Seeds may lie anywhere in the box: the nodes of the 4^d block around a seed's cell start at
            t_s + |node - q_s|_{M(mid)} (M at the midpoint, exact to third order) and are held fixed. Forbidden
            nodes (an obstacle mask) get U = +infinity and the front goes around them; the box's boundary is an
            outflow boundary (no node outside it). Periodic axes wrap.

            Setup object: not thread-safe; the field it returns is. */
        class FastMarching
        {
        public:
            /** \brief A solver of the metric of \p model over \p grid (\p model must outlive the solver; the
                field it returns does not refer to it).
                \throws ompl_kef::util::Exception when the dimensions differ, the grid is not 2-D or 3-D, or the
                solver's arrays (bytesPerNode() per node) would not fit in options.memoryLimit or the
                available memory; nothing is allocated before this check. */
            FastMarching(const robots::RobotModel &model, const Grid &grid, const FastMarchingOptions &options = {});

            /** \brief Marks forbidden nodes: \p mask has one entry per node, non-zero in an obstacle.
                \throws ompl_kef::util::Exception on a wrong size. */
            void setObstacleMask(std::vector<std::uint8_t> mask);

            /** \brief Adds a seed at \p q (anywhere in the box, not snapped to a node) with initial value
                \p value. \throws ompl_kef::util::Exception when q is outside the box, not finite, or value is not
                finite. */
            void addSeed(const Eigen::Ref<const Eigen::VectorXd> &q, double value = 0.0);

            /** \brief Runs the solver. \throws ompl_kef::util::Exception when there is no seed or every node around a
                seed is forbidden (a seed inside an obstacle). */
            GridFieldPtr solve();

            /** \brief Peak bytes per node of the solver in dimension \p dim (values, states, stencils, heap). */
            static std::size_t bytesPerNode(unsigned int dim);

            /** \brief Throws ompl_kef::util::Exception (naming the grid, the bytes needed and available) when a
                solve over \p grid would not fit in \p memoryLimit bytes (0: the available memory). */
            static void checkMemory(const Grid &grid, std::size_t memoryLimit = 0);

            /** \brief The machine's available memory in bytes (MemAvailable), or 0 when unknown. */
            static std::size_t availableMemory();

        private:
            const robots::RobotModel &model_;
            Grid grid_;
            FastMarchingOptions options_;
            std::vector<std::uint8_t> mask_;
            std::vector<Eigen::VectorXd> seedPoints_;
            std::vector<double> seedValues_;
        };

        /** \brief The field of \p model's metric over \p grid from \p seeds (U = 0 at each), with the nodes
            where \p mask (one entry per node, or empty for none) is non-zero forbidden: FastMarching's set-up and
            solve() in one call, with no object that holds a reference to \p model (the field returned does not
            refer to it). \throws ompl_kef::util::Exception as FastMarching's constructor, setObstacleMask(), addSeed()
            and solve(). */
        GridFieldPtr fastMarch(const robots::RobotModel &model, const Grid &grid,
                               const std::vector<Eigen::VectorXd> &seeds, const FastMarchingOptions &options = {},
                               std::vector<std::uint8_t> mask = {});
    }  // namespace field
}  // namespace ompl_kef

#endif
