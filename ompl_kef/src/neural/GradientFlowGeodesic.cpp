/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/neural/GradientFlowGeodesic.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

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
        }  // namespace

        GradientFlowResult gradientFlowGeodesic(const PairwiseEnergyField &field, const robots::RobotModel &robot,
                                                robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                                const Eigen::Ref<const Eigen::VectorXd> &goal,
                                                const GradientFlowOptions &options)
        {
            const unsigned int n = robot.dimension();
            if (field.dimension() != n || start.size() != n || goal.size() != n)
            {
                throw Exception("gradient-flow geodesic", "start, goal, field and robot must have dimension " +
                                                              std::to_string(n));
            }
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
                    if (Unext <= U - 0.25 * h)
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
            auto energy = [&](const Eigen::MatrixXd &p, Eigen::MatrixXd *grad) {
                double E = 0.0;
                if (grad != nullptr)
                {
                    grad->setZero(n, N + 1);
                }
                for (unsigned int k = 0; k < N; ++k)
                {
                    mid = 0.5 * (p.col(k) + p.col(k + 1));
                    d = p.col(k + 1) - p.col(k);
                    if (grad == nullptr)
                    {
                        E += d.dot(robots::computeMassMatrix(robot, data, mid) * d);
                        continue;
                    }
                    const auto &dM = robots::computeMassMatrixDerivatives(robot, data, mid);
                    const Eigen::VectorXd Md = data.M * d;
                    E += d.dot(Md);
                    for (unsigned int j = 0; j < n; ++j)
                    {
                        const double c = 0.5 * d.dot(dM[j] * d);  // d/dx of d^T M(mid) d through mid
                        (*grad)(j, k) += c;
                        (*grad)(j, k + 1) += c;
                    }
                    grad->col(k) -= 2.0 * Md;
                    grad->col(k + 1) += 2.0 * Md;
                }
                if (grad != nullptr)
                {
                    grad->col(0).setZero();
                    grad->col(N).setZero();
                    *grad *= N;
                }
                return E * N;
            };
            Eigen::MatrixXd grad(n, N + 1), trial(n, N + 1);
            double E = energy(x, &grad);
            double step = 1e-3;
            for (unsigned int it = 0; it < options.maxIterations; ++it)
            {
                const double g2 = grad.squaredNorm();
                if (!(g2 > 0.0))
                {
                    break;
                }
                double Enew = 0.0;
                bool ok = false;
                for (int tries = 0; tries < 60; ++tries)
                {
                    trial = x - step * grad;
                    Enew = energy(trial, nullptr);
                    if (Enew <= E - 0.5 * step * g2)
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
