/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "DenseKernels.h"

namespace ompl_kef
{
    namespace neural
    {
        double softplus(double u)
        {
            return u > 0.0 ? u + std::log1p(std::exp(-u)) : std::log1p(std::exp(u));
        }

        double softplusDerivative(double u)
        {
            if (u >= 0.0)
            {
                return 1.0 / (1.0 + std::exp(-u));
            }
            const double e = std::exp(u);
            return e / (1.0 + e);
        }

        NeuralEnergyField::NeuralEnergyField(std::string robotName, Eigen::VectorXd lower, Eigen::VectorXd upper,
                                             EikonalNetwork network, double outputScale, Eigen::MatrixXd normMetric)
            : robotName_(std::move(robotName)),
              lower_(std::move(lower)),
              upper_(std::move(upper)),
              network_(std::move(network)),
              outputScale_(outputScale),
              normMetric_(std::move(normMetric))
        {
            const unsigned int n = network_.architecture().joints;
            if (lower_.size() != n || upper_.size() != n)
            {
                throw util::Exception("neural field bounds", std::to_string(lower_.size()) + " and " +
                                                                 std::to_string(upper_.size()) + " entries; expected " +
                                                                 std::to_string(n));
            }
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i]) || !(lower_[i] < upper_[i]))
                {
                    throw util::Exception("neural field bounds",
                                          "joint " + std::to_string(i) + ": expected finite lower < upper");
                }
            }
            if (!std::isfinite(outputScale_) || !(outputScale_ > 0.0))
            {
                throw util::Exception("neural field output scale", "expected a finite positive number");
            }
            if (normMetric_.size() == 0)
            {
                normMetric_ = Eigen::MatrixXd::Identity(n, n);
            }
            if (normMetric_.rows() != n || normMetric_.cols() != n || !normMetric_.allFinite() ||
                (normMetric_ - normMetric_.transpose()).cwiseAbs().maxCoeff() >
                    1e-12 * normMetric_.cwiseAbs().maxCoeff())
            {
                throw util::Exception("neural field norm metric", "expected a finite symmetric " + std::to_string(n) +
                                                                      " x " + std::to_string(n) + " matrix");
            }
            if (Eigen::LLT<Eigen::MatrixXd>(normMetric_).info() != Eigen::Success)
            {
                throw util::Exception("neural field norm metric", "not positive definite");
            }
            // The query kernels are chosen now: an OMPL_KEF_KERNELS that names an unknown set or one the CPU
            // lacks is an error where the field is made, not in a planner's first heuristic query.
            kernels::implementation();
            euclidean_ = normMetric_.isIdentity(0.0);
            centre_ = 0.5 * (lower_ + upper_);
            halfRange_ = 0.5 * (upper_ - lower_);
        }

        NeuralEnergyField::NeuralEnergyField(std::string robotName, Eigen::VectorXd lower, Eigen::VectorXd upper,
                                             EikonalNetwork network, double outputScale,
                                             robots::RobotModelConstPtr metricRobot)
            : NeuralEnergyField(std::move(robotName), std::move(lower), std::move(upper), std::move(network),
                                outputScale, Eigen::MatrixXd())
        {
            if (metricRobot == nullptr)
            {
                throw util::Exception("neural field midpoint metric",
                                      "no robot; expected the robot the field belongs to");
            }
            if (metricRobot->dimension() != dimension())
            {
                throw util::Exception("neural field midpoint metric", "robot '" + metricRobot->name() + "' has " +
                                                                          std::to_string(metricRobot->dimension()) +
                                                                          " joints; expected " +
                                                                          std::to_string(dimension()));
            }
            metricRobot_ = std::move(metricRobot);
            const robots::RobotModelConstPtr robot = metricRobot_;
            robotData_ =
                std::make_shared<util::PerThread<robots::RobotData>>([robot]() { return robot->createData(); });
        }

        double NeuralEnergyField::pairDistance(const double *a, const double *b, double *dirA, double *dirB) const
        {
            // r = sqrt(d^T A d), d = a - b, with A = I, the constant A, or M(m) at the midpoint m = (a + b) / 2.
            // dr/da = A d / r + g and dr/db = -A d / r + g, where g = 0 for a constant A and
            // g_k = d^T dM/dq_k(m) d / (4 r) for the midpoint metric (m moves by half of either end's step).
            // The midpoint metric takes d^T M d = 2 T, M d and dT/dq = 1/2 d^T dM/dq_k d from the robot's O(n)
            // kinetic-energy pass (value queries too, so that U is the same with or without its gradient).
            const Eigen::Index n = lower_.size();
            const bool wantGradient = dirA != nullptr || dirB != nullptr;
            std::array<double, MAX_NETWORK_WIDTH> d, Ad, g;  // g: midpoint metric only
            for (Eigen::Index i = 0; i < n; ++i)
            {
                d[static_cast<std::size_t>(i)] = a[i] - b[i];
            }
            double r2 = 0.0;
            if (metricRobot_ != nullptr)
            {
                std::array<double, MAX_NETWORK_WIDTH> mid;
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    mid[static_cast<std::size_t>(i)] = 0.5 * (a[i] + b[i]);
                }
                robots::RobotData &data = robotData_->local();
                r2 = 2.0 * robots::computeKineticEnergyDerivatives(*metricRobot_, data,
                                                                   Eigen::Map<const Eigen::VectorXd>(mid.data(), n),
                                                                   Eigen::Map<const Eigen::VectorXd>(d.data(), n));
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    Ad[static_cast<std::size_t>(i)] = data.momentum[i];
                    g[static_cast<std::size_t>(i)] = data.kineticEnergyGradient[i];  // 1/2 d^T dM/dq_i d
                }
            }
            else
            {
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    double s = d[static_cast<std::size_t>(i)];
                    if (!euclidean_)
                    {
                        s = 0.0;
                        for (Eigen::Index j = 0; j < n; ++j)
                        {
                            s += normMetric_(i, j) * d[static_cast<std::size_t>(j)];
                        }
                    }
                    Ad[static_cast<std::size_t>(i)] = s;
                    r2 += s * d[static_cast<std::size_t>(i)];
                }
            }
            const double r = std::sqrt(std::max(r2, 0.0));
            if (!wantGradient)
            {
                return r;
            }
            for (Eigen::Index k = 0; k < n; ++k)
            {
                const auto ks = static_cast<std::size_t>(k);
                const double along = r > 0.0 ? Ad[ks] / r : 0.0;
                const double bend = metricRobot_ != nullptr && r > 0.0 ? g[ks] / (2.0 * r) : 0.0;  // 2 g / (4 r)
                if (dirA != nullptr)
                {
                    dirA[k] = along + bend;
                }
                if (dirB != nullptr)
                {
                    dirB[k] = -along + bend;
                }
            }
            return r;
        }

        bool NeuralEnergyField::inDomain(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (q.size() != lower_.size())
            {
                return false;
            }
            for (Eigen::Index i = 0; i < q.size(); ++i)
            {
                const double margin = 1e-9 * (upper_[i] - lower_[i]);
                if (!(q[i] >= lower_[i] - margin && q[i] <= upper_[i] + margin))
                {
                    return false;  // also false for NaN
                }
            }
            return true;
        }

        void NeuralEnergyField::features(const double *q, double *f) const
        {
            const Eigen::Index n = lower_.size();
            for (Eigen::Index i = 0; i < n; ++i)
            {
                f[i] = (q[i] - centre_[i]) / halfRange_[i];
            }
            if (network_.architecture().features == InputFeatures::JOINTS_SIN_COS)
            {
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    // glibc's sincos: the same values as std::sin and std::cos (one argument reduction).
                    ::sincos(q[i], &f[n + i], &f[2 * n + i]);
                }
            }
        }

        void NeuralEnergyField::pairFeatures(const double *a, const double *b, double *x) const
        {
            const Eigen::Index n = lower_.size();
            const unsigned int F = network_.architecture().featuresPerConfiguration();
            std::array<double, 2 * MAX_NETWORK_WIDTH> ab, sinAb, cosAb;
            for (Eigen::Index i = 0; i < n; ++i)
            {
                x[i] = (a[i] - centre_[i]) / halfRange_[i];
                x[F + i] = (b[i] - centre_[i]) / halfRange_[i];
                ab[static_cast<std::size_t>(i)] = a[i];
                ab[static_cast<std::size_t>(n + i)] = b[i];
            }
            if (network_.architecture().features != InputFeatures::JOINTS_SIN_COS)
            {
                return;
            }
            kernels::sinCos(ab.data(), sinAb.data(), cosAb.data(), static_cast<int>(2 * n));
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const auto ia = static_cast<std::size_t>(i), ib = static_cast<std::size_t>(n + i);
                x[n + i] = sinAb[ia];
                x[2 * n + i] = cosAb[ia];
                x[F + n + i] = sinAb[ib];
                x[F + 2 * n + i] = cosAb[ib];
            }
        }

        void NeuralEnergyField::featureJacobianTimes(const double *q, const double *w, double *fDot) const
        {
            const Eigen::Index n = lower_.size();
            for (Eigen::Index i = 0; i < n; ++i)
            {
                fDot[i] = w[i] / halfRange_[i];
            }
            if (network_.architecture().features == InputFeatures::JOINTS_SIN_COS)
            {
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    fDot[n + i] = std::cos(q[i]) * w[i];
                    fDot[2 * n + i] = -std::sin(q[i]) * w[i];
                }
            }
        }

        void NeuralEnergyField::featureJacobianTransposeTimes(const double *q, const double *fBar, double *qBar) const
        {
            std::array<double, MAX_NETWORK_WIDTH> f;
            features(q, f.data());
            pullBackFeatures(f.data(), fBar, qBar);
        }

        double NeuralEnergyField::evaluateRaw(const double *a, const double *b, double *gradA, double *gradB) const
        {
            // u(a, b) and u(b, a) as the two columns of one pass: each weight is read once for both.
            const unsigned int F = network_.architecture().featuresPerConfiguration();
            std::array<double, 2 * MAX_NETWORK_WIDTH> x, g;
            std::array<double, MAX_QUERY_SCRATCH> scratch;
            pairFeatures(a, b, x.data());
            std::copy(x.data() + F, x.data() + 2 * F, x.data() + 2 * F);
            std::copy(x.data(), x.data() + F, x.data() + 3 * F);
            double u[2];
            const bool wantGradient = gradA != nullptr || gradB != nullptr;
            // Without grad_b only d/d features(a) is needed: the first half of column 0, the second of column 1.
            network_.evaluateColumns(x.data(), 2, u, wantGradient ? g.data() : nullptr, scratch.data(),
                                     gradB == nullptr ? EikonalNetwork::InputGradientRows::PAIR_HALVES
                                                      : EikonalNetwork::InputGradientRows::ALL);
            if (!wantGradient)
            {
                return combine(a, b, x.data(), x.data() + F, u[0], u[1], nullptr, nullptr, nullptr, nullptr);
            }
            return combine(a, b, x.data(), x.data() + F, u[0], u[1], g.data(), g.data() + 2 * F, gradA, gradB);
        }

        void NeuralEnergyField::pullBackFeatures(const double *f, const double *fBar, double *qBar) const
        {
            // d features / d q from the features themselves: 1 / half-range, and cos q, -sin q (entries n.., 2n..).
            const Eigen::Index n = lower_.size();
            for (Eigen::Index i = 0; i < n; ++i)
            {
                qBar[i] = fBar[i] / halfRange_[i];
            }
            if (network_.architecture().features == InputFeatures::JOINTS_SIN_COS)
            {
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    qBar[i] += f[2 * n + i] * fBar[n + i] - f[n + i] * fBar[2 * n + i];
                }
            }
        }

        double NeuralEnergyField::combine(const double *a, const double *b, const double *fa, const double *fb,
                                          double u1, double u2, const double *g1, const double *g2, double *gradA,
                                          double *gradB) const
        {
            const Eigen::Index n = lower_.size();
            const unsigned int F = network_.architecture().featuresPerConfiguration();
            std::array<double, MAX_NETWORK_WIDTH> dirA, dirB;
            const double r =
                pairDistance(a, b, gradA != nullptr ? dirA.data() : nullptr, gradB != nullptr ? dirB.data() : nullptr);
            const double c = outputScale_;
            const double S = c * 0.5 * (softplus(u1) + softplus(u2));
            if (gradA == nullptr && gradB == nullptr)
            {
                return r * S;
            }
            const double k1 = r * c * 0.5 * softplusDerivative(u1);
            const double k2 = r * c * 0.5 * softplusDerivative(u2);
            // d u(a, b)/d a = J(a)^T g1[0:F], d u(b, a)/d a = J(a)^T g2[F:2F]; likewise for b.
            std::array<double, MAX_NETWORK_WIDTH> fBar;
            std::array<double, MAX_NETWORK_WIDTH> qBar;
            if (gradA != nullptr)
            {
                for (unsigned int k = 0; k < F; ++k)
                {
                    fBar[k] = k1 * g1[k] + k2 * g2[F + k];
                }
                pullBackFeatures(fa, fBar.data(), qBar.data());
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    gradA[i] = qBar[static_cast<std::size_t>(i)] + S * dirA[static_cast<std::size_t>(i)];
                }
            }
            if (gradB != nullptr)
            {
                for (unsigned int k = 0; k < F; ++k)
                {
                    fBar[k] = k1 * g1[F + k] + k2 * g2[k];
                }
                pullBackFeatures(fb, fBar.data(), qBar.data());
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    gradB[i] = qBar[static_cast<std::size_t>(i)] + S * dirB[static_cast<std::size_t>(i)];
                }
            }
            return r * S;
        }

        double NeuralEnergyField::value(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                        const Eigen::Ref<const Eigen::VectorXd> &q2) const
        {
            if (!inDomain(q1) || !inDomain(q2))
            {
                return std::numeric_limits<double>::infinity();
            }
            std::array<double, MAX_NETWORK_WIDTH> a, b;
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                a[static_cast<std::size_t>(i)] = q1[i];
                b[static_cast<std::size_t>(i)] = q2[i];
            }
            return evaluateRaw(a.data(), b.data(), nullptr, nullptr);
        }

        bool NeuralEnergyField::gradient(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                         const Eigen::Ref<const Eigen::VectorXd> &q2,
                                         Eigen::Ref<Eigen::VectorXd> gradient) const
        {
            if (!inDomain(q1) || !inDomain(q2) || gradient.size() != q1.size())
            {
                return false;
            }
            std::array<double, MAX_NETWORK_WIDTH> a, b, g;
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                a[static_cast<std::size_t>(i)] = q1[i];
                b[static_cast<std::size_t>(i)] = q2[i];
            }
            evaluateRaw(a.data(), b.data(), g.data(), nullptr);
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                gradient[i] = g[static_cast<std::size_t>(i)];
            }
            return true;
        }

        double NeuralEnergyField::valueAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                                   const Eigen::Ref<const Eigen::VectorXd> &q2,
                                                   Eigen::Ref<Eigen::VectorXd> grad1) const
        {
            if (!inDomain(q1) || !inDomain(q2) || grad1.size() != q1.size())
            {
                return std::numeric_limits<double>::infinity();
            }
            std::array<double, MAX_NETWORK_WIDTH> a, b, g;
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                a[static_cast<std::size_t>(i)] = q1[i];
                b[static_cast<std::size_t>(i)] = q2[i];
            }
            const double u = evaluateRaw(a.data(), b.data(), g.data(), nullptr);
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                grad1[i] = g[static_cast<std::size_t>(i)];
            }
            return u;
        }

        double NeuralEnergyField::evaluate(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                           const Eigen::Ref<const Eigen::VectorXd> &q2,
                                           Eigen::Ref<Eigen::VectorXd> grad1, Eigen::Ref<Eigen::VectorXd> grad2) const
        {
            if (!inDomain(q1) || !inDomain(q2) || grad1.size() != q1.size() || grad2.size() != q1.size())
            {
                return std::numeric_limits<double>::infinity();
            }
            std::array<double, MAX_NETWORK_WIDTH> a, b, g1, g2;
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                a[static_cast<std::size_t>(i)] = q1[i];
                b[static_cast<std::size_t>(i)] = q2[i];
            }
            const double u = evaluateRaw(a.data(), b.data(), g1.data(), g2.data());
            for (Eigen::Index i = 0; i < q1.size(); ++i)
            {
                grad1[i] = g1[static_cast<std::size_t>(i)];
                grad2[i] = g2[static_cast<std::size_t>(i)];
            }
            return u;
        }

        void NeuralEnergyField::valueBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                           const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                           Eigen::Ref<Eigen::VectorXd> values) const
        {
            const Eigen::Index m = std::min({q1.cols(), q2.cols(), values.size()});
            for (Eigen::Index k = 0; k < m; ++k)
            {
                values[k] = value(q1.col(k), q2.col(k));
            }
        }

        void NeuralEnergyField::gradientBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                              const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                              Eigen::Ref<Eigen::VectorXd> values,
                                              Eigen::Ref<Eigen::MatrixXd> grad1) const
        {
            const Eigen::Index m = std::min({q1.cols(), q2.cols(), values.size(), grad1.cols()});
            for (Eigen::Index k = 0; k < m; ++k)
            {
                if (!inDomain(q1.col(k)) || !inDomain(q2.col(k)) || grad1.rows() != q1.rows())
                {
                    values[k] = std::numeric_limits<double>::infinity();
                    continue;
                }
                std::array<double, MAX_NETWORK_WIDTH> a, b, g;
                for (Eigen::Index i = 0; i < q1.rows(); ++i)
                {
                    a[static_cast<std::size_t>(i)] = q1(i, k);
                    b[static_cast<std::size_t>(i)] = q2(i, k);
                }
                values[k] = evaluateRaw(a.data(), b.data(), g.data(), nullptr);
                for (Eigen::Index i = 0; i < q1.rows(); ++i)
                {
                    grad1(i, k) = g[static_cast<std::size_t>(i)];
                }
            }
        }
        NeuralEnergyField::BatchWorkspace NeuralEnergyField::createBatchWorkspace(Eigen::Index pairs) const
        {
            return network_.createWorkspace(2 * std::max<Eigen::Index>(1, pairs));
        }

        void NeuralEnergyField::batch(const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                      const Eigen::Ref<const Eigen::MatrixXd> &q2, Eigen::Ref<Eigen::VectorXd> values,
                                      Eigen::Ref<Eigen::MatrixXd> *grad1, BatchWorkspace &ws) const
        {
            const unsigned int F = network_.architecture().featuresPerConfiguration();
            const Eigen::Index n = lower_.size();
            const Eigen::Index m = std::min({q1.cols(), q2.cols(), values.size()});
            const Eigen::Index capacity = ws.x.cols() / 2;
            const bool wantGradient = grad1 != nullptr;
            // A gradient matrix of the wrong shape answers +infinity, as the overload without a workspace does.
            if (q1.rows() != n || q2.rows() != n || capacity < 1 || ws.x.rows() != 2 * F ||
                (grad1 != nullptr && (grad1->rows() != n || grad1->cols() < m)))
            {
                values.head(m).setConstant(std::numeric_limits<double>::infinity());
                return;
            }
            std::array<double, MAX_NETWORK_WIDTH> a, b, ga;
            for (Eigen::Index start = 0; start < m; start += capacity)
            {
                const Eigen::Index c = std::min(capacity, m - start);
                for (Eigen::Index k = 0; k < c; ++k)
                {
                    for (Eigen::Index i = 0; i < n; ++i)
                    {
                        a[static_cast<std::size_t>(i)] = q1(i, start + k);
                        b[static_cast<std::size_t>(i)] = q2(i, start + k);
                    }
                    double *xab = ws.x.col(k).data(), *xba = ws.x.col(c + k).data();
                    pairFeatures(a.data(), b.data(), xab);
                    std::copy(xab + F, xab + 2 * F, xba);
                    std::copy(xab, xab + F, xba + F);
                }
                network_.batch(ws, 2 * c, wantGradient, EikonalNetwork::InputGradientRows::PAIR_HALVES);
                for (Eigen::Index k = 0; k < c; ++k)
                {
                    if (!inDomain(q1.col(start + k)) || !inDomain(q2.col(start + k)))
                    {
                        values[start + k] = std::numeric_limits<double>::infinity();
                        continue;
                    }
                    for (Eigen::Index i = 0; i < n; ++i)
                    {
                        a[static_cast<std::size_t>(i)] = q1(i, start + k);
                        b[static_cast<std::size_t>(i)] = q2(i, start + k);
                    }
                    // gradX is only touched when asked for (a values-only workspace may have none).
                    const double *g1 = wantGradient ? ws.gradX.col(k).data() : nullptr;
                    const double *g2 = wantGradient ? ws.gradX.col(c + k).data() : nullptr;
                    values[start + k] = combine(a.data(), b.data(), ws.x.col(k).data(), ws.x.col(k).data() + F, ws.u[k],
                                                ws.u[c + k], g1, g2, wantGradient ? ga.data() : nullptr, nullptr);
                    if (wantGradient)
                    {
                        for (Eigen::Index i = 0; i < n; ++i)
                        {
                            (*grad1)(i, start + k) = ga[static_cast<std::size_t>(i)];
                        }
                    }
                }
            }
        }

        void NeuralEnergyField::valueBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                           const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                           Eigen::Ref<Eigen::VectorXd> values, BatchWorkspace &workspace) const
        {
            batch(q1, q2, values, nullptr, workspace);
        }

        void NeuralEnergyField::gradientBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                              const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                              Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> grad1,
                                              BatchWorkspace &workspace) const
        {
            batch(q1, q2, values, &grad1, workspace);
        }
    }  // namespace neural
}  // namespace ompl_kef
