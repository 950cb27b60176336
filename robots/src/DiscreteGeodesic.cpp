/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            constexpr double SIMPSON_END = 1.0 / 6.0;
            constexpr double SIMPSON_MID = 4.0 / 6.0;
            /** Armijo sufficient-decrease constant of the line search. */
            constexpr double ARMIJO = 1e-4;
            /** Most step halvings of one line search. */
            constexpr unsigned int MAX_BACKTRACKS = 40;
            /** Halvings of a rejected point's step before it stays where it is for that iteration. */
            constexpr unsigned int MAX_POINT_HALVINGS = 6;
            /** Accepted steps over which the energy decrease is measured for the convergence test. */
            constexpr std::size_t ENERGY_WINDOW = 5;
            /** Iterations after which points held by a constraint are released. */
            constexpr unsigned int RELEASE_PERIOD = 10;

            void checkPoints(const RobotModel &model, const JointPath &path, const std::string &what)
            {
                if (path.size() < 2)
                {
                    throw Exception(what, "has " + std::to_string(path.size()) + " points; expected at least 2");
                }
                const auto n = static_cast<Eigen::Index>(model.dimension());
                for (std::size_t i = 0; i < path.size(); ++i)
                {
                    if (path[i].size() != n)
                    {
                        throw Exception(what, "point " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                                                  " entries; expected " + std::to_string(n) + " (robot '" +
                                                  model.name() + "')");
                    }
                }
            }

            Eigen::MatrixXd toMatrix(const JointPath &path)
            {
                Eigen::MatrixXd X(path.front().size(), static_cast<Eigen::Index>(path.size()));
                for (std::size_t j = 0; j < path.size(); ++j)
                {
                    X.col(static_cast<Eigen::Index>(j)) = path[j];
                }
                return X;
            }

            JointPath toPath(const Eigen::MatrixXd &X)
            {
                JointPath path(static_cast<std::size_t>(X.cols()));
                for (Eigen::Index j = 0; j < X.cols(); ++j)
                {
                    path[static_cast<std::size_t>(j)] = X.col(j);
                }
                return path;
            }

            /** Scratch of the energy evaluation. */
            struct EnergyWork
            {
                Eigen::MatrixXd dq;                // n x N segment differences
                Eigen::MatrixXd md;                // n x N: Mbar_i dq_i
                std::vector<Eigen::MatrixXd> bar;  // N blocks Mbar_i (with a gradient only)
                Eigen::VectorXd q;
                Eigen::VectorXd v;
            };

            /** dq^T (dM/dq_k)(q) dq for every k, halved: dT/dq_k at velocity dq, from the robot's O(n)
                kinetic-energy pass (no dM matrices). Returns data.kineticEnergyGradient; leaves data.M undefined. */
            const Eigen::VectorXd &halfMetricDerivative(const RobotModel &model, RobotData &data,
                                                        const Eigen::VectorXd &q,
                                                        const Eigen::Ref<const Eigen::VectorXd> &dq)
            {
                computeKineticEnergyDerivatives(model, data, q, dq);
                return data.kineticEnergyGradient;
            }

            double energyOf(const RobotModel &model, RobotData &data, const Eigen::MatrixXd &X, Eigen::MatrixXd *G,
                            EnergyWork &w)
            {
                if (!X.allFinite())
                {
                    return std::numeric_limits<double>::infinity();
                }
                const Eigen::Index n = X.rows();
                const Eigen::Index N = X.cols() - 1;
                const double scale = static_cast<double>(N);
                w.dq.resize(n, N);
                w.md.setZero(n, N);
                for (Eigen::Index i = 0; i < N; ++i)
                {
                    w.dq.col(i) = X.col(i + 1) - X.col(i);
                }
                if (G != nullptr)
                {
                    G->setZero(n, N + 1);
                    w.bar.resize(static_cast<std::size_t>(N));
                    for (auto &b : w.bar)
                    {
                        b.setZero(n, n);
                    }
                }
                double energy = 0.0;
                // Nodes: M(q_j) enters the segments on both sides with Simpson weight 1/6.
                for (Eigen::Index j = 0; j <= N; ++j)
                {
                    w.q = X.col(j);
                    computeMassMatrix(model, data, w.q);
                    for (Eigen::Index i : {j - 1, j})
                    {
                        if (i < 0 || i >= N)
                        {
                            continue;
                        }
                        const Eigen::VectorXd d = w.dq.col(i);
                        w.v.noalias() = data.M * d;
                        w.md.col(i) += SIMPSON_END * w.v;
                        energy += scale * SIMPSON_END * d.dot(w.v);
                        if (G != nullptr)
                        {
                            w.bar[static_cast<std::size_t>(i)] += SIMPSON_END * data.M;
                        }
                    }
                    if (G != nullptr)
                    {
                        // After M's uses: the kinetic-energy pass leaves data.M undefined.
                        for (Eigen::Index i : {j - 1, j})
                        {
                            if (i >= 0 && i < N)
                            {
                                G->col(j) +=
                                    (2.0 * scale * SIMPSON_END) * halfMetricDerivative(model, data, w.q, w.dq.col(i));
                            }
                        }
                    }
                }
                // Midpoints: weight 4/6; d m_i / d q_i = d m_i / d q_{i+1} = 1/2.
                for (Eigen::Index i = 0; i < N; ++i)
                {
                    w.q = 0.5 * (X.col(i) + X.col(i + 1));
                    computeMassMatrix(model, data, w.q);
                    const Eigen::VectorXd d = w.dq.col(i);
                    w.v.noalias() = data.M * d;
                    w.md.col(i) += SIMPSON_MID * w.v;
                    energy += scale * SIMPSON_MID * d.dot(w.v);
                    if (G != nullptr)
                    {
                        w.bar[static_cast<std::size_t>(i)] += SIMPSON_MID * data.M;
                        // Both ends move the midpoint by half: 1/2 of d^T dM_k d to each.
                        const Eigen::VectorXd &half = halfMetricDerivative(model, data, w.q, d);
                        G->col(i) += (scale * SIMPSON_MID) * half;
                        G->col(i + 1) += (scale * SIMPSON_MID) * half;
                    }
                }
                if (G != nullptr)
                {
                    // Through dq_i = q_{i+1} - q_i: d/dq_{i+1} (N dq^T Mbar dq) = 2 N Mbar dq.
                    for (Eigen::Index i = 0; i < N; ++i)
                    {
                        G->col(i + 1) += 2.0 * scale * w.md.col(i);
                        G->col(i) -= 2.0 * scale * w.md.col(i);
                    }
                }
                return energy;
            }

            /** The block-tridiagonal part of the energy's Hessian over the interior points, without the dM
                terms: diagonal blocks 2N (Mbar_{j-1} + Mbar_j), off-diagonal -2N Mbar_j (a Laplacian weighted by
                the metric; SPD). Its inverse is the L-BFGS initial matrix, so that the metric's conditioning
                (lambda_max / lambda_min about 700 for the Franka) does not slow the iteration. */
            class Preconditioner
            {
            public:
                /** Factors the matrix of the blocks \p bar (block Thomas algorithm). */
                void factor(const std::vector<Eigen::MatrixXd> &bar, const std::vector<char> &held)
                {
                    const std::size_t N = bar.size();
                    const double scale = 2.0 * static_cast<double>(N);
                    pivots_.resize(N);
                    upper_.resize(N);
                    for (std::size_t j = 1; j < N; ++j)
                    {
                        // A held point is a fixed end: identity block, no coupling.
                        Eigen::MatrixXd B = held[j] ? Eigen::MatrixXd::Identity(bar[j].rows(), bar[j].cols())
                                                    : Eigen::MatrixXd(scale * (bar[j - 1] + bar[j]));
                        // Coupling of j with j + 1 (and, symmetric, of j + 1 with j).
                        upper_[j] = held[j] || held[j + 1] ? Eigen::MatrixXd::Zero(bar[j].rows(), bar[j].cols())
                                                           : Eigen::MatrixXd(-scale * bar[j]);
                        if (j > 1)
                        {
                            // B_j - A_j B'_{j-1}^{-1} C_{j-1}, A_j = C_{j-1} = upper_[j-1].
                            B -= upper_[j - 1] * pivots_[j - 1].solve(upper_[j - 1]);
                        }
                        pivots_[j].compute(B);
                    }
                }

                /** z = P^{-1} r on the interior columns (end columns of z are zero). */
                void apply(const Eigen::MatrixXd &r, Eigen::MatrixXd &z) const
                {
                    const auto N = static_cast<Eigen::Index>(pivots_.size());
                    z.setZero(r.rows(), r.cols());
                    for (Eigen::Index j = 1; j < N; ++j)
                    {
                        z.col(j) = r.col(j);
                        if (j > 1)
                        {
                            const auto u = static_cast<std::size_t>(j - 1);
                            z.col(j) -= upper_[u] * pivots_[u].solve(z.col(j - 1));
                        }
                    }
                    for (Eigen::Index j = N - 1; j >= 1; --j)
                    {
                        Eigen::VectorXd rhs = z.col(j);
                        if (j + 1 < N)
                        {
                            rhs -= upper_[static_cast<std::size_t>(j)] * z.col(j + 1);
                        }
                        z.col(j) = pivots_[static_cast<std::size_t>(j)].solve(rhs);
                    }
                }

            private:
                std::vector<Eigen::LLT<Eigen::MatrixXd>> pivots_;
                std::vector<Eigen::MatrixXd> upper_;
            };

            /** Two-loop recursion: D = -H G with the stored pairs (oldest first) and H0 = P^{-1}. */
            void lbfgsDirection(const std::deque<Eigen::MatrixXd> &S, const std::deque<Eigen::MatrixXd> &Y,
                                const std::deque<double> &rho, const Eigen::MatrixXd &G,
                                const Preconditioner &preconditioner, Eigen::MatrixXd &D)
            {
                Eigen::MatrixXd q = G;
                std::vector<double> alpha(S.size());
                for (std::size_t k = S.size(); k-- > 0;)
                {
                    alpha[k] = rho[k] * S[k].cwiseProduct(q).sum();
                    q -= alpha[k] * Y[k];
                }
                preconditioner.apply(q, D);
                for (std::size_t k = 0; k < S.size(); ++k)
                {
                    const double beta = rho[k] * Y[k].cwiseProduct(D).sum();
                    D += (alpha[k] - beta) * S[k];
                }
                D = -D;
            }

            class Optimizer
            {
            public:
                Optimizer(const RobotModel &model, RobotData &data, const DiscreteGeodesicOptions &options,
                          const DiscreteGeodesicConstraints &constraints, std::chrono::steady_clock::time_point start)
                    : model_(model), data_(data), options_(options), constraints_(constraints), start_(start)
                {
                }

                /** Runs L-BFGS on the interior columns of X. Returns whether a convergence test was met.
                    Points that a constraint held back in an accepted step are held fixed (like end points) while
                    the rest relaxes; they are released when the rest has converged, every RELEASE_PERIOD
                    iterations, or when no step is found, so that they can slide along what blocked them. */
                bool run(Eigen::MatrixXd &X, unsigned int &iterations)
                {
                    const Eigen::Index N = X.cols() - 1;
                    if (N < 2)
                    {
                        return true;
                    }
                    double length = 0.0;
                    for (Eigen::Index i = 0; i < N; ++i)
                    {
                        length += (X.col(i + 1) - X.col(i)).norm();
                    }
                    Eigen::MatrixXd G, GT, D, T, Gp;
                    double f = evaluate(X, G, work_);
                    std::deque<Eigen::MatrixXd> S, Y;
                    std::deque<double> rho;
                    std::deque<double> history{f};
                    held_.assign(static_cast<std::size_t>(N + 1), 0);
                    bool anyHeld = false;
                    unsigned int sinceRelease = 0;
                    double releasedAt = std::numeric_limits<double>::infinity();
                    auto restart = [&]()
                    {
                        S.clear();
                        Y.clear();
                        rho.clear();
                        history.assign(1, f);
                    };
                    auto release = [&]()
                    {
                        std::fill(held_.begin(), held_.end(), 0);
                        anyHeld = false;
                        sinceRelease = 0;
                        releasedAt = f;
                        restart();
                    };
                    for (unsigned int it = 0; it < options_.maxIterations; ++it)
                    {
                        if (outOfTime())
                        {
                            return false;
                        }
                        if (anyHeld && ++sinceRelease >= RELEASE_PERIOD)
                        {
                            release();
                        }
                        // Projected gradient: a joint at its bound whose descent leads out of the box is held,
                        // and so are the points a constraint holds.
                        Gp = G;
                        holdActive(X, G, Gp);
                        const double gmax = Gp.cwiseAbs().maxCoeff();
                        if (gmax * length <= options_.gradientTolerance * f || gmax == 0.0)
                        {
                            if (!anyHeld)
                            {
                                return true;
                            }
                            release();
                            continue;
                        }
                        preconditioner_.factor(work_.bar, held_);
                        lbfgsDirection(S, Y, rho, Gp, preconditioner_, D);
                        holdActive(X, G, D);
                        if (D.cwiseProduct(Gp).sum() >= 0.0)
                        {
                            if (S.empty() && !anyHeld)
                            {
                                return true;  // not a descent direction even with the preconditioner alone
                            }
                            release();
                            continue;
                        }
                        double t = 1.0;
                        bool accepted = false;
                        double fT = f;
                        for (unsigned int b = 0; b < MAX_BACKTRACKS && !accepted; ++b, t *= 0.5)
                        {
                            T = X + t * D;
                            project(X, T);
                            const double slope = G.cwiseProduct(T - X).sum();
                            if ((T - X).cwiseAbs().maxCoeff() == 0.0)
                            {
                                continue;  // every moved point was held back: a shorter step may pass
                            }
                            fT = evaluate(T, GT, trial_);
                            accepted = std::isfinite(fT) && fT <= f + ARMIJO * std::min(slope, 0.0) && fT < f;
                        }
                        ++iterations;
                        if (!accepted)
                        {
                            if (S.empty() && !anyHeld)
                            {
                                return true;  // no descent possible within the constraints: a stationary point
                            }
                            release();
                            continue;
                        }
                        const bool blocked = std::find(blocked_.begin(), blocked_.end(), 1) != blocked_.end();
                        if (blocked)
                        {
                            // A constraint bent the step: hold the points it held back, and the curvature pairs
                            // and decrease history restart (they described another problem).
                            for (std::size_t k = 0; k < blocked_.size(); ++k)
                            {
                                held_[k] = held_[k] || blocked_[k];
                            }
                            anyHeld = true;
                        }
                        Eigen::MatrixXd s = T - X;
                        Eigen::MatrixXd y = GT - G;
                        X.swap(T);
                        G.swap(GT);
                        std::swap(work_, trial_);
                        f = fT;
                        if (blocked)
                        {
                            restart();
                            continue;
                        }
                        const double sy = s.cwiseProduct(y).sum();
                        if (sy > 1e-12 * s.norm() * y.norm())
                        {
                            S.push_back(std::move(s));
                            Y.push_back(std::move(y));
                            rho.push_back(1.0 / sy);
                            if (S.size() > std::max(1u, options_.memory))
                            {
                                S.pop_front();
                                Y.pop_front();
                                rho.pop_front();
                            }
                        }
                        history.push_back(f);
                        if (history.size() > ENERGY_WINDOW)
                        {
                            history.pop_front();
                            if (history.front() - f <= options_.energyTolerance * f)
                            {
                                // Converged with the held points fixed: release them, unless the last release
                                // gained nothing.
                                if (!anyHeld || releasedAt - f <= options_.energyTolerance * f)
                                {
                                    return true;
                                }
                                release();
                            }
                        }
                    }
                    return false;
                }

                double evaluate(const Eigen::MatrixXd &X, Eigen::MatrixXd &G, EnergyWork &work)
                {
                    const double f = energyOf(model_, data_, X, &G, work);
                    G.col(0).setZero();
                    G.col(G.cols() - 1).setZero();
                    return f;
                }

            private:
                /** Zeroes the entries of \p Z where X is at a bound of a bounded joint and -G points out. */
                void holdActive(const Eigen::MatrixXd &X, const Eigen::MatrixXd &G, Eigen::MatrixXd &Z) const
                {
                    for (std::size_t j = 0; j < held_.size(); ++j)
                    {
                        if (held_[j])
                        {
                            Z.col(static_cast<Eigen::Index>(j)).setZero();
                        }
                    }
                    if (!options_.respectBounds)
                    {
                        return;
                    }
                    for (Eigen::Index k = 0; k < X.rows(); ++k)
                    {
                        if (model_.isContinuous(static_cast<unsigned int>(k)))
                        {
                            continue;
                        }
                        const double lo = model_.lowerBounds()[k];
                        const double hi = model_.upperBounds()[k];
                        for (Eigen::Index j = 1; j + 1 < X.cols(); ++j)
                        {
                            if ((X(k, j) <= lo && G(k, j) > 0.0) || (X(k, j) >= hi && G(k, j) < 0.0))
                            {
                                Z(k, j) = 0.0;
                            }
                        }
                    }
                }

                bool outOfTime() const
                {
                    if (options_.timeLimit <= 0.0)
                    {
                        return false;
                    }
                    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
                    return elapsed.count() >= options_.timeLimit;
                }

                /** Bounds, then the constraints: rejected points are pulled back towards X, then left at X. */
                void project(const Eigen::MatrixXd &X, Eigen::MatrixXd &T)
                {
                    const Eigen::Index N = T.cols() - 1;
                    blocked_.assign(static_cast<std::size_t>(N + 1), 0);
                    T.col(0) = X.col(0);
                    T.col(N) = X.col(N);
                    if (options_.respectBounds)
                    {
                        for (Eigen::Index k = 0; k < T.rows(); ++k)
                        {
                            if (model_.isContinuous(static_cast<unsigned int>(k)))
                            {
                                continue;
                            }
                            const double lo = model_.lowerBounds()[k];
                            const double hi = model_.upperBounds()[k];
                            for (Eigen::Index j = 1; j < N; ++j)
                            {
                                T(k, j) = std::min(hi, std::max(lo, T(k, j)));
                            }
                        }
                    }
                    if (!constraints_.stateValid && !constraints_.motionValid)
                    {
                        return;
                    }
                    const auto points = static_cast<std::size_t>(N + 1);
                    std::vector<char> dirty(points, 0);
                    std::vector<unsigned int> halvings(points, 0);
                    for (Eigen::Index j = 1; j < N; ++j)
                    {
                        dirty[static_cast<std::size_t>(j)] = (T.col(j) - X.col(j)).cwiseAbs().maxCoeff() > 0.0;
                    }
                    std::vector<char> bad(points, 0);
                    while (true)
                    {
                        bool anyBad = false;
                        std::fill(bad.begin(), bad.end(), 0);
                        for (std::size_t j = 1; j + 1 < points; ++j)
                        {
                            if (dirty[j] && constraints_.stateValid &&
                                !constraints_.stateValid(Eigen::VectorXd(T.col(static_cast<Eigen::Index>(j)))))
                            {
                                bad[j] = 1;
                                anyBad = true;
                            }
                        }
                        if (constraints_.motionValid)
                        {
                            for (std::size_t i = 0; i + 1 < points; ++i)
                            {
                                if ((!dirty[i] && !dirty[i + 1]) || bad[i] || bad[i + 1])
                                {
                                    continue;
                                }
                                const auto a = static_cast<Eigen::Index>(i);
                                if (!constraints_.motionValid(Eigen::VectorXd(T.col(a)), Eigen::VectorXd(T.col(a + 1))))
                                {
                                    // Blame the moved end points (one of them moved).
                                    for (std::size_t j : {i, i + 1})
                                    {
                                        if (j > 0 && j + 1 < points &&
                                            (T.col(static_cast<Eigen::Index>(j)) - X.col(static_cast<Eigen::Index>(j)))
                                                    .cwiseAbs()
                                                    .maxCoeff() > 0.0)
                                        {
                                            bad[j] = 1;
                                            anyBad = true;
                                        }
                                    }
                                }
                            }
                        }
                        if (!anyBad)
                        {
                            return;
                        }
                        std::fill(dirty.begin(), dirty.end(), 0);
                        for (std::size_t j = 1; j + 1 < points; ++j)
                        {
                            if (!bad[j])
                            {
                                continue;
                            }
                            blocked_[j] = 1;
                            const auto c = static_cast<Eigen::Index>(j);
                            if (++halvings[j] > MAX_POINT_HALVINGS)
                            {
                                T.col(c) = X.col(c);
                            }
                            else
                            {
                                T.col(c) = X.col(c) + 0.5 * (T.col(c) - X.col(c));
                            }
                            dirty[j] = 1;
                        }
                    }
                }

                const RobotModel &model_;
                RobotData &data_;
                const DiscreteGeodesicOptions &options_;
                const DiscreteGeodesicConstraints &constraints_;
                std::chrono::steady_clock::time_point start_;
                EnergyWork work_;            // of the current iterate
                EnergyWork trial_;           // of the line search's trial
                std::vector<char> held_;     // points held fixed after a constraint held them back
                std::vector<char> blocked_;  // points project() held back in the last trial
                Preconditioner preconditioner_;
            };

            /** Inserts the midpoint of every segment (with constraints: only where the halves are accepted). */
            Eigen::MatrixXd halve(const Eigen::MatrixXd &X, const DiscreteGeodesicConstraints &constraints)
            {
                std::vector<Eigen::VectorXd> points;
                points.reserve(static_cast<std::size_t>(2 * X.cols()));
                for (Eigen::Index i = 0; i + 1 < X.cols(); ++i)
                {
                    points.emplace_back(X.col(i));
                    const Eigen::VectorXd a = X.col(i);
                    const Eigen::VectorXd b = X.col(i + 1);
                    const Eigen::VectorXd m = 0.5 * (a + b);
                    bool ok = !constraints.stateValid || constraints.stateValid(m);
                    ok = ok &&
                         (!constraints.motionValid || (constraints.motionValid(a, m) && constraints.motionValid(m, b)));
                    if (ok)
                    {
                        points.push_back(m);
                    }
                }
                points.emplace_back(X.col(X.cols() - 1));
                return toMatrix(points);
            }
        }  // namespace

        double discretePathEnergy(const RobotModel &model, RobotData &data, const JointPath &path,
                                  Eigen::MatrixXd *gradient)
        {
            checkPoints(model, path, "discrete path energy: path");
            model.checkData(data);
            EnergyWork work;
            return energyOf(model, data, toMatrix(path), gradient, work);
        }

        JointPath subdividePath(const JointPath &path, double maxSegmentLength)
        {
            if (!(maxSegmentLength > 0.0) || !std::isfinite(maxSegmentLength))
            {
                throw Exception("subdividePath", "the longest segment is " + std::to_string(maxSegmentLength) +
                                                     "; expected a finite positive length");
            }
            JointPath out;
            if (path.empty())
            {
                return out;
            }
            out.push_back(path.front());
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                const Eigen::VectorXd d = path[i] - path[i - 1];
                const double pieces = std::max(1.0, std::ceil(d.norm() / maxSegmentLength - 1e-9));
                const auto count = static_cast<unsigned int>(std::min(pieces, 1e6));
                for (unsigned int p = 1; p < count; ++p)
                {
                    out.push_back(path[i - 1] + (static_cast<double>(p) / count) * d);
                }
                out.push_back(path[i]);
            }
            return out;
        }

        DiscreteGeodesicResult minimizeDiscreteGeodesic(const RobotModel &model, const JointPath &initial,
                                                        const DiscreteGeodesicOptions &options,
                                                        const DiscreteGeodesicConstraints &constraints)
        {
            const auto start = std::chrono::steady_clock::now();
            checkPoints(model, initial, "discrete geodesic: initial path");
            for (std::size_t i = 0; i < initial.size(); ++i)
            {
                if (!initial[i].allFinite())
                {
                    throw Exception("discrete geodesic: initial path",
                                    "point " + std::to_string(i) + " is not finite; expected finite joint values");
                }
                if (constraints.stateValid && !constraints.stateValid(initial[i]))
                {
                    throw Exception("discrete geodesic: initial path",
                                    "point " + std::to_string(i) + " violates the constraints; expected a valid path");
                }
                if (i > 0 && constraints.motionValid && !constraints.motionValid(initial[i - 1], initial[i]))
                {
                    throw Exception("discrete geodesic: initial path", "segment " + std::to_string(i - 1) + "-" +
                                                                           std::to_string(i) +
                                                                           " violates the constraints; expected a "
                                                                           "valid path");
                }
            }
            auto data = model.createData();
            DiscreteGeodesicResult result;
            result.initialMetricLength = pathMetricLength(model, *data, initial, options.quadrature);

            const double euclidean = pathEuclideanLength(initial);
            JointPath path = options.segments > 0 && euclidean > 0.0
                                 ? subdividePath(initial, euclidean / static_cast<double>(options.segments))
                                 : initial;
            Eigen::MatrixXd X = toMatrix(path);
            Optimizer optimizer(model, *data, options, constraints, start);
            for (unsigned int level = 0; level <= options.subdivisions; ++level)
            {
                if (level > 0)
                {
                    X = halve(X, constraints);
                }
                result.converged = optimizer.run(X, result.iterations);
                const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
                if (options.timeLimit > 0.0 && elapsed.count() >= options.timeLimit)
                {
                    break;
                }
            }
            result.path = toPath(X);
            result.metricLength = pathMetricLength(model, *data, result.path, options.quadrature);
            if (!(result.metricLength <= result.initialMetricLength))
            {
                result.path = initial;
                result.metricLength = result.initialMetricLength;
            }
            EnergyWork work;
            result.energy = energyOf(model, *data, toMatrix(result.path), nullptr, work);
            const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
            result.time = elapsed.count();
            return result;
        }
    }  // namespace robots
}  // namespace ompl_kef
