/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>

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
                Eigen::MatrixXd dq;  // n x N segment differences
                Eigen::MatrixXd md;  // n x N: Mbar_i dq_i
                Eigen::VectorXd q;
                Eigen::VectorXd v;
            };

            /** Adds dq^T dM_k dq * w to g(k) for every k. */
            void addMetricDerivative(const std::vector<Eigen::MatrixXd> &dM, const Eigen::VectorXd &dq, double w,
                                     Eigen::Ref<Eigen::VectorXd> g, Eigen::VectorXd &scratch)
            {
                for (std::size_t k = 0; k < dM.size(); ++k)
                {
                    scratch.noalias() = dM[k] * dq;
                    g[static_cast<Eigen::Index>(k)] += w * dq.dot(scratch);
                }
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
                }
                double energy = 0.0;
                // Nodes: M(q_j) enters the segments on both sides with Simpson weight 1/6.
                for (Eigen::Index j = 0; j <= N; ++j)
                {
                    w.q = X.col(j);
                    if (G != nullptr)
                    {
                        computeMassMatrixDerivatives(model, data, w.q);
                    }
                    else
                    {
                        computeMassMatrix(model, data, w.q);
                    }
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
                            addMetricDerivative(data.dM, d, scale * SIMPSON_END, G->col(j), w.v);
                        }
                    }
                }
                // Midpoints: weight 4/6; d m_i / d q_i = d m_i / d q_{i+1} = 1/2.
                for (Eigen::Index i = 0; i < N; ++i)
                {
                    w.q = 0.5 * (X.col(i) + X.col(i + 1));
                    if (G != nullptr)
                    {
                        computeMassMatrixDerivatives(model, data, w.q);
                    }
                    else
                    {
                        computeMassMatrix(model, data, w.q);
                    }
                    const Eigen::VectorXd d = w.dq.col(i);
                    w.v.noalias() = data.M * d;
                    w.md.col(i) += SIMPSON_MID * w.v;
                    energy += scale * SIMPSON_MID * d.dot(w.v);
                    if (G != nullptr)
                    {
                        addMetricDerivative(data.dM, d, 0.5 * scale * SIMPSON_MID, G->col(i), w.v);
                        addMetricDerivative(data.dM, d, 0.5 * scale * SIMPSON_MID, G->col(i + 1), w.v);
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

            /** Two-loop recursion: D = -H G with the stored pairs (oldest first). */
            void lbfgsDirection(const std::deque<Eigen::MatrixXd> &S, const std::deque<Eigen::MatrixXd> &Y,
                                const std::deque<double> &rho, const Eigen::MatrixXd &G, Eigen::MatrixXd &D)
            {
                D = -G;
                std::vector<double> alpha(S.size());
                for (std::size_t k = S.size(); k-- > 0;)
                {
                    alpha[k] = rho[k] * S[k].cwiseProduct(D).sum();
                    D -= alpha[k] * Y[k];
                }
                const double gamma = S.back().cwiseProduct(Y.back()).sum() / Y.back().squaredNorm();
                D *= gamma;
                for (std::size_t k = 0; k < S.size(); ++k)
                {
                    const double beta = rho[k] * Y[k].cwiseProduct(D).sum();
                    D += (alpha[k] - beta) * S[k];
                }
            }

            class Optimizer
            {
            public:
                Optimizer(const RobotModel &model, RobotData &data, const DiscreteGeodesicOptions &options,
                          const DiscreteGeodesicConstraints &constraints, std::chrono::steady_clock::time_point start)
                    : model_(model), data_(data), options_(options), constraints_(constraints), start_(start)
                {
                }

                /** Runs L-BFGS on the interior columns of X. Returns whether a convergence test was met. */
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
                    Eigen::MatrixXd G, GT, D, T;
                    double f = evaluate(X, G);
                    std::deque<Eigen::MatrixXd> S, Y;
                    std::deque<double> rho;
                    for (unsigned int it = 0; it < options_.maxIterations; ++it)
                    {
                        if (outOfTime())
                        {
                            return false;
                        }
                        const double gmax = G.cwiseAbs().maxCoeff();
                        if (gmax * length <= options_.gradientTolerance * f || gmax == 0.0)
                        {
                            return true;
                        }
                        if (S.empty())
                        {
                            // First step: move the point with the largest gradient by a tenth of a segment.
                            D = -G * (0.1 * length / static_cast<double>(N) / gmax);
                        }
                        else
                        {
                            lbfgsDirection(S, Y, rho, G, D);
                            if (D.cwiseProduct(G).sum() >= 0.0)
                            {
                                S.clear();
                                Y.clear();
                                rho.clear();
                                continue;
                            }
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
                                break;
                            }
                            fT = evaluate(T, GT);
                            accepted = std::isfinite(fT) && fT <= f + ARMIJO * std::min(slope, 0.0) && fT < f;
                        }
                        ++iterations;
                        if (!accepted)
                        {
                            if (S.empty())
                            {
                                return true;  // no descent possible within the constraints: a stationary point
                            }
                            S.clear();
                            Y.clear();
                            rho.clear();
                            continue;
                        }
                        Eigen::MatrixXd s = T - X;
                        Eigen::MatrixXd y = GT - G;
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
                        const double decrease = f - fT;
                        X.swap(T);
                        G.swap(GT);
                        f = fT;
                        if (decrease <= options_.energyTolerance * f)
                        {
                            return true;
                        }
                    }
                    return false;
                }

                double evaluate(const Eigen::MatrixXd &X, Eigen::MatrixXd &G)
                {
                    const double f = energyOf(model_, data_, X, &G, work_);
                    G.col(0).setZero();
                    G.col(G.cols() - 1).setZero();
                    return f;
                }

            private:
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
                EnergyWork work_;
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
