/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "EikonalChunks.h"
#include "TrainingThreads.h"

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            struct EndWork
            {
                std::vector<double> tape1, tape2, work, x1, x2, g1, g2, v, fBar, qBar, fDot, dir;
                Eigen::VectorXd G, a, b;

                EndWork(const NeuralEnergyField &field)
                {
                    const EikonalNetwork &net = field.network();
                    const std::size_t in = net.architecture().inputSize();
                    const std::size_t n = field.dimension();
                    tape1.resize(net.tapeSize());
                    tape2.resize(net.tapeSize());
                    work.resize(net.scratchSize());
                    x1.resize(in);
                    x2.resize(in);
                    g1.resize(in);
                    g2.resize(in);
                    v.resize(in);
                    fBar.resize(in);
                    fDot.resize(in);
                    qBar.resize(n);
                    dir.resize(n);
                    G.resize(static_cast<Eigen::Index>(n));
                }
            };

            inline double logisticDerivative(double s)
            {
                return s * (1.0 - s);
            }

            /** What endGradient() leaves for backpropEndGradient(). */
            struct EndTerms
            {
                double r, S, k1, k2, s1, s2;
            };

            /** G = grad_a U(a, b) into w.G (the tapes of both network evaluations in w); false when skipped
                (a == b). */
            bool endGradient(const NeuralEnergyField &field, const double *a, const double *b, EndWork &w, EndTerms &t)
            {
                const EikonalNetwork &net = field.network();
                const unsigned int F = net.architecture().featuresPerConfiguration();
                const Eigen::Index n = field.dimension();
                // r = |a - b|_A and dir = dr/da = A (a - b) / r (the identity A: the paper's Euclidean norm).
                t.r = field.pairDistance(a, b, w.dir.data());
                if (!(t.r > 1e-9))
                {
                    return false;
                }
                field.features(a, w.x1.data());
                field.features(b, w.x1.data() + F);
                std::copy(w.x1.begin() + F, w.x1.begin() + 2 * F, w.x2.begin());
                std::copy(w.x1.begin(), w.x1.begin() + F, w.x2.begin() + F);
                const double u1 = net.forwardTape(w.x1.data(), w.tape1.data());
                const double u2 = net.forwardTape(w.x2.data(), w.tape2.data());
                net.inputGradientFromTape(w.tape1.data(), w.g1.data(), w.work.data());
                net.inputGradientFromTape(w.tape2.data(), w.g2.data(), w.work.data());
                const double c = field.outputScale();
                t.s1 = softplusDerivative(u1);
                t.s2 = softplusDerivative(u2);
                t.S = 0.5 * c * (softplus(u1) + softplus(u2));
                t.k1 = 0.5 * t.r * c * t.s1;
                t.k2 = 0.5 * t.r * c * t.s2;
                // G = grad_a U = dir S + J(a)^T (k1 g1[0:F] + k2 g2[F:2F]) (Eq. (6)).
                for (unsigned int k = 0; k < F; ++k)
                {
                    w.fBar[k] = t.k1 * w.g1[k] + t.k2 * w.g2[F + k];
                }
                field.featureJacobianTransposeTimes(a, w.fBar.data(), w.qBar.data());
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    w.a[i] = a[i];
                    w.G[i] = w.qBar[static_cast<std::size_t>(i)] + t.S * w.dir[static_cast<std::size_t>(i)];
                }
                return true;
            }

            /** Adds coef * v^T dG/dtheta into \p gradient, G of the last endGradient() on \p w and v held fixed:
                the second-order back-propagation through the network's input gradient. */
            void backpropEndGradient(const NeuralEnergyField &field, const double *a, EndWork &w, const EndTerms &t,
                                     const Eigen::VectorXd &v, double coef, double *gradient)
            {
                const EikonalNetwork &net = field.network();
                const unsigned int F = net.architecture().featuresPerConfiguration();
                const Eigen::Index n = field.dimension();
                const double c = field.outputScale();
                double we = 0.0;
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    we += v[i] * w.dir[static_cast<std::size_t>(i)];
                }
                field.featureJacobianTimes(a, v.data(), w.fDot.data());
                std::fill(w.v.begin(), w.v.end(), 0.0);
                std::copy(w.fDot.begin(), w.fDot.begin() + F, w.v.begin());
                const double t1 = net.tangentFromTape(w.v.data(), w.tape1.data());
                std::fill(w.v.begin(), w.v.end(), 0.0);
                std::copy(w.fDot.begin(), w.fDot.begin() + F, w.v.begin() + F);
                const double t2 = net.tangentFromTape(w.v.data(), w.tape2.data());
                // v^T G = we S + k1 t1 + k2 t2; differentiate through u1, t1, u2, t2.
                const double alpha1 = we * 0.5 * c * t.s1 + 0.5 * t.r * c * logisticDerivative(t.s1) * t1;
                const double alpha2 = we * 0.5 * c * t.s2 + 0.5 * t.r * c * logisticDerivative(t.s2) * t2;
                net.backwardFromTape(coef * alpha1, coef * t.k1, w.tape1.data(), gradient, w.work.data());
                net.backwardFromTape(coef * alpha2, coef * t.k2, w.tape2.data(), gradient, w.work.data());
            }

            /** Residual ||grad_a U(a, b)||_{M^-1(a)} - 1 at one end, or s(a) ||grad_a U(a, b)||_{M^-1(a)} - 1 with a
                non-empty \p speed; when \p gradient is not null, adds residual * d(residual)/dtheta into it. Returns
                NaN when skipped (a == b, M not SPD, or s(a) outside (0, 1]). */
            double endResidual(const NeuralEnergyField &field, const robots::RobotModel &robot, robots::RobotData &data,
                               const double *a, const double *b, EndWork &w, double *gradient, const SpeedModel &speed)
            {
                EndTerms t{};
                if (!endGradient(field, a, b, w, t))
                {
                    return std::nan("");
                }
                const Eigen::MatrixXd &M = robots::computeMassMatrix(robot, data, w.a);
                Eigen::LLT<Eigen::MatrixXd> llt(M);
                if (llt.info() != Eigen::Success)
                {
                    return std::nan("");
                }
                const Eigen::VectorXd MinvG = llt.solve(w.G);
                const double norm = std::sqrt(std::max(w.G.dot(MinvG), 1e-300));
                if (speed)
                {
                    const double s = speed(w.a);
                    if (!(s > 0.0 && s <= 1.0))
                    {
                        return std::nan("");
                    }
                    const double residual = s * norm - 1.0;
                    if (gradient != nullptr)
                    {
                        backpropEndGradient(field, a, w, t, MinvG / norm, residual * s, gradient);
                    }
                    return residual;
                }
                const double residual = norm - 1.0;
                if (gradient != nullptr)
                {
                    // d residual / d theta = wv^T dG/dtheta with wv = M^-1 G / norm held fixed.
                    backpropEndGradient(field, a, w, t, MinvG / norm, residual, gradient);
                }
                return residual;
            }
        }  // namespace

        namespace training
        {
            EikonalChunks::EikonalChunks(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q2, bool wantGradient,
                                         const SpeedModel &speed)
                : field_(field),
                  robot_(robot),
                  q1_(q1),
                  q2_(q2),
                  wantGradient_(wantGradient),
                  speed_(speed),
                  chunkGrad_(LOSS_CHUNKS),
                  chunkSum_(LOSS_CHUNKS, 0.0),
                  chunkCount_(LOSS_CHUNKS, 0)
            {
                const Eigen::Index n = field.dimension();
                if (q1.rows() != n || q2.rows() != n || q1.cols() != q2.cols() || robot.dimension() != n)
                {
                    throw util::Exception("eikonal loss batch", "expected two " + std::to_string(n) +
                                                                    "-row matrices of equal width and a robot of that "
                                                                    "dimension");
                }
            }

            void EikonalChunks::run(unsigned int k)
            {
                const Eigen::Index n = field_.dimension();
                const auto P = static_cast<Eigen::Index>(field_.network().parameters().size());
                const long ends = 2 * q1_.cols();
                EndWork w(field_);
                w.a.resize(n);
                auto data = robot_.createData();
                if (wantGradient_)
                {
                    chunkGrad_[k] = Eigen::VectorXd::Zero(P);
                }
                const long begin = ends * k / LOSS_CHUNKS, end = ends * (k + 1) / LOSS_CHUNKS;
                for (long e = begin; e < end; ++e)
                {
                    const Eigen::Index col = e / 2;
                    const bool atFirst = (e % 2) == 0;
                    const Eigen::VectorXd a = atFirst ? q1_.col(col) : q2_.col(col);
                    const Eigen::VectorXd b = atFirst ? q2_.col(col) : q1_.col(col);
                    const double res = endResidual(field_, robot_, *data, a.data(), b.data(), w,
                                                   wantGradient_ ? chunkGrad_[k].data() : nullptr, speed_);
                    if (std::isfinite(res))
                    {
                        chunkSum_[k] += res * res;
                        ++chunkCount_[k];
                    }
                }
            }

            double EikonalChunks::finish(Eigen::VectorXd *gradient) const
            {
                const auto P = static_cast<Eigen::Index>(field_.network().parameters().size());
                double sum = 0.0;
                long count = 0;
                for (unsigned int k = 0; k < LOSS_CHUNKS; ++k)
                {
                    sum += chunkSum_[k];
                    count += chunkCount_[k];
                }
                if (count == 0)
                {
                    if (gradient != nullptr)
                    {
                        *gradient = Eigen::VectorXd::Zero(P);
                    }
                    return 0.0;
                }
                const double loss = std::sqrt(sum / static_cast<double>(count));
                if (gradient != nullptr)
                {
                    *gradient = Eigen::VectorXd::Zero(P);
                    for (unsigned int k = 0; k < LOSS_CHUNKS; ++k)
                    {
                        *gradient += chunkGrad_[k];
                    }
                    *gradient *= loss > 0.0 ? 1.0 / (static_cast<double>(count) * loss) : 0.0;
                }
                return loss;
            }
        }  // namespace training

        double eikonalLoss(const NeuralEnergyField &field, const robots::RobotModel &robot,
                           const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                           Eigen::VectorXd *gradient, unsigned int threads, const SpeedModel &speed)
        {
            training::EikonalChunks chunks(field, robot, q1, q2, gradient != nullptr, speed);
            threads = training::resolveThreads(threads);
            training::parallelItems(static_cast<int>(training::LOSS_CHUNKS), threads,
                                    [&chunks](int k) { chunks.run(static_cast<unsigned int>(k)); });
            return chunks.finish(gradient);
        }

        Eigen::VectorXd eikonalResiduals(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q2, const SpeedModel &speed)
        {
            EndWork w(field);
            w.a.resize(field.dimension());
            auto data = robot.createData();
            Eigen::VectorXd out(q1.cols());
            for (Eigen::Index k = 0; k < q1.cols(); ++k)
            {
                const Eigen::VectorXd a = q1.col(k), b = q2.col(k);
                out[k] = std::abs(endResidual(field, robot, *data, a.data(), b.data(), w, nullptr, speed));
            }
            return out;
        }

        double anchorGradientLoss(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                  const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                  const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                  const Eigen::Ref<const Eigen::MatrixXd> &target, Eigen::VectorXd *gradient)
        {
            const Eigen::Index n = field.dimension();
            if (q1.rows() != n || q2.rows() != n || target.rows() != n || q1.cols() != q2.cols() ||
                target.cols() != q1.cols() || robot.dimension() != n)
            {
                throw util::Exception("anchor gradient loss batch",
                                      "expected three " + std::to_string(n) +
                                          "-row matrices of equal width and a robot of that dimension");
            }
            EndWork w(field);
            w.a.resize(n);
            auto data = robot.createData();
            if (gradient != nullptr)
            {
                *gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(field.network().parameters().size()));
            }
            // One pass: sum_k (M^-1 e_k)^T dG_k/dtheta is accumulated, then scaled by the common 1 / (m L) of
            // d/dtheta sqrt(mean e^T M^-1 e) (as eikonalLoss() does).
            double sum = 0.0;
            long count = 0;
            for (Eigen::Index k = 0; k < q1.cols(); ++k)
            {
                const Eigen::VectorXd a = q1.col(k), b = q2.col(k), g = target.col(k);
                EndTerms t{};
                if (!g.allFinite() || !endGradient(field, a.data(), b.data(), w, t))
                {
                    continue;
                }
                Eigen::LLT<Eigen::MatrixXd> llt(robots::computeMassMatrix(robot, *data, a));
                if (llt.info() != Eigen::Success)
                {
                    continue;
                }
                const Eigen::VectorXd e = w.G - g;
                const Eigen::VectorXd Minve = llt.solve(e);
                const double sq = e.dot(Minve);
                if (!std::isfinite(sq))
                {
                    continue;
                }
                sum += sq;
                ++count;
                if (gradient != nullptr)
                {
                    backpropEndGradient(field, a.data(), w, t, Minve, 1.0, gradient->data());
                }
            }
            const double loss = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
            if (gradient != nullptr)
            {
                *gradient *= loss > 0.0 ? 1.0 / (static_cast<double>(count) * loss) : 0.0;
            }
            return loss;
        }

        double anchorLoss(const NeuralEnergyField &field, const Eigen::Ref<const Eigen::MatrixXd> &q1,
                          const Eigen::Ref<const Eigen::MatrixXd> &q2,
                          const Eigen::Ref<const Eigen::VectorXd> &distance, Eigen::VectorXd *gradient, bool lowerBound)
        {
            const Eigen::Index n = field.dimension();
            if (q1.rows() != n || q2.rows() != n || q1.cols() != q2.cols() || distance.size() != q1.cols())
            {
                throw util::Exception("anchor loss batch", "expected two " + std::to_string(n) +
                                                               "-row matrices and a distance vector of equal width");
            }
            const EikonalNetwork &net = field.network();
            const unsigned int F = net.architecture().featuresPerConfiguration();
            EndWork w(field);
            const double c = field.outputScale();
            const std::vector<double> zero(net.architecture().inputSize(), 0.0);
            if (gradient != nullptr)
            {
                *gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.parameters().size()));
            }
            // One pass: sum_k e_k / d_k dU_k/dtheta is accumulated, then scaled by the common 1 / (m A).
            double sum = 0.0;
            long count = 0;
            for (Eigen::Index k = 0; k < q1.cols(); ++k)
            {
                const double d = distance[k];
                const Eigen::VectorXd a = q1.col(k), b = q2.col(k);
                const double r = field.pairDistance(a.data(), b.data(), w.dir.data());
                if (!(d > 0.0) || !std::isfinite(d) || !(r > 1e-12))
                {
                    continue;
                }
                field.features(a.data(), w.x1.data());
                field.features(b.data(), w.x1.data() + F);
                std::copy(w.x1.begin() + F, w.x1.begin() + 2 * F, w.x2.begin());
                std::copy(w.x1.begin(), w.x1.begin() + F, w.x2.begin() + F);
                const double u1 = net.forwardTape(w.x1.data(), w.tape1.data());
                const double u2 = net.forwardTape(w.x2.data(), w.tape2.data());
                const double rawErr = 0.5 * r * c * (softplus(u1) + softplus(u2)) / d - 1.0;
                const double err = lowerBound ? std::min(rawErr, 0.0) : rawErr;
                if (!std::isfinite(err))
                {
                    continue;
                }
                sum += err * err;
                ++count;
                if (gradient != nullptr)
                {
                    // dU/dtheta = r c / 2 (s1 du1 + s2 du2); the backward pass reads the tangent, set to zero.
                    net.tangentFromTape(zero.data(), w.tape1.data());
                    net.tangentFromTape(zero.data(), w.tape2.data());
                    const double weight = err / d * 0.5 * r * c;
                    net.backwardFromTape(weight * softplusDerivative(u1), 0.0, w.tape1.data(), gradient->data(),
                                         w.work.data());
                    net.backwardFromTape(weight * softplusDerivative(u2), 0.0, w.tape2.data(), gradient->data(),
                                         w.work.data());
                }
            }
            const double loss = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
            if (gradient != nullptr)
            {
                *gradient *= loss > 0.0 ? 1.0 / (static_cast<double>(count) * loss) : 0.0;
            }
            return loss;
        }
    }  // namespace neural
}  // namespace ompl_kef
