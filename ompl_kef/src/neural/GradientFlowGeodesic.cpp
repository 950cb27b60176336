/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/neural/GradientFlowGeodesic.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_kef
{
    namespace field
    {
        namespace
        {
            void clampInto(const robots::RobotModel &robot, Eigen::VectorXd &q)
            {
                for (unsigned int i = 0; i < robot.dimension(); ++i)
                {
                    if (!robot.isContinuous(i))
                    {
                        q[i] = std::clamp(q[i], robot.lowerBounds()[i], robot.upperBounds()[i]);
                    }
                }
            }

            /** At a joint bound that the flow \p v would leave, the flow slides along it instead: v becomes the
                minimiser of g.v + 1/2 v^T M v (whose free minimiser is the descent -M^-1 g) over the directions
                that do not leave the box, i.e. the descent projected onto the box's tangent cone in the metric M.
                Found by an active set: joints are held (v_i = 0) while their direction would leave their bound,
                and let go again when the held joint's multiplier says that moving inward lowers the objective.
                The discrete reference geodesics respect the bounds too. \p v is unchanged when no bound is met.
                Returns false when every joint is held (a corner of the box that the descent leaves on all sides). */
            bool holdAtBounds(const robots::RobotModel &robot, const Eigen::MatrixXd &M, const Eigen::VectorXd &g,
                              const Eigen::VectorXd &q, Eigen::VectorXd &v)
            {
                // +1 at an upper bound, -1 at a lower bound, 0 inside (or a continuous joint).
                auto side = [&](Eigen::Index i)
                {
                    const auto j = static_cast<unsigned int>(i);
                    if (robot.isContinuous(j))
                    {
                        return 0;
                    }
                    return q[i] >= robot.upperBounds()[j] ? 1 : (q[i] <= robot.lowerBounds()[j] ? -1 : 0);
                };
                auto leaves = [&](Eigen::Index i) { return side(i) * v[i] > 0.0; };
                const Eigen::Index n = v.size();
                Eigen::Index first = 0;
                while (first < n && !leaves(first))
                {
                    ++first;
                }
                if (first == n)
                {
                    return true;  // the interior flow, untouched (and nothing allocated)
                }
                std::vector<bool> held(static_cast<std::size_t>(n));
                for (Eigen::Index i = first; i < n; ++i)
                {
                    held[static_cast<std::size_t>(i)] = leaves(i);
                }
                std::vector<Eigen::Index> free;
                // Each pass either holds a joint that would leave or lets go the held joint whose multiplier is
                // most wrong; 4 n passes bound the (in practice two or three) changes of the active set.
                for (Eigen::Index pass = 0; pass < 4 * n; ++pass)
                {
                    free.clear();
                    for (Eigen::Index i = 0; i < n; ++i)
                    {
                        if (!held[static_cast<std::size_t>(i)])
                        {
                            free.push_back(i);
                        }
                    }
                    v.setZero();
                    if (!free.empty())
                    {
                        v(free) = -M(free, free).llt().solve(g(free));
                    }
                    bool changed = false;
                    for (const Eigen::Index i : free)
                    {
                        if (leaves(i))
                        {
                            held[static_cast<std::size_t>(i)] = true;
                            changed = true;
                        }
                    }
                    if (changed)
                    {
                        continue;
                    }
                    // The objective's slope g + M v along a held joint: moving it inward (-side) lowers the
                    // objective when side * slope > 0, then that joint is let go.
                    Eigen::Index worst = -1;
                    double worstSlope = 0.0;
                    for (Eigen::Index i = 0; i < n; ++i)
                    {
                        if (held[static_cast<std::size_t>(i)])
                        {
                            const double slope = side(i) * (g[i] + M.row(i).dot(v));
                            if (slope > worstSlope)
                            {
                                worstSlope = slope;
                                worst = i;
                            }
                        }
                    }
                    if (worst < 0)
                    {
                        break;  // the multipliers agree: v is the projection
                    }
                    held[static_cast<std::size_t>(worst)] = false;
                }
                return !free.empty();
            }

            /** The flow of U(q, goal) from start (the dimensions checked by the caller). */
            GradientFlowResult flowTowards(const PairwiseEnergyField &field, const robots::RobotModel &robot,
                                           robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                           const Eigen::Ref<const Eigen::VectorXd> &goal,
                                           const GradientFlowOptions &options)
            {
                const unsigned int n = robot.dimension();
                GradientFlowResult result;
                Eigen::VectorXd q = start, g(n), v(n), next(n);
                result.path.push_back(q);
                double U = field.value(q, goal);
                double h = options.maxStep;
                while (std::isfinite(U) && result.steps < options.maxSteps)
                {
                    if (U < options.tolerance || (q - goal).norm() < options.tolerance)
                    {
                        result.reached = true;
                        break;
                    }
                    if (!field.gradient(q, goal, g))
                    {
                        break;
                    }
                    const Eigen::MatrixXd &M = robots::computeMassMatrix(robot, data, q);
                    Eigen::LLT<Eigen::MatrixXd> llt(M);
                    if (llt.info() != Eigen::Success)
                    {
                        break;
                    }
                    v = -llt.solve(g);
                    if (!holdAtBounds(robot, M, g, q, v))
                    {
                        // Stuck in a corner of the box: as when the field stops decreasing below.
                        result.reached = (q - goal).norm() < 10.0 * options.tolerance;
                        break;
                    }
                    // Along the unit-speed flow U falls at the rate |grad U|_{M^-1} = sqrt(-g . v) (= 1 for an
                    // exact field, Eq. (4)).
                    const double rate = std::sqrt(std::max(-g.dot(v), 0.0));
                    const double speed = std::sqrt(std::max(v.dot(M * v), 0.0));
                    if (!(speed > 0.0) || !std::isfinite(speed))
                    {
                        break;
                    }
                    v /= speed;
                    h = std::min(h, U);
                    bool accepted = false;
                    while (h >= options.minStep)
                    {
                        next = q + h * v;
                        clampInto(robot, next);
                        const double Unext = field.value(next, goal);
                        if (Unext <= U - 0.25 * h * rate)
                        {
                            q = next;
                            U = Unext;
                            accepted = true;
                            break;
                        }
                        h *= 0.5;
                    }
                    if (!accepted)
                    {
                        // The field no longer decreases along its flow: take the rest straight if it is short.
                        result.reached = (q - goal).norm() < 10.0 * options.tolerance;
                        break;
                    }
                    result.path.push_back(q);
                    ++result.steps;
                    h = std::min(2.0 * h, options.maxStep);
            }
            if (result.reached && (result.path.back() - goal).norm() > 0.0)
            {
                result.path.push_back(goal);
            }
            return result;
            }
        }  // namespace

        GradientFlowResult gradientFlowGeodesic(const PairwiseEnergyField &field, const robots::RobotModel &robot,
                                                robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                                const Eigen::Ref<const Eigen::VectorXd> &goal,
                                                const GradientFlowOptions &options)
        {
            const unsigned int n = robot.dimension();
            if (field.dimension() != n || start.size() != n || goal.size() != n)
            {
                throw Exception("gradient-flow geodesic",
                                "start, goal, field and robot must have dimension " + std::to_string(n));
            }
            GradientFlowResult forward = flowTowards(field, robot, data, start, goal, options);
            if (!options.fromBothEnds)
            {
                return forward;
            }
            GradientFlowResult backward = flowTowards(field, robot, data, goal, start, options);
            if (!backward.reached || (forward.reached && robots::pathMetricLength(robot, data, forward.path) <=
                                                             robots::pathMetricLength(robot, data, backward.path)))
            {
                return forward;
            }
            std::reverse(backward.path.begin(), backward.path.end());
            backward.fromGoal = true;
            return backward;
        }

        robots::JointPath relaxDiscreteGeodesic(const robots::RobotModel &robot, robots::RobotData &data,
                                                const robots::JointPath &initial,
                                                const DiscreteGeodesicOptions &options)
        {
            const unsigned int n = robot.dimension();
            if (initial.size() < 2 || options.segments < 1)
            {
                throw Exception("discrete geodesic", "expected a path of at least two points and one segment");
            }
            // Resample the initial path to N equal Euclidean pieces.
            const unsigned int N = options.segments;
            std::vector<double> cumulative(initial.size(), 0.0);
            for (std::size_t i = 1; i < initial.size(); ++i)
            {
                cumulative[i] = cumulative[i - 1] + (initial[i] - initial[i - 1]).norm();
            }
            Eigen::MatrixXd x(n, N + 1);
            std::size_t seg = 0;
            for (unsigned int k = 0; k <= N; ++k)
            {
                const double s = cumulative.back() * k / N;
                while (seg + 2 < initial.size() && cumulative[seg + 1] < s)
                {
                    ++seg;
                }
                const double len = cumulative[seg + 1] - cumulative[seg];
                const double t = len > 0.0 ? std::clamp((s - cumulative[seg]) / len, 0.0, 1.0) : 0.0;
                x.col(k) = initial[seg] + t * (initial[seg + 1] - initial[seg]);
            }
            x.col(0) = initial.front();
            x.col(N) = initial.back();

            Eigen::VectorXd mid(n), d(n);
            auto energy = [&](const Eigen::MatrixXd &p, Eigen::MatrixXd *grad)
            {
                double E = 0.0;
                if (grad != nullptr)
                {
                    grad->setZero(n, N + 1);
                }
                for (unsigned int k = 0; k < N; ++k)
                {
                    mid = 0.5 * (p.col(k) + p.col(k + 1));
                    d = p.col(k + 1) - p.col(k);
                    // d^T M(mid) d = 2 T, with M d and dT/dq from the robot's O(n) pass (both energies, so that
                    // the line search compares like with like).
                    E += 2.0 * robots::computeKineticEnergyDerivatives(robot, data, mid, d);
                    if (grad == nullptr)
                    {
                        continue;
                    }
                    for (unsigned int j = 0; j < n; ++j)
                    {
                        // d/dx of d^T M(mid) d through mid: 1/2 d^T dM_j d = dT/dq_j.
                        const double c = data.kineticEnergyGradient[j];
                        (*grad)(j, k) += c;
                        (*grad)(j, k + 1) += c;
                    }
                    grad->col(k) -= 2.0 * data.momentum;
                    grad->col(k + 1) += 2.0 * data.momentum;
                }
                if (grad != nullptr)
                {
                    grad->col(0).setZero();
                    grad->col(N).setZero();
                    *grad *= N;
                }
                return E * N;
            };
            // Preconditioned descent: the energy's Hessian is close to 2 N M (x) tridiag(-1, 2, -1) over the
            // interior points, so each coordinate's gradient is smoothed by the inverse of that discrete
            // Laplacian (Thomas algorithm); this removes the N^2 stiffness of plain gradient descent.
            auto precondition = [N, n](const Eigen::MatrixXd &g, Eigen::MatrixXd &p)
            {
                p.setZero(n, N + 1);
                if (N < 2)
                {
                    return;
                }
                const unsigned int m = N - 1;  // interior points 1..N-1
                std::vector<double> c(m), d(m);
                for (unsigned int j = 0; j < n; ++j)
                {
                    // Solve tridiag(-1, 2, -1) y = g(j, 1..N-1).
                    c[0] = -0.5;
                    d[0] = g(j, 1) / 2.0;
                    for (unsigned int i = 1; i < m; ++i)
                    {
                        const double denom = 2.0 + c[i - 1];
                        c[i] = -1.0 / denom;
                        d[i] = (g(j, i + 1) + d[i - 1]) / denom;
                    }
                    p(j, m) = d[m - 1];
                    for (int i = static_cast<int>(m) - 2; i >= 0; --i)
                    {
                        p(j, i + 1) = d[i] - c[i] * p(j, i + 2);
                    }
                }
            };
            Eigen::MatrixXd grad(n, N + 1), trial(n, N + 1), dir(n, N + 1);
            double E = energy(x, &grad);
            double step = -1.0;
            for (unsigned int it = 0; it < options.maxIterations; ++it)
            {
                precondition(grad, dir);
                const double slope = (grad.array() * dir.array()).sum();
                if (!(slope > 0.0))
                {
                    break;
                }
                if (step < 0.0)
                {
                    // First step 1 / (2 N m), m ~ E / |x_N - x_0|^2 the metric along the path.
                    const double m = E / std::max(1e-300, (x.col(N) - x.col(0)).squaredNorm());
                    step = 1.0 / (2.0 * N * std::max(1e-12, m));
                }
                double Enew = 0.0;
                bool ok = false;
                for (int tries = 0; tries < 60; ++tries)
                {
                    trial = x - step * dir;
                    Enew = energy(trial, nullptr);
                    if (Enew <= E - 0.25 * step * slope)
                    {
                        ok = true;
                        break;
                    }
                    step *= 0.5;
                }
                if (!ok)
                {
                    break;
                }
                x = trial;
                const double decrease = E - Enew;
                E = energy(x, &grad);
                step *= 1.5;
                if (decrease < options.relativeTolerance * E)
                {
                    break;
                }
            }
            robots::JointPath out;
            for (unsigned int k = 0; k <= N; ++k)
            {
                out.push_back(x.col(k));
            }
            return out;
        }
    }  // namespace field
}  // namespace ompl_kef
