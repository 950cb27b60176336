/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/GridField.h>
#include <ompl_kef/util/Exception.h>

#include "LocalScheme.h"

namespace ompl_kef
{
    namespace field
    {
        GridField::GridField(Grid grid, Stencil stencil, std::vector<double> values, std::vector<std::uint8_t> states,
                             std::vector<Seed> seeds, FastMarchingOptions options, Statistics statistics)
            : grid_(std::move(grid)),
              stencil_(std::move(stencil)),
              values_(std::move(values)),
              states_(std::move(states)),
              seeds_(std::move(seeds)),
              options_(options),
              statistics_(statistics)
        {
            if (values_.size() != grid_.size() || states_.size() != grid_.size())
            {
                throw util::Exception("grid field", "values and states must have one entry per node");
            }
            if (seeds_.empty())
            {
                throw util::Exception("grid field", "no seed; expected the seeds the field was solved from");
            }
        }

        bool GridField::isForbidden(std::size_t node) const
        {
            return node < states_.size() && states_[node] == detail::FORBIDDEN;
        }

        namespace
        {
            /** \brief Calls f(m, weight) for each corner m of the cell of a multilinear interpolation (per-axis lower
                corner \p cell, fractions \p frac) whose weight is positive; periodic axes wrap (a bounded axis never
                steps past its last node). Shared by value and gradient queries; allocation-free. */
            template <int Dim, typename F>
            inline void forEachCorner(const Grid &grid, const int *cell, const double *frac, F &&f)
            {
                for (int c = 0; c < (1 << Dim); ++c)
                {
                    int m[Dim];
                    double weight = 1.0;
                    for (int k = 0; k < Dim; ++k)
                    {
                        const int bit = (c >> k) & 1;
                        m[k] = cell[k] + bit;
                        if (m[k] >= static_cast<int>(grid.count(static_cast<unsigned int>(k))))
                        {
                            m[k] = 0;
                        }
                        weight *= bit ? frac[k] : 1.0 - frac[k];
                    }
                    if (weight > 0.0)
                    {
                        f(static_cast<const int *>(m), weight);
                    }
                }
            }
        }  // namespace

        template <int Dim>
        double GridField::valueT(const double *q) const
        {
            int cell[Grid::MAX_DIMENSION];
            double frac[Grid::MAX_DIMENSION];
            if (!grid_.locate(q, cell, frac))
            {
                return std::numeric_limits<double>::infinity();
            }
            const detail::LocalScheme<Dim> scheme(grid_, stencil_, values_.data(), states_.data(), seeds_, options_);
            double base = 0.0;
            const int s = scheme.nearestSeed(q, base);
            if (s < 0)
            {
                base = 0.0;
            }
            double acc = 0.0, wsum = 0.0;
            forEachCorner<Dim>(grid_, cell, frac,
                               [&](const int *m, double weight)
                               {
                                   const double u = values_[grid_.index(m)];
                                   if (!std::isfinite(u))
                                   {
                                       return;
                                   }
                                   double x[Dim];
                                   scheme.nodePoint(m, x);
                                   const double r =
                                       s >= 0 ? u - scheme.seedDistance(seeds_[static_cast<std::size_t>(s)], x, nullptr)
                                              : u;
                                   acc += weight * r;
                                   wsum += weight;
                               });
            if (!(wsum > 0.0))
            {
                return std::numeric_limits<double>::infinity();
            }
            return base + acc / wsum;
        }

        template <int Dim>
        bool GridField::gradientT(const double *q, double *g) const
        {
            using Vec = Eigen::Matrix<double, Dim, 1>;
            int cell[Grid::MAX_DIMENSION];
            double frac[Grid::MAX_DIMENSION];
            if (!grid_.locate(q, cell, frac))
            {
                return false;
            }
            const detail::LocalScheme<Dim> scheme(grid_, stencil_, values_.data(), states_.data(), seeds_, options_);
            double base;
            const int s = scheme.nearestSeed(q, base);
            Vec baseGradient = Vec::Zero();
            if (s >= 0)
            {
                scheme.seedDistance(seeds_[static_cast<std::size_t>(s)], q, &baseGradient);
            }
            Vec acc = Vec::Zero();
            double wsum = 0.0;
            forEachCorner<Dim>(grid_, cell, frac,
                               [&](const int *m, double weight)
                               {
                                   const std::size_t node = grid_.index(m);
                                   const double u = values_[node];
                                   Vec gc;
                                   if (!std::isfinite(u) || !scheme.gradient(node, m, u, gc))
                                   {
                                       return;
                                   }
                                   if (s >= 0)
                                   {
                                       double x[Dim];
                                       Vec gs;
                                       scheme.nodePoint(m, x);
                                       scheme.seedDistance(seeds_[static_cast<std::size_t>(s)], x, &gs);
                                       gc -= gs;
                                   }
                                   acc += weight * gc;
                                   wsum += weight;
                               });
            if (!(wsum > 0.0))
            {
                return false;
            }
            const Vec result = baseGradient + acc / wsum;
            for (int k = 0; k < Dim; ++k)
            {
                g[k] = result[k];
            }
            return result.allFinite();
        }

        double GridField::value(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (q.size() != static_cast<Eigen::Index>(grid_.dimension()))
            {
                return std::numeric_limits<double>::infinity();
            }
            double x[Grid::MAX_DIMENSION];
            for (unsigned int k = 0; k < grid_.dimension(); ++k)
            {
                x[k] = q[k];
            }
            return grid_.dimension() == 2 ? valueT<2>(x) : valueT<3>(x);
        }

        bool GridField::gradient(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> gradient) const
        {
            if (q.size() != static_cast<Eigen::Index>(grid_.dimension()) || gradient.size() != q.size())
            {
                return false;
            }
            double x[Grid::MAX_DIMENSION], g[Grid::MAX_DIMENSION];
            for (unsigned int k = 0; k < grid_.dimension(); ++k)
            {
                x[k] = q[k];
            }
            const bool ok = grid_.dimension() == 2 ? gradientT<2>(x, g) : gradientT<3>(x, g);
            if (ok)
            {
                for (unsigned int k = 0; k < grid_.dimension(); ++k)
                {
                    gradient[k] = g[k];
                }
            }
            return ok;
        }

        bool GridField::nodeGradient(std::size_t node, Eigen::Ref<Eigen::VectorXd> gradient) const
        {
            if (node >= values_.size() || !std::isfinite(values_[node]) ||
                gradient.size() != static_cast<Eigen::Index>(grid_.dimension()))
            {
                return false;
            }
            int m[Grid::MAX_DIMENSION];
            grid_.multiIndex(node, m);
            if (grid_.dimension() == 2)
            {
                Eigen::Vector2d g;
                const detail::LocalScheme<2> scheme(grid_, stencil_, values_.data(), states_.data(), seeds_, options_);
                if (!scheme.gradient(node, m, values_[node], g))
                {
                    return false;
                }
                gradient = g;
                return true;
            }
            Eigen::Vector3d g;
            const detail::LocalScheme<3> scheme(grid_, stencil_, values_.data(), states_.data(), seeds_, options_);
            if (!scheme.gradient(node, m, values_[node], g))
            {
                return false;
            }
            gradient = g;
            return true;
        }
    }  // namespace field
}  // namespace ompl_kef
