/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/util/Exception.h>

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
                    throw util::Exception(what, "has " + std::to_string(path.size()) + " points; expected at least 2");
                }
                const auto n = static_cast<Eigen::Index>(model.dimension());
                for (std::size_t i = 0; i < path.size(); ++i)
                {
                    if (path[i].size() != n)
                    {
                        throw util::Exception(what, "point " + std::to_string(i) + " has " +
                                                        std::to_string(path[i].size()) + " entries; expected " +
                                                        std::to_string(n) + " (robot '" + model.name() + "')");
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

            /** Sizes the scratch and the gradient for the N + 1 columns of \p X and fills the segment differences
                w.dq; zeroes w.md and, with a gradient, \p G and the blocks w.bar. */
            void prepareEnergy(const Eigen::MatrixXd &X, Eigen::MatrixXd *G, EnergyWork &w)
            {
                const Eigen::Index n = X.rows();
                const Eigen::Index N = X.cols() - 1;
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
            }

            /** Adds segment \p i's Simpson term of weight \p weight at the mass matrix in data.M: M dq_i to w.md, the
                energy dq_i^T M dq_i times \p scale to \p energy and, \p withGradient, M to the block w.bar[i]. */
            void addSegmentTerm(const RobotData &data, Eigen::Index i, double weight, bool withGradient, EnergyWork &w,
                                double scale, double &energy)
            {
                const Eigen::VectorXd d = w.dq.col(i);
                w.v.noalias() = data.M * d;
                w.md.col(i) += weight * w.v;
                energy += scale * weight * d.dot(w.v);
                if (withGradient)
                {
                    w.bar[static_cast<std::size_t>(i)] += weight * data.M;
                }
            }

            /** Adds the node terms to \p energy (and to \p G and w.bar): M(q_j) enters the segments on both
                sides with Simpson weight 1/6. */
            void addNodeTerms(const RobotModel &model, RobotData &data, const Eigen::MatrixXd &X, Eigen::MatrixXd *G,
                              EnergyWork &w, double scale, double &energy)
            {
                const Eigen::Index N = X.cols() - 1;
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
                        addSegmentTerm(data, i, SIMPSON_END, G != nullptr, w, scale, energy);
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
            }

            /** Adds the midpoint terms to \p energy (and to \p G and w.bar): weight 4/6; d m_i / d q_i =
                d m_i / d q_{i+1} = 1/2. */
            void addMidpointTerms(const RobotModel &model, RobotData &data, const Eigen::MatrixXd &X,
                                  Eigen::MatrixXd *G, EnergyWork &w, double scale, double &energy)
            {
                const Eigen::Index N = X.cols() - 1;
                for (Eigen::Index i = 0; i < N; ++i)
                {
                    w.q = 0.5 * (X.col(i) + X.col(i + 1));
                    computeMassMatrix(model, data, w.q);
                    addSegmentTerm(data, i, SIMPSON_MID, G != nullptr, w, scale, energy);
                    if (G != nullptr)
                    {
                        // Both ends move the midpoint by half: 1/2 of d^T dM_k d to each.
                        const Eigen::VectorXd &half = halfMetricDerivative(model, data, w.q, w.dq.col(i));
                        G->col(i) += (scale * SIMPSON_MID) * half;
                        G->col(i + 1) += (scale * SIMPSON_MID) * half;
                    }
                }
            }

            double energyOf(const RobotModel &model, RobotData &data, const Eigen::MatrixXd &X, Eigen::MatrixXd *G,
                            EnergyWork &w)
            {
                if (!X.allFinite())
                {
                    return std::numeric_limits<double>::infinity();
                }
                const Eigen::Index N = X.cols() - 1;
                const double scale = static_cast<double>(N);
                prepareEnergy(X, G, w);
                double energy = 0.0;
                addNodeTerms(model, data, X, G, w, scale, energy);
                addMidpointTerms(model, data, X, G, w, scale, energy);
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
                    Iterate state;
                    state.f = evaluate(X, state.G, work_);
                    state.history.assign(1, state.f);
                    held_.assign(static_cast<std::size_t>(N + 1), 0);
                    for (unsigned int it = 0; it < options_.maxIterations; ++it)
                    {
                        if (outOfTime())
                        {
                            return false;
                        }
                        if (state.anyHeld && ++state.sinceRelease >= RELEASE_PERIOD)
                        {
                            release(state);
                        }
                        if (iterate(X, length, state, iterations) == Outcome::CONVERGED)
                        {
                            return true;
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
                /** The state of one run(): the iterate's energy and gradient, the L-BFGS pairs, the recent
                    energies and the held points' bookkeeping. */
                struct Iterate
                {
                    double f{0.0};
                    Eigen::MatrixXd G, GT, D, T, Gp;
                    std::deque<Eigen::MatrixXd> S, Y;
                    std::deque<double> rho;
                    std::deque<double> history;
                    bool anyHeld{false};
                    unsigned int sinceRelease{0};
                    double releasedAt{std::numeric_limits<double>::infinity()};
                };

                /** What an iteration ended with: go on, or a convergence test was met. */
                enum class Outcome
                {
                    CONTINUE,
                    CONVERGED
                };

                /** Forgets the curvature pairs and the decrease history (they described another problem). */
                static void restart(Iterate &state)
                {
                    state.S.clear();
                    state.Y.clear();
                    state.rho.clear();
                    state.history.assign(1, state.f);
                }

                /** Releases every held point and restarts. */
                void release(Iterate &state)
                {
                    std::fill(held_.begin(), held_.end(), 0);
                    state.anyHeld = false;
                    state.sinceRelease = 0;
                    state.releasedAt = state.f;
                    restart(state);
                }

                /** CONVERGED when \p stop, else releases the held points and goes on. */
                Outcome stopOrRelease(bool stop, Iterate &state)
                {
                    if (stop)
                    {
                        return Outcome::CONVERGED;
                    }
                    release(state);
                    return Outcome::CONTINUE;
                }

                /** One L-BFGS iteration from X: projected gradient test, preconditioned direction, line search,
                    step. \p iterations counts the line searches. */
                Outcome iterate(Eigen::MatrixXd &X, double length, Iterate &state, unsigned int &iterations)
                {
                    // Projected gradient: a joint at its bound whose descent leads out of the box is held, and so
                    // are the points a constraint holds.
                    state.Gp = state.G;
                    holdActive(X, state.G, state.Gp);
                    const double gmax = state.Gp.cwiseAbs().maxCoeff();
                    if (gmax * length <= options_.gradientTolerance * state.f || gmax == 0.0)
                    {
                        return stopOrRelease(!state.anyHeld, state);
                    }
                    preconditioner_.factor(work_.bar, held_);
                    lbfgsDirection(state.S, state.Y, state.rho, state.Gp, preconditioner_, state.D);
                    holdActive(X, state.G, state.D);
                    if (state.D.cwiseProduct(state.Gp).sum() >= 0.0)
                    {
                        // Not a descent direction even with the preconditioner alone.
                        return stopOrRelease(state.S.empty() && !state.anyHeld, state);
                    }
                    double fT = state.f;
                    const bool accepted = lineSearch(X, state, fT);
                    ++iterations;
                    if (!accepted)
                    {
                        // No descent possible within the constraints: a stationary point.
                        return stopOrRelease(state.S.empty() && !state.anyHeld, state);
                    }
                    return step(X, state, fT);
                }

                /** Backtracking (Armijo) search along state.D from X; the last trial is state.T, its energy \p fT
                    and its gradient state.GT. Returns whether it was accepted. */
                bool lineSearch(const Eigen::MatrixXd &X, Iterate &state, double &fT)
                {
                    double t = 1.0;
                    bool accepted = false;
                    for (unsigned int b = 0; b < MAX_BACKTRACKS && !accepted; ++b, t *= 0.5)
                    {
                        state.T = X + t * state.D;
                        project(X, state.T);
                        const double slope = state.G.cwiseProduct(state.T - X).sum();
                        if ((state.T - X).cwiseAbs().maxCoeff() == 0.0)
                        {
                            continue;  // every moved point was held back: a shorter step may pass
                        }
                        fT = evaluate(state.T, state.GT, trial_);
                        accepted = std::isfinite(fT) && fT <= state.f + ARMIJO * std::min(slope, 0.0) && fT < state.f;
                    }
                    return accepted;
                }

                /** Moves X to the accepted trial state.T of energy \p fT, stores the curvature pair and tests
                    the energy decrease over the last ENERGY_WINDOW steps. */
                Outcome step(Eigen::MatrixXd &X, Iterate &state, double fT)
                {
                    const bool blocked = std::find(blocked_.begin(), blocked_.end(), 1) != blocked_.end();
                    if (blocked)
                    {
                        // A constraint bent the step: hold the points it held back, and the curvature pairs and
                        // decrease history restart (they described another problem).
                        for (std::size_t k = 0; k < blocked_.size(); ++k)
                        {
                            held_[k] = held_[k] || blocked_[k];
                        }
                        state.anyHeld = true;
                    }
                    Eigen::MatrixXd s = state.T - X;
                    Eigen::MatrixXd y = state.GT - state.G;
                    X.swap(state.T);
                    state.G.swap(state.GT);
                    std::swap(work_, trial_);
                    state.f = fT;
                    if (blocked)
                    {
                        restart(state);
                        return Outcome::CONTINUE;
                    }
                    const double sy = s.cwiseProduct(y).sum();
                    if (sy > 1e-12 * s.norm() * y.norm())
                    {
                        state.S.push_back(std::move(s));
                        state.Y.push_back(std::move(y));
                        state.rho.push_back(1.0 / sy);
                        if (state.S.size() > std::max(1u, options_.memory))
                        {
                            state.S.pop_front();
                            state.Y.pop_front();
                            state.rho.pop_front();
                        }
                    }
                    return energyTest(state);
                }

                /** Records state.f; CONVERGED when the energy fell by at most energyTolerance over the window and
                    no point is held (or the last release gained nothing); with held points, releases them. */
                Outcome energyTest(Iterate &state)
                {
                    const double f = state.f;
                    state.history.push_back(f);
                    if (state.history.size() > ENERGY_WINDOW)
                    {
                        state.history.pop_front();
                        if (state.history.front() - f <= options_.energyTolerance * f)
                        {
                            // Converged with the held points fixed: release them, unless the last release gained
                            // nothing.
                            if (!state.anyHeld || state.releasedAt - f <= options_.energyTolerance * f)
                            {
                                return Outcome::CONVERGED;
                            }
                            release(state);
                        }
                    }
                    return Outcome::CONTINUE;
                }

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
                        clampToBounds(T);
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
                    while (markRejected(X, T, dirty, bad))
                    {
                        pullBack(X, T, bad, halvings, dirty);
                    }
                }

                /** Clamps the interior columns of \p T into the bounds of the bounded joints. */
                void clampToBounds(Eigen::MatrixXd &T) const
                {
                    const Eigen::Index N = T.cols() - 1;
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

                /** Sets \p bad for the interior points of \p T that the constraints reject: a changed (\p dirty)
                    invalid point, or a moved end of an invalid segment beside a changed point. Returns whether any
                    was rejected. */
                bool markRejected(const Eigen::MatrixXd &X, const Eigen::MatrixXd &T, const std::vector<char> &dirty,
                                  std::vector<char> &bad) const
                {
                    const std::size_t points = dirty.size();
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
                    if (!constraints_.motionValid)
                    {
                        return anyBad;
                    }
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
                    return anyBad;
                }

                /** Moves each \p bad point of \p T half way back to X (after MAX_POINT_HALVINGS halvings: to X),
                    marks it blocked and, alone, \p dirty. */
                void pullBack(const Eigen::MatrixXd &X, Eigen::MatrixXd &T, const std::vector<char> &bad,
                              std::vector<unsigned int> &halvings, std::vector<char> &dirty)
                {
                    const std::size_t points = dirty.size();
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
                throw util::Exception("subdividePath", "the longest segment is " + std::to_string(maxSegmentLength) +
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
                    throw util::Exception(
                        "discrete geodesic: initial path",
                        "point " + std::to_string(i) + " is not finite; expected finite joint values");
                }
                if (constraints.stateValid && !constraints.stateValid(initial[i]))
                {
                    throw util::Exception(
                        "discrete geodesic: initial path",
                        "point " + std::to_string(i) + " violates the constraints; expected a valid path");
                }
                if (i > 0 && constraints.motionValid && !constraints.motionValid(initial[i - 1], initial[i]))
                {
                    throw util::Exception("discrete geodesic: initial path",
                                          "segment " + std::to_string(i - 1) + "-" + std::to_string(i) +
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
