/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/neural/EikonalTrainer.h>
#include <ompl_kef/field/neural/NeuralRandom.h>
#include <ompl_kef/field/neural/RiemannianMala.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/MetricLength.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ompl_kef
{
    namespace field
    {
        namespace
        {
            /** Fixed number of loss chunks: each is summed on its own and the chunks are added in order, so
                that the loss and its gradient do not depend on the thread count. */
            constexpr unsigned int LOSS_CHUNKS = 16;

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

            /** Residual ||grad_a U(a, b)||_{M^-1(a)} - 1 at one end; when \p gradient is not null, adds
                residual * d(residual)/dtheta into it. Returns NaN when skipped (a == b or M not SPD). */
            double endResidual(const NeuralEnergyField &field, const robots::RobotModel &robot, robots::RobotData &data,
                               const double *a, const double *b, EndWork &w, double *gradient)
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
                const double residual = norm - 1.0;
                if (gradient != nullptr)
                {
                    // d residual / d theta = wv^T dG/dtheta with wv = M^-1 G / norm held fixed.
                    backpropEndGradient(field, a, w, t, MinvG / norm, residual, gradient);
                }
                return residual;
            }

            /** work(i) for every i in [0, count) on \p threads OpenMP threads, one item at a time in order of
                arrival; the first exception an item throws is rethrown once all have stopped (an exception must
                not leave the parallel region: std::terminate). */
            template <class Work>
            void parallelItems(int count, unsigned int threads, const Work &work)
            {
                std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
                for (int i = 0; i < count; ++i)
                {
                    try
                    {
                        work(i);
                    }
                    catch (...)
                    {
#pragma omp critical(ompl_kef_training_failure)
                        if (!failure)
                        {
                            failure = std::current_exception();
                        }
                    }
                }
                if (failure)
                {
                    std::rethrow_exception(failure);
                }
            }

            unsigned int resolveThreads(unsigned int threads)
            {
                if (threads == 0)
                {
                    threads = std::max(1u, std::thread::hardware_concurrency());
                }
                return threads;
            }
        }  // namespace

        std::string toString(PairDistance d)
        {
            switch (d)
            {
                case PairDistance::EUCLIDEAN:
                    return "euclidean";
                case PairDistance::MEAN_MASS_MATRIX:
                    return "mean-metric";
                case PairDistance::MIDPOINT_MASS_MATRIX:
                    return "midpoint-metric";
            }
            return "?";
        }

        PairDistance parsePairDistance(const std::string &text)
        {
            for (PairDistance d :
                 {PairDistance::EUCLIDEAN, PairDistance::MEAN_MASS_MATRIX, PairDistance::MIDPOINT_MASS_MATRIX})
            {
                if (toString(d) == text)
                {
                    return d;
                }
            }
            throw Exception("pair distance '" + text + "'",
                            "unknown; expected euclidean, mean-metric or midpoint-metric");
        }

        namespace
        {
            /** The eikonal loss of one batch in LOSS_CHUNKS chunks: run() sums chunk k on its own (any thread, in
                any order), finish() adds the chunks in order, so that the loss and its gradient do not depend on
                the thread count or on what else the threads compute meanwhile (train() runs the anchors' terms
                beside the chunks). */
            class EikonalChunks
            {
            public:
                EikonalChunks(const NeuralEnergyField &field, const robots::RobotModel &robot,
                              const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                              bool wantGradient)
                    : field_(field),
                      robot_(robot),
                      q1_(q1),
                      q2_(q2),
                      wantGradient_(wantGradient),
                      chunkGrad_(LOSS_CHUNKS),
                      chunkSum_(LOSS_CHUNKS, 0.0),
                      chunkCount_(LOSS_CHUNKS, 0)
                {
                    const Eigen::Index n = field.dimension();
                    if (q1.rows() != n || q2.rows() != n || q1.cols() != q2.cols() || robot.dimension() != n)
                    {
                        throw Exception("eikonal loss batch", "expected two " + std::to_string(n) +
                                                                  "-row matrices of equal width and a robot of that "
                                                                  "dimension");
                    }
                }

                void run(unsigned int k)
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
                                                       wantGradient_ ? chunkGrad_[k].data() : nullptr);
                        if (std::isfinite(res))
                        {
                            chunkSum_[k] += res * res;
                            ++chunkCount_[k];
                        }
                    }
                }

                double finish(Eigen::VectorXd *gradient) const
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

            private:
                const NeuralEnergyField &field_;
                const robots::RobotModel &robot_;
                const Eigen::Ref<const Eigen::MatrixXd> q1_, q2_;
                const bool wantGradient_;
                std::vector<Eigen::VectorXd> chunkGrad_;
                std::vector<double> chunkSum_;
                std::vector<long> chunkCount_;
            };
        }  // namespace

        double eikonalLoss(const NeuralEnergyField &field, const robots::RobotModel &robot,
                           const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                           Eigen::VectorXd *gradient, unsigned int threads)
        {
            EikonalChunks chunks(field, robot, q1, q2, gradient != nullptr);
            threads = resolveThreads(threads);
            parallelItems(static_cast<int>(LOSS_CHUNKS), threads,
                          [&chunks](int k) { chunks.run(static_cast<unsigned int>(k)); });
            return chunks.finish(gradient);
        }

        Eigen::VectorXd eikonalResiduals(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q2)
        {
            EndWork w(field);
            w.a.resize(field.dimension());
            auto data = robot.createData();
            Eigen::VectorXd out(q1.cols());
            for (Eigen::Index k = 0; k < q1.cols(); ++k)
            {
                const Eigen::VectorXd a = q1.col(k), b = q2.col(k);
                out[k] = std::abs(endResidual(field, robot, *data, a.data(), b.data(), w, nullptr));
            }
            return out;
        }

        namespace
        {
            /** True on the thread that entered the parallel region (OpenMP's thread 0), or without OpenMP. */
            bool isCallingThread()
            {
#ifdef _OPENMP
                return omp_get_thread_num() == 0;
#else
                return true;
#endif
            }
        }  // namespace

        DistanceAnchors geodesicAnchors(const robots::RobotModel &robot, unsigned int geodesics, double margin,
                                        std::uint64_t seed, unsigned int threads,
                                        const std::function<void(unsigned int)> &progress)
        {
            if (!(margin >= 0.0))
            {
                throw Exception("distance anchors", "expected a non-negative margin");
            }
            const unsigned int n = robot.dimension();
            const Eigen::VectorXd &lower = robot.lowerBounds(), &upper = robot.upperBounds();
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || !(upper[i] - lower[i] > 2.0 * margin))
                {
                    throw Exception("distance anchors", "joint " + std::to_string(i) + " of robot '" + robot.name() +
                                                            "': expected finite bounds more than twice the margin " +
                                                            std::to_string(margin) + " apart");
                }
            }
            // End points first, from one generator in order, so that the parallel part below is deterministic.
            SplitMix64 rng(seed);
            std::vector<Eigen::VectorXd> from(geodesics, Eigen::VectorXd(n)), to(geodesics, Eigen::VectorXd(n));
            for (unsigned int g = 0; g < geodesics; ++g)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    from[g][i] = lower[i] + margin + rng.uniform() * (upper[i] - lower[i] - 2.0 * margin);
                    to[g][i] = lower[i] + margin + rng.uniform() * (upper[i] - lower[i] - 2.0 * margin);
                }
            }
            constexpr unsigned int STRIDE = 8;
            constexpr unsigned int PER_GEODESIC = 1 + 2 * (64 / STRIDE - 1);  // end pair, then both families
            DistanceAnchors anchors;
            anchors.q1.resize(n, static_cast<Eigen::Index>(geodesics) * PER_GEODESIC);
            anchors.q2.resizeLike(anchors.q1);
            anchors.distance = Eigen::VectorXd::Constant(anchors.q1.cols(), -1.0);
            anchors.gradient1 = Eigen::MatrixXd::Constant(n, anchors.q1.cols(), std::nan(""));
            threads = resolveThreads(threads);
            std::atomic<unsigned int> done{0};
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
            for (int g = 0; g < static_cast<int>(geodesics); ++g)
            {
                if (progress && isCallingThread())
                {
                    progress(done.load());  // the calling thread only: the callback need not be thread-safe
                }
                robots::DiscreteGeodesicOptions o;
                const robots::DiscreteGeodesicResult r = robots::minimizeDiscreteGeodesic(robot, {from[g], to[g]}, o);
                auto data = robot.createData();
                const robots::JointPath &path = r.path;
                std::vector<double> arc(path.size(), 0.0);
                for (std::size_t k = 1; k < path.size(); ++k)
                {
                    arc[k] = arc[k - 1] + robots::segmentMetricLength(robot, *data, path[k - 1], path[k], o.quadrature);
                }
                const double total = arc.back();
                Eigen::Index col = static_cast<Eigen::Index>(g) * PER_GEODESIC;
                auto add = [&](std::size_t i, std::size_t j)
                {
                    if (col < static_cast<Eigen::Index>(g + 1) * PER_GEODESIC && i < j)
                    {
                        anchors.q1.col(col) = path[i];
                        anchors.q2.col(col) = path[j];
                        anchors.distance[col] = arc[j] - arc[i];
                        // The direction at path[i] towards path[j]: central difference inside, forward at the start.
                        const Eigen::VectorXd t = path[i + 1] - path[i > 0 ? i - 1 : i];
                        const Eigen::MatrixXd &M = robots::computeMassMatrix(robot, *data, path[i]);
                        const Eigen::VectorXd Mt = M * t;
                        const double speed = std::sqrt(t.dot(Mt));
                        if (speed > 0.0)
                        {
                            anchors.gradient1.col(col) = -Mt / speed;
                        }
                        ++col;
                    }
                };
                add(0, path.size() - 1);
                if (std::isfinite(total))
                {
                    for (std::size_t k = STRIDE; k + 1 < path.size(); k += STRIDE)
                    {
                        add(0, k);
                        add(k, path.size() - 1);
                    }
                }
                ++done;
            }
            if (progress)
            {
                progress(geodesics);
            }
            // Keep the filled columns, in order.
            Eigen::Index kept = 0;
            for (Eigen::Index c = 0; c < anchors.distance.size(); ++c)
            {
                if (anchors.distance[c] > 0.0 && std::isfinite(anchors.distance[c]))
                {
                    anchors.q1.col(kept) = anchors.q1.col(c);
                    anchors.q2.col(kept) = anchors.q2.col(c);
                    anchors.distance[kept] = anchors.distance[c];
                    anchors.gradient1.col(kept) = anchors.gradient1.col(c);
                    ++kept;
                }
            }
            anchors.q1.conservativeResize(Eigen::NoChange, kept);
            anchors.q2.conservativeResize(Eigen::NoChange, kept);
            anchors.distance.conservativeResize(kept);
            anchors.gradient1.conservativeResize(Eigen::NoChange, kept);
            return anchors;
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
                throw Exception("anchor gradient loss batch",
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
                          const Eigen::Ref<const Eigen::VectorXd> &distance, Eigen::VectorXd *gradient)
        {
            const Eigen::Index n = field.dimension();
            if (q1.rows() != n || q2.rows() != n || q1.cols() != q2.cols() || distance.size() != q1.cols())
            {
                throw Exception("anchor loss batch", "expected two " + std::to_string(n) +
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
                const double err = 0.5 * r * c * (softplus(u1) + softplus(u2)) / d - 1.0;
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

        double typicalMetricSpeed(const robots::RobotModel &robot)
        {
            SplitMix64 rng(0x6b6566ULL);
            auto data = robot.createData();
            const unsigned int n = robot.dimension();
            Eigen::VectorXd q(n);
            double sum = 0.0;
            constexpr int SAMPLES = 256;
            for (int s = 0; s < SAMPLES; ++s)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    q[i] = robot.lowerBounds()[i] + rng.uniform() * (robot.upperBounds()[i] - robot.lowerBounds()[i]);
                }
                sum += std::sqrt(robots::computeMassMatrix(robot, *data, q).trace() / n);
            }
            return sum / SAMPLES;
        }

        Eigen::MatrixXd meanMassMatrix(const robots::RobotModel &robot)
        {
            SplitMix64 rng(0x6b6566ULL);
            auto data = robot.createData();
            const unsigned int n = robot.dimension();
            Eigen::VectorXd q(n);
            Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
            constexpr int SAMPLES = 256;
            for (int s = 0; s < SAMPLES; ++s)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    q[i] = robot.lowerBounds()[i] + rng.uniform() * (robot.upperBounds()[i] - robot.lowerBounds()[i]);
                }
                sum += robots::computeMassMatrix(robot, *data, q);
            }
            sum /= SAMPLES;
            return 0.5 * (sum + sum.transpose());
        }

        std::shared_ptr<NeuralEnergyField> trainEikonalField(
            const robots::RobotModelConstPtr &robot, const NetworkArchitecture &architecture,
            const TrainingOptions &options, const std::function<void(const TrainingProgress &)> &progress)
        {
            if (!robot)
            {
                throw Exception("training", "no robot model");
            }
            if (architecture.joints != robot->dimension())
            {
                throw Exception("training architecture", std::to_string(architecture.joints) + " joints; robot '" +
                                                             robot->name() + "' has " +
                                                             std::to_string(robot->dimension()));
            }
            // Infinite rates or weights would make every step's gradient or update non-finite: Adam would skip
            // them all and return the untrained network without a word.
            const auto finite = [](double v) { return std::isfinite(v); };
            if (options.batchSize == 0 || !(options.malaFraction >= 0.0 && options.malaFraction <= 1.0) ||
                !(options.learningRate > 0.0 && finite(options.learningRate)) ||
                !(options.finalLearningRate > 0.0 && finite(options.finalLearningRate)) ||
                (options.malaFraction > 0.0 && options.malaChains == 0) ||
                (options.anchorGeodesics > 0 &&
                 (!(options.anchorWeight >= 0.0 && finite(options.anchorWeight)) ||
                  !(options.anchorGradientWeight >= 0.0 && finite(options.anchorGradientWeight)) ||
                  options.anchorBatch == 0)))
            {
                throw Exception("training options",
                                "expected batch size >= 1, MALA fraction in [0, 1], finite positive "
                                "learning rates, at least one MALA chain, and with anchors finite non-negative "
                                "anchor weights and an anchor batch >= 1");
            }
            const unsigned int n = robot->dimension();
            // The batch's pair coordinates (two n x B matrices) are allocated at once: refuse a batch that cannot
            // fit in the available memory before allocating it (a huge batch would otherwise end in bad_alloc, or
            // in the kernel's out-of-memory killer).
            const double batchBytes = 2.0 * n * static_cast<double>(options.batchSize) * sizeof(double);
            const std::size_t available = FastMarching::availableMemory();
            if (available != 0 && batchBytes > 0.5 * static_cast<double>(available))
            {
                std::ostringstream what;
                what << "a batch of " << options.batchSize << " pairs needs " << batchBytes
                     << " bytes of pair coordinates; expected at most half of the " << available
                     << " bytes of available memory";
                throw Exception("training options", what.str());
            }
            const Eigen::VectorXd &lower = robot->lowerBounds(), &upper = robot->upperBounds();
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]))
                {
                    throw Exception("training", "joint " + std::to_string(i) + " of robot '" + robot->name() +
                                                    "' has no finite bounds");
                }
            }
            SplitMix64 rng(options.seed);
            EikonalNetwork network(architecture);
            network.initialise(rng.next());
            Eigen::VectorXd theta = network.parameters();
            theta[theta.size() - 1] = std::log(std::exp(1.0) - 1.0);  // softplus(u) = 1 at the start
            if (options.initialParameters.size() > 0)
            {
                if (options.initialParameters.size() != theta.size() || !options.initialParameters.allFinite())
                {
                    throw Exception("training initial parameters",
                                    std::to_string(options.initialParameters.size()) +
                                        " values; expected the architecture's " + std::to_string(theta.size()) +
                                        ", all finite");
                }
                theta = options.initialParameters;
            }
            network.setParameters(theta);
            std::shared_ptr<NeuralEnergyField> field;
            switch (options.pairDistance)
            {
                case PairDistance::EUCLIDEAN:
                    field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network,
                                                                typicalMetricSpeed(*robot));
                    break;
                case PairDistance::MEAN_MASS_MATRIX:
                    field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network, 1.0,
                                                                meanMassMatrix(*robot));
                    break;
                case PairDistance::MIDPOINT_MASS_MATRIX:
                    field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network, 1.0, robot);
                    break;
            }
            auto uniform = [&](Eigen::Ref<Eigen::VectorXd> q)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    q[i] = lower[i] + rng.uniform() * (upper[i] - lower[i]);
                }
            };

            // Riemannian MALA chains (Sec. III-C), started uniformly and burnt in.
            RiemannianMala mala(robot, options.malaStepSize);
            std::vector<RiemannianMala::Chain> chains;
            const unsigned int chainCount = options.malaFraction > 0.0 ? options.malaChains : 0;
            Eigen::VectorXd q(n);
            for (unsigned int c = 0; c < chainCount; ++c)
            {
                uniform(q);
                chains.push_back(mala.start(q));
                for (int s = 0; s < 50; ++s)
                {
                    mala.step(chains.back(), rng);
                }
            }

            const unsigned int threads = resolveThreads(options.threads);
            // Distance anchors, from a generator of their own so that the training pairs do not depend on them.
            TrainingProgress p;
            p.steps = options.steps;
            p.anchorsTotal = options.anchorGeodesics;
            const auto anchorStart = std::chrono::steady_clock::now();
            auto anchorProgress = [&](unsigned int done)
            {
                if (progress)
                {
                    p.anchorsDone = done;
                    p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - anchorStart).count();
                    p.eta = done > 0 ? p.elapsed / done * (options.anchorGeodesics - done) : 0.0;
                    progress(p);
                }
            };
            const DistanceAnchors anchors =
                options.anchorGeodesics > 0 ? geodesicAnchors(*robot, options.anchorGeodesics, options.anchorMargin,
                                                              options.seed ^ ANCHOR_SEED_SALT, threads, anchorProgress)
                                            : DistanceAnchors{};
            const Eigen::Index anchorCount = anchors.distance.size();
            Eigen::MatrixXd a1(n, options.anchorBatch), a2(n, options.anchorBatch);
            Eigen::MatrixXd ag(n, options.anchorBatch);
            Eigen::VectorXd ad(options.anchorBatch), anchorGrad, anchorGradientGrad;

            const unsigned int B = options.batchSize;
            const unsigned int malaPairs =
                static_cast<unsigned int>(std::lround(options.malaFraction * static_cast<double>(B)));
            Eigen::MatrixXd q1(n, B), q2(n, B);
            Eigen::VectorXd grad, m1 = Eigen::VectorXd::Zero(theta.size()), m2 = Eigen::VectorXd::Zero(theta.size());
            constexpr double BETA1 = 0.9, BETA2 = 0.999, ADAM_EPS = 1e-8;
            const auto t0 = std::chrono::steady_clock::now();
            for (unsigned int step = 1; step <= options.steps; ++step)
            {
                for (unsigned int k = 0; k < B; ++k)
                {
                    if (k < malaPairs)
                    {
                        // Wrapped: on a continuous joint a chain runs on the real line, the field's domain is
                        // the joint box (a no-op for bounded joints: the shipped models' bits are unchanged).
                        q1.col(k) = mala.wrapped(chains[rng.below(chains.size())].q);
                        q2.col(k) = mala.wrapped(chains[rng.below(chains.size())].q);
                    }
                    else
                    {
                        uniform(q1.col(k));
                        uniform(q2.col(k));
                    }
                }
                for (auto &chain : chains)
                {
                    mala.step(chain, rng);
                }
                if (anchorCount > 0)
                {
                    for (unsigned int k = 0; k < options.anchorBatch; ++k)
                    {
                        const auto col = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(anchorCount)));
                        a1.col(k) = anchors.q1.col(col);
                        a2.col(k) = anchors.q2.col(col);
                        ad[k] = anchors.distance[col];
                        ag.col(k) = anchors.gradient1.col(col);
                    }
                }
                // The anchors' two terms run beside the eikonal loss's chunks, each whole on one thread (items 0
                // and 1, so that the longest starts first; they used to run after the chunks while the other
                // threads waited). Every term is summed as before and added in the same order, so the step is
                // bit-identical to the sequential one for every thread count.
                const bool valueTerm = anchorCount > 0;
                const bool gradientTerm = anchorCount > 0 && options.anchorGradientWeight > 0.0;
                double anchorValue = 0.0, anchorGradientValue = 0.0;
                EikonalChunks chunks(*field, *robot, q1, q2, true);
                parallelItems(static_cast<int>(LOSS_CHUNKS) + 2, threads,
                              [&](int item)
                              {
                                  if (item == 0)
                                  {
                                      if (gradientTerm)
                                      {
                                          anchorGradientValue =
                                              anchorGradientLoss(*field, *robot, a1, a2, ag, &anchorGradientGrad);
                                      }
                                  }
                                  else if (item == 1)
                                  {
                                      if (valueTerm)
                                      {
                                          anchorValue = anchorLoss(*field, a1, a2, ad, &anchorGrad);
                                      }
                                  }
                                  else
                                  {
                                      chunks.run(static_cast<unsigned int>(item - 2));
                                  }
                              });
                const double loss = chunks.finish(&grad);
                if (valueTerm)
                {
                    grad += options.anchorWeight * anchorGrad;
                }
                if (gradientTerm)
                {
                    grad += options.anchorGradientWeight * anchorGradientGrad;
                }
                // Learning-rate schedule: linear warm-up, then cosine decay to finalLearningRate.
                double lr;
                if (step <= options.warmupSteps)
                {
                    lr = options.learningRate * step / std::max(1u, options.warmupSteps);
                }
                else
                {
                    const double span = std::max(1u, options.steps - options.warmupSteps);
                    const double x = std::min(1.0, (step - options.warmupSteps) / span);
                    lr = options.finalLearningRate +
                         0.5 * (options.learningRate - options.finalLearningRate) * (1.0 + std::cos(M_PI * x));
                }
                if (grad.allFinite())
                {
                    m1 = BETA1 * m1 + (1.0 - BETA1) * grad;
                    m2 = BETA2 * m2 + (1.0 - BETA2) * grad.cwiseAbs2();
                    const double c1 = 1.0 - std::pow(BETA1, step), c2 = 1.0 - std::pow(BETA2, step);
                    theta.array() -= lr * (m1.array() / c1) / ((m2.array() / c2).sqrt() + ADAM_EPS);
                    field->setParameters(theta);
                }
                if (progress)
                {
                    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    unsigned long acc = 0, prop = 0;
                    for (const auto &chain : chains)
                    {
                        acc += chain.accepted;
                        prop += chain.proposed;
                    }
                    p.step = step;
                    p.loss = loss;
                    p.learningRate = lr;
                    p.elapsed = elapsed;
                    p.pairsPerSecond = elapsed > 0.0 ? step * static_cast<double>(B) / elapsed : 0.0;
                    p.eta = elapsed / step * (options.steps - step);
                    p.malaAcceptance = prop > 0 ? static_cast<double>(acc) / prop : 0.0;
                    p.anchorLoss = anchorValue;
                    p.anchorGradientLoss = anchorGradientValue;
                    progress(p);
                }
            }
            return field;
        }
    }  // namespace field
}  // namespace ompl_kef
