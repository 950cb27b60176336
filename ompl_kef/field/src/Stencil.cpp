/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/Stencil.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <sstream>

namespace ompl_kef
{
    namespace field
    {
        namespace
        {
            template <int Dim>
            bool isPositiveDefinite(const Eigen::Matrix<double, Dim, Dim> &D)
            {
                if (!D.allFinite())
                {
                    return false;
                }
                for (int i = 0; i < Dim; ++i)
                {
                    for (int j = 0; j < i; ++j)
                    {
                        const double scale = std::abs(D(i, i)) + std::abs(D(j, j));
                        if (std::abs(D(i, j) - D(j, i)) > 1e-10 * scale)
                        {
                            return false;
                        }
                    }
                }
                // Sylvester's criterion on the leading minors.
                if (!(D(0, 0) > 0.0))
                {
                    return false;
                }
                if (Dim >= 2 && !(D.template topLeftCorner<2, 2>().determinant() > 0.0))
                {
                    return false;
                }
                return Dim < 3 || D.determinant() > 0.0;
            }
        }  // namespace

        bool sellingDecomposition(const Eigen::Matrix2d &D, SellingDecomposition<2> &out, int maxIterations,
                                  bool warmStart)
        {
            if (!isPositiveDefinite<2>(D))
            {
                return false;
            }
            // The superbase as scalars: b_i = (x[i], y[i]); x^T D y written out (called a few times per node of
            // the grid, so no Eigen temporaries).
            int x[3] = {1, 0, -1}, y[3] = {0, 1, -1};
            const auto &w = out.superbase;
            if (warmStart && (w[0] + w[1] + w[2]).isZero() && std::abs(w[0][0] * w[1][1] - w[0][1] * w[1][0]) == 1)
            {
                for (int i = 0; i < 3; ++i)
                {
                    x[i] = w[static_cast<std::size_t>(i)][0];
                    y[i] = w[static_cast<std::size_t>(i)][1];
                }
            }
            const double d00 = D(0, 0), d01 = D(0, 1), d10 = D(1, 0), d11 = D(1, 1);
            auto dot = [&](int i, int j)
            {
                const double xj = x[j], yj = y[j];
                return x[i] * (d00 * xj + d01 * yj) + y[i] * (d10 * xj + d11 * yj);
            };
            int it = 0;
            for (;;)
            {
                bool flipped = false;
                for (int i = 0; i < 3 && !flipped; ++i)
                {
                    const int j = (i + 1) % 3, k = (i + 2) % 3;
                    if (dot(i, j) > 0.0)
                    {
                        // (b_i, b_j, b_k) -> (-b_i, b_j, b_i - b_j)
                        const int xi = x[i], yi = y[i];
                        x[i] = -xi;
                        y[i] = -yi;
                        x[k] = xi - x[j];
                        y[k] = yi - y[j];
                        flipped = true;
                    }
                }
                if (!flipped)
                {
                    break;
                }
                if (++it > maxIterations)
                {
                    return false;
                }
            }
            for (int k = 0; k < 3; ++k)
            {
                const int i = (k + 1) % 3, j = (k + 2) % 3;
                out.weights[static_cast<std::size_t>(k)] = std::max(0.0, -dot(i, j));
                out.offsets[static_cast<std::size_t>(k)] = Eigen::Vector2i(-y[k], x[k]);
                out.superbase[static_cast<std::size_t>(k)] = Eigen::Vector2i(x[k], y[k]);
            }
            out.iterations = it;
            return true;
        }

        bool sellingDecomposition(const Eigen::Matrix3d &D, SellingDecomposition<3> &out, int maxIterations,
                                  bool warmStart)
        {
            if (!isPositiveDefinite<3>(D))
            {
                return false;
            }
            Eigen::Vector3i b[4] = {Eigen::Vector3i(1, 0, 0), Eigen::Vector3i(0, 1, 0), Eigen::Vector3i(0, 0, 1),
                                    Eigen::Vector3i(-1, -1, -1)};
            if (warmStart)
            {
                const auto &w = out.superbase;
                Eigen::Matrix3i B;
                B << w[0], w[1], w[2];
                if ((w[0] + w[1] + w[2] + w[3]).isZero() && std::abs(B.determinant()) == 1)
                {
                    for (int i = 0; i < 4; ++i)
                    {
                        b[i] = w[static_cast<std::size_t>(i)];
                    }
                }
            }
            auto dot = [&D](const Eigen::Vector3i &x, const Eigen::Vector3i &y)
            { return x.cast<double>().dot(D * y.cast<double>()); };
            static constexpr int PAIRS[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                                {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
            int it = 0;
            for (;;)
            {
                bool flipped = false;
                for (const auto &p : PAIRS)
                {
                    if (dot(b[p[0]], b[p[1]]) > 0.0)
                    {
                        b[p[2]] += b[p[0]];
                        b[p[3]] += b[p[0]];
                        b[p[0]] = -b[p[0]];
                        flipped = true;
                        break;
                    }
                }
                if (!flipped)
                {
                    break;
                }
                if (++it > maxIterations)
                {
                    return false;
                }
            }
            for (int t = 0; t < 6; ++t)
            {
                const auto &p = PAIRS[t];
                out.weights[t] = std::max(0.0, -dot(b[p[0]], b[p[1]]));
                out.offsets[t] = b[p[2]].cross(b[p[3]]);
            }
            for (int i = 0; i < 4; ++i)
            {
                out.superbase[static_cast<std::size_t>(i)] = b[i];
            }
            out.iterations = it;
            return true;
        }

        std::size_t Stencil::bytesPerNode(unsigned int dim)
        {
            const std::size_t terms = dim * (dim + 1) / 2;
            return terms * (sizeof(float) + sizeof(std::uint8_t));
        }

        namespace
        {
            /** Advances the per-axis indices \p m to the next node (axis 0 fastest). */
            template <int Dim>
            void advanceIndex(const Grid &grid, std::array<int, Grid::MAX_DIMENSION> &m)
            {
                for (int k = 0; k < Dim; ++k)
                {
                    if (++m[k] < static_cast<int>(grid.count(static_cast<unsigned int>(k))))
                    {
                        break;
                    }
                    m[k] = 0;
                }
            }

            /** Selling's decomposition of the node's scaled dual metric H^-1 M(q)^-1 H^-1 into \p dec (warm
                started from the previous node's when \p warmStart). \throws ompl_kef::util::Exception when it fails. */
            template <int Dim>
            void decomposeAt(const robots::RobotModel &model, robots::RobotData &data, const Eigen::VectorXd &q,
                             const Eigen::Matrix<double, Dim, 1> &hinv, SellingDecomposition<Dim> &dec, bool warmStart)
            {
                Eigen::Matrix<double, Dim, Dim> M, Dp;
                M = robots::computeMassMatrix(model, data, q);
                Dp = M.inverse();
                Dp = (hinv.asDiagonal() * Dp * hinv.asDiagonal()).eval();
                Dp = (0.5 * (Dp + Dp.transpose())).eval();
                if (!sellingDecomposition(Dp, dec, 200, warmStart))
                {
                    std::ostringstream msg;
                    msg << "M(q) at q = (" << q.transpose() << ") is not symmetric positive definite "
                        << "(or Selling's reduction did not converge); expected an SPD mass matrix";
                    throw util::Exception("fast-marching stencil", msg.str());
                }
            }

            /** \p e with its first non-zero entry positive, as a stencil offset. \throws ompl_kef::util::Exception when
               an entry exceeds 127 cells. */
            template <class Vector>
            Stencil::Offset canonicalOffset(const Vector &e, int dim)
            {
                Stencil::Offset o{};
                int sign = 0;
                for (int k = 0; k < dim; ++k)
                {
                    const int c = e[k];
                    if (sign == 0 && c != 0)
                    {
                        sign = c > 0 ? 1 : -1;
                    }
                }
                for (int k = 0; k < dim; ++k)
                {
                    const int c = sign * e[k];
                    if (c > 127 || c < -127)
                    {
                        throw util::Exception("fast-marching stencil",
                                              "a Selling offset exceeds 127 cells (the metric is too anisotropic "
                                              "for this grid); expected a coarser grid or a milder metric");
                    }
                    o[k] = static_cast<std::int8_t>(c);
                }
                return o;
            }

            /** The id of \p o in \p offsets, appended when new. \throws ompl_kef::util::Exception past 254 distinct
             * offsets. */
            std::uint8_t offsetId(std::vector<Stencil::Offset> &offsets, const Stencil::Offset &o)
            {
                std::size_t found = offsets.size();
                for (std::size_t s = 0; s < offsets.size(); ++s)
                {
                    if (offsets[s] == o)
                    {
                        found = s;
                        break;
                    }
                }
                if (found == offsets.size())
                {
                    if (offsets.size() >= Stencil::NO_OFFSET)
                    {
                        throw util::Exception("fast-marching stencil",
                                              "more than 254 distinct Selling offsets; expected a milder metric");
                    }
                    offsets.push_back(o);
                }
                return static_cast<std::uint8_t>(found);
            }

            template <int Dim>
            void buildStencils(const Grid &grid, const robots::RobotModel &model,
                               const std::vector<std::uint8_t> &forbidden, std::vector<float> &weights,
                               std::vector<std::uint8_t> &ids, std::vector<Stencil::Offset> &offsets,
                               int &maxIterations)
            {
                constexpr int K = SellingDecomposition<Dim>::SIZE;
                auto data = model.createData();
                Eigen::VectorXd q(Dim);
                Eigen::Matrix<double, Dim, 1> hinv;
                for (int k = 0; k < Dim; ++k)
                {
                    hinv[k] = 1.0 / grid.spacing(static_cast<unsigned int>(k));
                }
                SellingDecomposition<Dim> dec;
                std::array<Stencil::Offset, K> previous{};
                std::array<std::uint8_t, K> previousIds{};
                bool havePrevious = false;
                // m: the per-axis indices of node, advanced with the node instead of divided out.
                std::array<int, Grid::MAX_DIMENSION> m{};
                for (std::size_t node = 0; node < grid.size(); ++node)
                {
                    if (node > 0)
                    {
                        advanceIndex<Dim>(grid, m);
                    }
                    float *w = &weights[node * K];
                    std::uint8_t *id = &ids[node * K];
                    if (!forbidden.empty() && forbidden[node] != 0)
                    {
                        for (int t = 0; t < K; ++t)
                        {
                            w[t] = 0.0f;
                            id[t] = Stencil::NO_OFFSET;
                        }
                        continue;
                    }
                    for (int k = 0; k < Dim; ++k)
                    {
                        q[k] = grid.coordinate(static_cast<unsigned int>(k), m[k]);
                    }
                    decomposeAt<Dim>(model, *data, q, hinv, dec, havePrevious);
                    maxIterations = std::max(maxIterations, dec.iterations);
                    for (int t = 0; t < K; ++t)
                    {
                        const Stencil::Offset o = canonicalOffset(dec.offsets[t], Dim);
                        w[t] = static_cast<float>(dec.weights[t]);
                        if (havePrevious && o == previous[t])
                        {
                            id[t] = previousIds[t];
                            continue;
                        }
                        id[t] = offsetId(offsets, o);
                        previous[t] = o;
                        previousIds[t] = id[t];
                    }
                    havePrevious = true;
                }
            }
        }  // namespace

        Stencil::Stencil(const Grid &grid, const robots::RobotModel &model, const std::vector<std::uint8_t> &forbidden)
        {
            const unsigned int dim = grid.dimension();
            if (dim != 2 && dim != 3)
            {
                throw util::Exception("fast-marching stencil",
                                      "grid dimension " + std::to_string(dim) + "; expected 2 or 3");
            }
            if (model.dimension() != dim)
            {
                throw util::Exception("fast-marching stencil",
                                      "robot '" + model.name() + "' has " + std::to_string(model.dimension()) +
                                          " joints; expected the grid's dimension " + std::to_string(dim));
            }
            if (!forbidden.empty() && forbidden.size() != grid.size())
            {
                throw util::Exception("fast-marching stencil", "obstacle mask has " + std::to_string(forbidden.size()) +
                                                                   " entries; expected one per node (" +
                                                                   std::to_string(grid.size()) + ")");
            }
            terms_ = dim * (dim + 1) / 2;
            weights_.resize(grid.size() * terms_);
            ids_.resize(grid.size() * terms_);
            if (dim == 2)
            {
                buildStencils<2>(grid, model, forbidden, weights_, ids_, offsets_, maxIterations_);
            }
            else
            {
                buildStencils<3>(grid, model, forbidden, weights_, ids_, offsets_, maxIterations_);
            }
            for (const Offset &o : offsets_)
            {
                std::ptrdiff_t lin = 0;
                for (unsigned int k = 0; k < dim; ++k)
                {
                    lin += static_cast<std::ptrdiff_t>(o[k]) * static_cast<std::ptrdiff_t>(grid.stride(k));
                    reach_ = std::max(reach_, std::abs(static_cast<int>(o[k])));
                }
                linearOffsets_.push_back(lin);
            }
        }
    }  // namespace field
}  // namespace ompl_kef
