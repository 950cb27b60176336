/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Internal: the local update of Mirebeau's Eulerian scheme at one node, shared by the marching loop
// (FastMarching.cpp) and the solved field's gradient queries (GridField.cpp). Not installed.

#ifndef OMPL_KEF_FIELD_LOCAL_SCHEME_H
#define OMPL_KEF_FIELD_LOCAL_SCHEME_H

#include <ompl_kef/field/FastMarchingOptions.h>
#include <ompl_kef/field/Grid.h>
#include <ompl_kef/field/GridField.h>
#include <ompl_kef/field/Stencil.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace ompl_kef
{
    namespace field
    {
        namespace detail
        {
            /** \brief Node states of the marching loop (also kept in the solved field). */
            enum NodeState : std::uint8_t
            {
                FAR = 0,
                TRIAL = 1,
                ACCEPTED = 2,
                FORBIDDEN = 3,
                FIXED = 4  // initialised from a seed, in the heap, not updated by the scheme
            };

            /** \brief One active-candidate term of the local scheme: weight w = rho c^2, value v, so that the
                term reads w (u - v)_+^2; c = 1 (first order) or 3/2 (second order); sign and offset give the
                direction x + sign * e of the upwind neighbour. */
            template <int Dim>
            struct Term
            {
                double w, v, rhoC;
                int sign;
                std::uint8_t offset;  // id into Stencil::offsets()
            };

            /** \brief Mirebeau's scheme at one node with optional second order and factorisation. */
            template <int Dim>
            class LocalScheme
            {
            public:
                static constexpr int K = Dim * (Dim + 1) / 2;
                using Vec = Eigen::Matrix<double, Dim, 1>;

                LocalScheme(const Grid &grid, const Stencil &stencil, const double *u, const std::uint8_t *state,
                            const std::vector<GridField::Seed> &seeds, const FastMarchingOptions &options)
                    : grid_(grid),
                      stencil_(stencil),
                      u_(u),
                      state_(state),
                      seeds_(seeds),
                      options_(options),
                      rho_(stencil.weights(0)),
                      ids_(stencil.offsetIds(0)),
                      table_(stencil.offsets().data()),
                      second_(options.order >= 2),
                      factorised_(options.factorisation != Factorisation::NONE && !seeds.empty()),
                      fastCells_((options.order >= 2 ? 2 : 1) * stencil.reach())
                {
                    for (std::size_t id = 0; id < stencil.offsets().size(); ++id)
                    {
                        lin_[id] = stencil.linearOffset(static_cast<std::uint8_t>(id));
                    }
                    for (int k = 0; k < Dim; ++k)
                    {
                        n_[k] = static_cast<int>(grid.count(static_cast<unsigned int>(k)));
                        stride_[k] = grid.stride(static_cast<unsigned int>(k));
                        periodic_[k] = grid.periodic(static_cast<unsigned int>(k));
                        h_[k] = grid.spacing(static_cast<unsigned int>(k));
                    }
                }

                /** \brief Node index of m + f * o, false when it leaves a bounded axis. */
                bool shift(const int *m, const Stencil::Offset &o, int f, int *out, std::size_t &index) const
                {
                    index = 0;
                    for (int k = 0; k < Dim; ++k)
                    {
                        int c = m[k] + f * o[k];
                        if (c < 0 || c >= n_[k])
                        {
                            if (!periodic_[k])
                            {
                                return false;
                            }
                            c %= n_[k];
                            if (c < 0)
                            {
                                c += n_[k];
                            }
                        }
                        out[k] = c;
                        index += static_cast<std::size_t>(c) * stride_[k];
                    }
                    return true;
                }

                /** \brief Whether every node within \p cells cells of m (per axis) is inside the grid without
                    wrapping, so that neighbours are found by adding Stencil::linearOffset(). */
                bool interior(const int *m, int cells) const
                {
                    for (int k = 0; k < Dim; ++k)
                    {
                        if (m[k] < cells || m[k] >= n_[k] - cells)
                        {
                            return false;
                        }
                    }
                    return true;
                }

                /** \brief Node index of node + f * offset id (see shift()); \p fast from interior(). */
                bool neighbour(std::size_t node, const int *m, bool fast, std::uint8_t id, int f,
                               std::size_t &index) const
                {
                    if (fast)
                    {
                        index = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(node) + f * lin_[id]);
                        return true;
                    }
                    int tmp[Dim];
                    return shift(m, stencil_.offsets()[id], f, tmp, index);
                }

                /** \brief A ghost value for the neighbour m + sign * o outside the box (a wide stencil's upwind
                    neighbour can fall outside next to the box's edge, where dropping the term would make the
                    scheme inconsistent): u at the nearest node p inside the box plus the constant-metric
                    increment U0(m + sign o) - U0(p) of the seed nearest m. Exact for a constant metric; monotone
                    in u(p). Only an accepted p counts; \p index receives p. */
                bool ghost(const int *m, const Stencil::Offset &o, int sign, std::size_t &index, double &value) const
                {
                    if (seeds_.empty())
                    {
                        return false;
                    }
                    int mp[Dim];
                    double xg[Dim], xp[Dim], x[Dim];
                    index = 0;
                    for (int k = 0; k < Dim; ++k)
                    {
                        const int c = m[k] + sign * o[static_cast<std::size_t>(k)];
                        mp[k] = std::min(std::max(c, 0), n_[k] - 1);  // periodic axes never leave the box
                        xg[k] = grid_.coordinate(static_cast<unsigned int>(k), c);
                        xp[k] = grid_.coordinate(static_cast<unsigned int>(k), mp[k]);
                        x[k] = grid_.coordinate(static_cast<unsigned int>(k), m[k]);
                        index += static_cast<std::size_t>(mp[k]) * stride_[k];
                    }
                    if (state_[index] != ACCEPTED)
                    {
                        return false;
                    }
                    double d;
                    const GridField::Seed &s =
                        seeds_[seeds_.size() == 1 ? 0 : static_cast<std::size_t>(nearestSeed(x, d))];
                    value = u_[index] + seedDistance(s, xg, nullptr) - seedDistance(s, xp, nullptr);
                    return true;
                }

                /** \brief Constant-metric distance of seed s to the point x: t_s + |x - q_s|_{M(q_s)}, and its
                    gradient (zero at the seed). */
                double seedDistance(const GridField::Seed &s, const double *x, Vec *gradient) const
                {
                    Vec d, Md;
                    for (int k = 0; k < Dim; ++k)
                    {
                        d[k] =
                            grid_.wrapDifference(static_cast<unsigned int>(k), x[k] - s.q[static_cast<std::size_t>(k)]);
                    }
                    for (int i = 0; i < Dim; ++i)
                    {
                        double acc = 0.0;
                        for (int j = 0; j < Dim; ++j)
                        {
                            acc += s.metric[static_cast<std::size_t>(i * Dim + j)] * d[j];
                        }
                        Md[i] = acc;
                    }
                    const double r = std::sqrt(std::max(0.0, d.dot(Md)));
                    if (gradient != nullptr)
                    {
                        *gradient = r > 0.0 ? (Md / r).eval() : Vec::Zero();
                    }
                    return s.value + r;
                }

                /** \brief The seed whose constant-metric distance to x is least (-1 when there is none). */
                int nearestSeed(const double *x, double &distance) const
                {
                    int best = -1;
                    distance = std::numeric_limits<double>::infinity();
                    for (std::size_t s = 0; s < seeds_.size(); ++s)
                    {
                        const double d = seedDistance(seeds_[s], x, nullptr);
                        if (d < distance)
                        {
                            distance = d;
                            best = static_cast<int>(s);
                        }
                    }
                    return best;
                }

                void nodePoint(const int *m, double *x) const
                {
                    for (int k = 0; k < Dim; ++k)
                    {
                        x[k] = grid_.coordinate(static_cast<unsigned int>(k), m[k]);
                    }
                }

                /** \brief The factorisation at one node: the nearest seed, the node's point x, U0(x) and grad U0(x);
                    factor is false where the factorisation does not apply. */
                struct NodeFactor
                {
                    bool factor{false};
                    const GridField::Seed *seed{nullptr};
                    double x[Dim] = {};
                    double F0{0.0};
                    Vec G0 = Vec::Zero();
                };

                /** \brief The upwind neighbour of one offset: its value, side and node index. */
                struct Upwind
                {
                    double best;
                    int sign;
                    std::size_t index;
                };

                NodeFactor factorAt(const int *m) const
                {
                    NodeFactor f;
                    if (factorised_)
                    {
                        nodePoint(m, f.x);
                        double dist;
                        f.seed = &seeds_[seeds_.size() == 1 ? 0 : static_cast<std::size_t>(nearestSeed(f.x, dist))];
                        f.F0 = seedDistance(*f.seed, f.x, &f.G0);
                        f.factor = options_.factorisation == Factorisation::FULL ||
                                   f.F0 - f.seed->value <= options_.factorisationRadius;
                    }
                    return f;
                }

                /** \brief The upwind side of offset \p id at an interior node: the accepted neighbour of least
                    value, ties to +e; false when neither is accepted. */
                bool upwindInterior(std::size_t node, std::uint8_t id, Upwind &w) const
                {
                    constexpr double INF = std::numeric_limits<double>::infinity();
                    const std::ptrdiff_t lo = lin_[id];
                    const std::size_t ip = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(node) + lo);
                    const std::size_t im = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(node) - lo);
                    const double up = state_[ip] == ACCEPTED ? u_[ip] : INF;
                    const double um = state_[im] == ACCEPTED ? u_[im] : INF;
                    if (up <= um)
                    {
                        if (!(up < INF))
                        {
                            return false;
                        }
                        w = {up, 1, ip};
                    }
                    else
                    {
                        w = {um, -1, im};
                    }
                    return true;
                }

                /** \brief upwindInterior() near the box's edge: neighbours wrapped on periodic axes, ghost values
                    (ghost()) outside bounded ones. */
                bool upwindNearEdge(const int *m, std::uint8_t id, Upwind &w) const
                {
                    w = {std::numeric_limits<double>::infinity(), 0, 0};
                    const Stencil::Offset &o = table_[id];
                    for (int sign = 1; sign >= -1; sign -= 2)
                    {
                        std::size_t i1;
                        double v1;
                        int tmp[Dim];
                        if (shift(m, o, sign, tmp, i1))
                        {
                            if (state_[i1] != ACCEPTED)
                            {
                                continue;
                            }
                            v1 = u_[i1];
                        }
                        else if (!ghost(m, o, sign, i1, v1))
                        {
                            continue;
                        }
                        if (v1 < w.best)
                        {
                            w = {v1, sign, i1};
                        }
                    }
                    return w.sign != 0;
                }

                /** \brief The term of offset \p id from its upwind neighbour \p w: the factorisation's correction
                    (on that side only), then the second-order value where the next neighbour is accepted and not
                    larger; \p c receives 1 or 3/2 and the result is the term's value. */
                double termValue(std::size_t node, const int *m, bool fast, std::uint8_t id, const NodeFactor &f,
                                 Upwind &w, double &c) const
                {
                    const Stencil::Offset &o = table_[id];
                    double bestF1 = 0.0, he = 0.0;
                    if (f.factor)
                    {
                        // Neighbour coordinates from x directly: seedDistance() wraps periodic differences.
                        double x1[Dim];
                        for (int k = 0; k < Dim; ++k)
                        {
                            he += f.G0[k] * h_[k] * o[k];
                            x1[k] = f.x[k] + w.sign * h_[k] * o[k];
                        }
                        bestF1 = seedDistance(*f.seed, x1, nullptr);
                        w.best += f.F0 - bestF1 + w.sign * he;
                    }
                    c = 1.0;
                    double v = w.best;
                    if (second_)
                    {
                        std::size_t i2;
                        if (neighbour(node, m, fast, id, 2 * w.sign, i2) && state_[i2] == ACCEPTED &&
                            u_[i2] <= u_[w.index])
                        {
                            v = (4.0 * u_[w.index] - u_[i2]) / 3.0;
                            if (f.factor)
                            {
                                double x2[Dim];
                                for (int k = 0; k < Dim; ++k)
                                {
                                    x2[k] = f.x[k] + 2 * w.sign * h_[k] * o[k];
                                }
                                const double F2 = seedDistance(*f.seed, x2, nullptr);
                                v += (3.0 * f.F0 - 4.0 * bestF1 + F2) / 3.0 + (2.0 / 3.0) * w.sign * he;
                            }
                            c = 1.5;
                        }
                    }
                    return v;
                }

                /** \brief The candidate terms at node \p node (per-axis indices \p m): for each stencil offset
                    the upwind accepted neighbour, with the second-order and factorisation corrections.
                    Returns the number of terms written to \p terms. \p knownInterior: see update(). */
                int collect(std::size_t node, const int *m, Term<Dim> *terms, bool knownInterior = false) const
                {
                    const float *rho = rho_ + node * K;
                    const std::uint8_t *ids = ids_ + node * K;
                    const NodeFactor f = factorAt(m);
                    int count = 0;
                    const bool fast = knownInterior || interior(m, fastCells_);
                    for (int t = 0; t < K; ++t)
                    {
                        const float r = rho[t];
                        if (!(r > 0.0f))
                        {
                            continue;
                        }
                        const std::uint8_t id = ids[t];
                        Upwind w;
                        if (!(fast ? upwindInterior(node, id, w) : upwindNearEdge(m, id, w)))
                        {
                            continue;
                        }
                        double c;
                        const double v = termValue(node, m, fast, id, f, w, c);
                        Term<Dim> &term = terms[count++];
                        term.w = static_cast<double>(r) * c * c;
                        term.rhoC = static_cast<double>(r) * c;
                        term.v = v;
                        term.sign = w.sign;
                        term.offset = id;
                    }
                    return count;
                }

                /** \brief Solves sum_j w_j (u - v_j)_+^2 = 1 in closed form over the active terms (taken in
                    increasing v). +infinity when there is no term. */
                static double solve(const Term<Dim> *terms, int count)
                {
                    double v[K], w[K];
                    for (int i = 0; i < count; ++i)
                    {
                        int j = i;
                        for (; j > 0 && terms[i].v < v[j - 1]; --j)
                        {
                            v[j] = v[j - 1];
                            w[j] = w[j - 1];
                        }
                        v[j] = terms[i].v;
                        w[j] = terms[i].w;
                    }
                    double a = 0.0, b = 0.0, c = 0.0, u = std::numeric_limits<double>::infinity();
                    for (int j = 0; j < count; ++j)
                    {
                        if (j > 0 && u <= v[j])
                        {
                            break;
                        }
                        a += w[j];
                        b += w[j] * v[j];
                        c += w[j] * v[j] * v[j];
                        const double disc = b * b - a * (c - 1.0);
                        u = (b + std::sqrt(std::max(0.0, disc))) / a;
                    }
                    return u;
                }

                /** \brief The scheme's value at a node from its accepted neighbours; \p knownInterior: the
                    caller knows interior(m, fastCells()) holds. */
                double update(std::size_t node, const int *m, bool knownInterior = false) const
                {
                    Term<Dim> terms[K];
                    const int count = collect(node, m, terms, knownInterior);
                    return solve(terms, count);
                }

                /** \brief The scheme's upwind gradient at a solved node of value \p u: with the active terms
                    (v_j < u), W = D' g' = -sum_j rho_j c_j (u - v_j) sign_j e_j in grid units, so that
                    g' = D'^-1 W and grad U = H^-1 g' (Eq. (4) of the KEF paper: the flow M^-1 grad U = H W).
                    Returns false when no term is active. */
                bool gradient(std::size_t node, const int *m, double u, Vec &gradient) const
                {
                    Term<Dim> terms[K];
                    const int count = collect(node, m, terms);
                    Vec W = Vec::Zero();
                    bool any = false;
                    for (int j = 0; j < count; ++j)
                    {
                        if (terms[j].v < u)
                        {
                            const Stencil::Offset &o = stencil_.offsets()[terms[j].offset];
                            for (int k = 0; k < Dim; ++k)
                            {
                                W[k] -= terms[j].rhoC * (u - terms[j].v) * terms[j].sign * o[k];
                            }
                            any = true;
                        }
                    }
                    if (!any)
                    {
                        return false;
                    }
                    Eigen::Matrix<double, Dim, Dim> Dp = Eigen::Matrix<double, Dim, Dim>::Zero();
                    const float *rho = stencil_.weights(node);
                    const std::uint8_t *ids = stencil_.offsetIds(node);
                    for (int t = 0; t < K; ++t)
                    {
                        if (!(rho[t] > 0.0f))
                        {
                            continue;
                        }
                        Vec e;
                        for (int k = 0; k < Dim; ++k)
                        {
                            e[k] = stencil_.offsets()[ids[t]][k];
                        }
                        Dp += static_cast<double>(rho[t]) * e * e.transpose();
                    }
                    const Vec gp = Dp.inverse() * W;
                    for (int k = 0; k < Dim; ++k)
                    {
                        gradient[k] = gp[k] / h_[k];
                    }
                    return gradient.allFinite();
                }

                const Grid &grid() const { return grid_; }

                /** \brief The margin, in cells, of interior() that lets collect() find every neighbour (up to
                    x +/- 2 e at second order) by a linear offset. */
                int fastCells() const { return fastCells_; }

            private:
                const Grid &grid_;
                const Stencil &stencil_;
                const double *u_;
                const std::uint8_t *state_;
                const std::vector<GridField::Seed> &seeds_;
                const FastMarchingOptions &options_;
                int n_[Dim];
                std::size_t stride_[Dim];
                bool periodic_[Dim];
                double h_[Dim];
                // Hot-path copies (raw pointers into the stencil, flags of the options).
                const float *rho_;
                const std::uint8_t *ids_;
                const Stencil::Offset *table_;
                bool second_;
                bool factorised_;
                int fastCells_;
                std::ptrdiff_t lin_[Stencil::NO_OFFSET];  // first offsets().size() entries set
            };
        }  // namespace detail
    }      // namespace field
}  // namespace ompl_kef

#endif
