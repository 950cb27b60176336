/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/EikonalNetwork.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <cmath>

#include "DenseKernels.h"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            using RowMajorMap =
                Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
            using RowMajorMutMap = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
            using VecMap = Eigen::Map<Eigen::VectorXd>;
            using ConstVecMap = Eigen::Map<const Eigen::VectorXd>;

            inline double sigmoid(double z)
            {
                if (z >= 0.0)
                {
                    return 1.0 / (1.0 + std::exp(-z));
                }
                const double e = std::exp(z);
                return e / (1.0 + e);
            }

            /** phi(z), phi'(z), phi''(z) of a hidden activation. */
            inline void activate(Activation a, double z, double &f, double &d1, double &d2)
            {
                switch (a)
                {
                    case Activation::TANH:
                    {
                        f = std::tanh(z);
                        d1 = 1.0 - f * f;
                        d2 = -2.0 * f * d1;
                        return;
                    }
                    case Activation::SOFTPLUS:
                    {
                        f = z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z));
                        d1 = sigmoid(z);
                        d2 = d1 * (1.0 - d1);
                        return;
                    }
                    case Activation::SILU:
                    {
                        const double s = sigmoid(z);
                        f = z * s;
                        d1 = s + z * s * (1.0 - s);
                        d2 = s * (1.0 - s) * (2.0 + z * (1.0 - 2.0 * s));
                        return;
                    }
                }
                f = d1 = d2 = 0.0;
            }
            // Matrix-vector kernels of the single-input passes. On x86-64 CPUs with AVX2 and FMA (checked once at
            // run time, so the library still runs on any x86-64) hand-written 256-bit kernels; elsewhere Eigen's.
#if defined(__GNUC__) && defined(__x86_64__)
            __attribute__((target("avx2,fma"))) inline double horizontalSum(__m256d v)
            {
                const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
                const __m128d s = _mm_add_pd(lo, hi);
                return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
            }

            /** y = W x, W row-major rows x cols: four rows at a time share each load of x. */
            __attribute__((target("avx2,fma"))) void matVecAvx2(const double *W, const double *x, double *y,
                                                                unsigned int rows, unsigned int cols)
            {
                unsigned int i = 0;
                for (; i + 4 <= rows; i += 4)
                {
                    const double *w0 = W + static_cast<std::size_t>(i) * cols;
                    const double *w1 = w0 + cols, *w2 = w1 + cols, *w3 = w2 + cols;
                    __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, a3 = a0;
                    unsigned int j = 0;
                    for (; j + 4 <= cols; j += 4)
                    {
                        const __m256d xv = _mm256_loadu_pd(x + j);
                        a0 = _mm256_fmadd_pd(_mm256_loadu_pd(w0 + j), xv, a0);
                        a1 = _mm256_fmadd_pd(_mm256_loadu_pd(w1 + j), xv, a1);
                        a2 = _mm256_fmadd_pd(_mm256_loadu_pd(w2 + j), xv, a2);
                        a3 = _mm256_fmadd_pd(_mm256_loadu_pd(w3 + j), xv, a3);
                    }
                    double s0 = horizontalSum(a0), s1 = horizontalSum(a1), s2 = horizontalSum(a2),
                           s3 = horizontalSum(a3);
                    for (; j < cols; ++j)
                    {
                        s0 += w0[j] * x[j];
                        s1 += w1[j] * x[j];
                        s2 += w2[j] * x[j];
                        s3 += w3[j] * x[j];
                    }
                    y[i] = s0;
                    y[i + 1] = s1;
                    y[i + 2] = s2;
                    y[i + 3] = s3;
                }
                for (; i < rows; ++i)
                {
                    const double *w0 = W + static_cast<std::size_t>(i) * cols;
                    __m256d a0 = _mm256_setzero_pd();
                    unsigned int j = 0;
                    for (; j + 4 <= cols; j += 4)
                    {
                        a0 = _mm256_fmadd_pd(_mm256_loadu_pd(w0 + j), _mm256_loadu_pd(x + j), a0);
                    }
                    double s0 = horizontalSum(a0);
                    for (; j < cols; ++j)
                    {
                        s0 += w0[j] * x[j];
                    }
                    y[i] = s0;
                }
            }

            /** y = W^T v, W row-major rows x cols: one axpy per row of W. */
            __attribute__((target("avx2,fma"))) void matTransposeVecAvx2(const double *W, const double *v, double *y,
                                                                         unsigned int rows, unsigned int cols)
            {
                std::fill(y, y + cols, 0.0);
                for (unsigned int i = 0; i < rows; ++i)
                {
                    const double *w = W + static_cast<std::size_t>(i) * cols;
                    const __m256d vi = _mm256_set1_pd(v[i]);
                    unsigned int j = 0;
                    for (; j + 4 <= cols; j += 4)
                    {
                        _mm256_storeu_pd(y + j, _mm256_fmadd_pd(_mm256_loadu_pd(w + j), vi, _mm256_loadu_pd(y + j)));
                    }
                    for (; j < cols; ++j)
                    {
                        y[j] += w[j] * v[i];
                    }
                }
            }

            /** G += a x^T, then G += b y^T (G row-major rows x cols) in one pass over G: per entry
                g = (g + a_i x_j) + b_i y_j, each product and each sum rounded on its own (AVX without FMA, which
                must not fuse them), the arithmetic of Eigen's two outer-product updates, entry by entry. So the
                training's results keep their bits (the shipped models are reproduced by their commands). */
#if defined(__clang__)
#define OMPL_KEF_AVX2_NO_FMA __attribute__((target("avx2")))  // clang contracts only within an expression
#else
#define OMPL_KEF_AVX2_NO_FMA __attribute__((target("avx2,no-fma")))  // even if the build's flags enable FMA
#endif
            OMPL_KEF_AVX2_NO_FMA void addTwoOuterProductsAvx2(double *G, const double *a, const double *x,
                                                              const double *b, const double *y, unsigned int rows,
                                                              unsigned int cols)
            {
                for (unsigned int i = 0; i < rows; ++i)
                {
                    double *g = G + static_cast<std::size_t>(i) * cols;
                    const __m256d ai = _mm256_set1_pd(a[i]), bi = _mm256_set1_pd(b[i]);
                    unsigned int j = 0;
                    for (; j + 4 <= cols; j += 4)
                    {
                        __m256d gv = _mm256_loadu_pd(g + j);
                        gv = _mm256_add_pd(gv, _mm256_mul_pd(ai, _mm256_loadu_pd(x + j)));
                        gv = _mm256_add_pd(gv, _mm256_mul_pd(bi, _mm256_loadu_pd(y + j)));
                        _mm256_storeu_pd(g + j, gv);
                    }
                    for (; j < cols; ++j)
                    {
                        // Each product its own statement: clang contracts a * b + c written as one expression.
                        const double ax = a[i] * x[j];
                        const double t = g[j] + ax;
                        const double by = b[i] * y[j];
                        g[j] = t + by;
                    }
                }
            }

            bool haveAvx2()
            {
                static const bool have = __builtin_cpu_supports("avx2");
                return have;
            }

            bool haveAvx2Fma()
            {
                static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
                return have;
            }
#endif

            /** y = W x (W row-major rows x cols). */
            inline void matVec(const double *W, const double *x, double *y, unsigned int rows, unsigned int cols)
            {
#if defined(__GNUC__) && defined(__x86_64__)
                if (haveAvx2Fma())
                {
                    matVecAvx2(W, x, y, rows, cols);
                    return;
                }
#endif
                VecMap(y, rows).noalias() = RowMajorMap(W, rows, cols) * ConstVecMap(x, cols);
            }

            /** y = W^T v (W row-major rows x cols). */
            inline void matTransposeVec(const double *W, const double *v, double *y, unsigned int rows,
                                        unsigned int cols)
            {
#if defined(__GNUC__) && defined(__x86_64__)
                if (haveAvx2Fma())
                {
                    matTransposeVecAvx2(W, v, y, rows, cols);
                    return;
                }
#endif
                VecMap(y, cols).noalias() = RowMajorMap(W, rows, cols).transpose() * ConstVecMap(v, rows);
            }

            /** G += a x^T, then G += b y^T (G row-major rows x cols). */
            inline void addTwoOuterProducts(double *G, const double *a, const double *x, const double *b,
                                            const double *y, unsigned int rows, unsigned int cols)
            {
#if defined(__GNUC__) && defined(__x86_64__)
                if (haveAvx2())
                {
                    addTwoOuterProductsAvx2(G, a, x, b, y, rows, cols);
                    return;
                }
#endif
                RowMajorMutMap gW(G, rows, cols);
                gW.noalias() += ConstVecMap(a, rows) * ConstVecMap(x, cols).transpose();
                gW.noalias() += ConstVecMap(b, rows) * ConstVecMap(y, cols).transpose();
            }

            /** phi'(z), phi''(z) from z and h = phi(z) (recorded on a tape): tanh needs no transcendental. */
            inline void derivatives(Activation a, double z, double h, double &d1, double &d2)
            {
                if (a == Activation::TANH)
                {
                    d1 = 1.0 - h * h;
                    d2 = -2.0 * h * d1;
                    return;
                }
                double f;
                activate(a, z, f, d1, d2);
            }

            /** h = phi(z) in place over \p w entries with Eigen's vectorised exp (tanh z = 1 - 2 / (exp(2 z) + 1),
                the formula of the batched pass, so that single and batched queries agree). */
            inline void activateInPlace(Activation a, double *z, unsigned int w)
            {
                Eigen::Map<Eigen::ArrayXd> x(z, w);
                switch (a)
                {
                    case Activation::TANH:
                        x = 1.0 - 2.0 / ((2.0 * x).exp() + 1.0);
                        return;
                    case Activation::SOFTPLUS:
                        x = x.cwiseMax(0.0) + (-x.abs()).exp().log1p();
                        return;
                    case Activation::SILU:
                        x = x / (1.0 + (-x).exp());
                        return;
                }
            }

            /** In place over the w x columns block \p H of pre-activations: H = phi(H), and D = phi'(H) (same
                shape) when \p wantDerivative (always for activations without a kernel). */
            void activateColumns(Activation a, double *H, double *D, bool wantDerivative, int w, std::size_t columns)
            {
                const int C = static_cast<int>(columns);
                if (a == Activation::TANH)
                {
                    kernels::tanhInPlace(H, wantDerivative ? D : nullptr, w, w, C);
                }
                else if (a == Activation::SILU)
                {
                    kernels::siluInPlace(H, wantDerivative ? D : nullptr, w, w, C);
                }
                else
                {
                    for (std::size_t k = 0; k < static_cast<std::size_t>(w) * columns; ++k)
                    {
                        double f, d1, d2;
                        activate(a, H[k], f, d1, d2);
                        H[k] = f;
                        D[k] = d1;
                    }
                }
            }

            /** gradX = W_1^T bar for the C columns (\p WT: W_1 row-major, that is W_1^T column-major, w x wPrev).
                The input rows: all, or with \p pairHalves (C even) a run of whole packs that covers each column's
                half (rows [0, m) and [wPrev - m, wPrev), m the half rounded up to 8 rows; the kernels give an entry
                the same bits whatever rows are computed with it). */
            void inputGradientColumns(const double *WT, const double *bar, double *gradX, int w, int wPrev, int C,
                                      bool pairHalves)
            {
                const int m = std::min(wPrev, (wPrev / 2 + 7) / 8 * 8);
                if (pairHalves && C % 2 == 0 && m < wPrev)
                {
                    const int half = C / 2;
                    kernels::multiply(WT, wPrev, bar, w, gradX, wPrev, m, w, half, nullptr);
                    kernels::multiply(WT + (wPrev - m), wPrev, bar + static_cast<std::size_t>(half) * w, w,
                                      gradX + static_cast<std::size_t>(half) * wPrev + (wPrev - m), wPrev, m, w, half,
                                      nullptr);
                }
                else
                {
                    kernels::multiply(WT, wPrev, bar, w, gradX, wPrev, wPrev, w, C, nullptr);
                }
            }
        }  // namespace

        const char *queryKernels()
        {
            return kernels::implementation();
        }

        std::string toString(Activation a)
        {
            switch (a)
            {
                case Activation::TANH:
                    return "tanh";
                case Activation::SOFTPLUS:
                    return "softplus";
                case Activation::SILU:
                    return "silu";
            }
            return "?";
        }

        std::string toString(InputFeatures f)
        {
            return f == InputFeatures::JOINTS ? "joints" : "joints-sin-cos";
        }

        Activation parseActivation(const std::string &text)
        {
            for (Activation a : {Activation::TANH, Activation::SOFTPLUS, Activation::SILU})
            {
                if (toString(a) == text)
                {
                    return a;
                }
            }
            throw util::Exception("activation '" + text + "'", "unknown; expected tanh, softplus or silu");
        }

        InputFeatures parseInputFeatures(const std::string &text)
        {
            for (InputFeatures f : {InputFeatures::JOINTS, InputFeatures::JOINTS_SIN_COS})
            {
                if (toString(f) == text)
                {
                    return f;
                }
            }
            throw util::Exception("input features '" + text + "'", "unknown; expected joints or joints-sin-cos");
        }

        unsigned int NetworkArchitecture::featuresPerConfiguration() const
        {
            return features == InputFeatures::JOINTS ? joints : 3 * joints;
        }

        std::size_t NetworkArchitecture::parameterCount() const
        {
            std::size_t count = 0;
            std::size_t in = inputSize();
            for (unsigned int w : hidden)
            {
                count += (in + 1) * w;
                in = w;
            }
            return count + in + 1;
        }

        void NetworkArchitecture::check() const
        {
            // joints first: inputSize() (2 or 6 times joints, in unsigned) could wrap around for a huge count.
            const unsigned int perJoint = features == InputFeatures::JOINTS ? 2 : 6;
            if (joints == 0 || joints > MAX_NETWORK_WIDTH / perJoint)
            {
                throw util::Exception("network architecture", "joints " + std::to_string(joints) +
                                                                  " out of range; expected 1.." +
                                                                  std::to_string(MAX_NETWORK_WIDTH / perJoint) +
                                                                  " with " + toString(features) + " features");
            }
            if (hidden.empty())
            {
                throw util::Exception("network architecture", "no hidden layer; expected at least one");
            }
            for (unsigned int w : hidden)
            {
                if (w == 0 || w > MAX_NETWORK_WIDTH)
                {
                    throw util::Exception("network architecture", "hidden width " + std::to_string(w) +
                                                                      " out of range; expected 1.." +
                                                                      std::to_string(MAX_NETWORK_WIDTH));
                }
            }
        }

        EikonalNetwork::EikonalNetwork(const NetworkArchitecture &architecture) : arch_(architecture)
        {
            arch_.check();
            widths_.push_back(arch_.inputSize());
            for (unsigned int w : arch_.hidden)
            {
                widths_.push_back(w);
            }
            widths_.push_back(1);
            std::size_t offset = 0;
            std::size_t tape = 0;
            tapeOffset_.push_back(0);
            tape += 2 * widths_[0];
            weightOffset_.push_back(0);
            biasOffset_.push_back(0);
            for (std::size_t l = 1; l < widths_.size(); ++l)
            {
                weightOffset_.push_back(offset);
                offset += static_cast<std::size_t>(widths_[l]) * widths_[l - 1];
                biasOffset_.push_back(offset);
                offset += widths_[l];
                tapeOffset_.push_back(tape);
                tape += 4 * widths_[l];
            }
            tapeOffset_.push_back(tape);
            if (std::max(querySize(), columnScratchSize(2)) > MAX_QUERY_SCRATCH)
            {
                throw util::Exception("network architecture",
                                      "needs " + std::to_string(std::max(querySize(), columnScratchSize(2))) +
                                          " doubles of query workspace; expected at most " +
                                          std::to_string(MAX_QUERY_SCRATCH) + " (use fewer or narrower layers)");
            }
            theta_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(offset));
            refreshColumnWeights();
        }

        void EikonalNetwork::setParameters(const Eigen::VectorXd &theta)
        {
            if (theta.size() != theta_.size())
            {
                throw util::Exception("network parameters", std::to_string(theta.size()) + " values; expected " +
                                                                std::to_string(theta_.size()));
            }
            if (!theta.allFinite())
            {
                throw util::Exception("network parameters", "a value is not finite");
            }
            theta_ = theta;
            refreshColumnWeights();
        }

        void EikonalNetwork::initialise(std::uint64_t seed)
        {
            util::SplitMix64 rng(seed);
            theta_.setZero();
            for (std::size_t l = 1; l < widths_.size(); ++l)
            {
                const double limit = std::sqrt(6.0 / static_cast<double>(widths_[l] + widths_[l - 1]));
                const std::size_t n = static_cast<std::size_t>(widths_[l]) * widths_[l - 1];
                for (std::size_t k = 0; k < n; ++k)
                {
                    theta_[static_cast<Eigen::Index>(weightOffset_[l] + k)] = limit * (2.0 * rng.uniform() - 1.0);
                }
            }
            refreshColumnWeights();
        }

        std::size_t EikonalNetwork::scratchSize() const
        {
            return 4 * static_cast<std::size_t>(*std::max_element(widths_.begin(), widths_.end()));
        }

        std::size_t EikonalNetwork::tapeSize() const
        {
            return tapeOffset_.back();
        }

        double EikonalNetwork::forward(const double *x, double *scratch) const
        {
            const std::size_t maxW = scratchSize() / 4;
            double *cur = scratch;
            double *next = scratch + maxW;
            std::copy(x, x + widths_[0], cur);
            const std::size_t last = widths_.size() - 1;
            for (std::size_t l = 1; l <= last; ++l)
            {
                const ConstVecMap b(theta_.data() + biasOffset_[l], widths_[l]);
                VecMap z(next, widths_[l]);
                matVec(theta_.data() + weightOffset_[l], cur, next, widths_[l], widths_[l - 1]);
                z += b;
                if (l < last)
                {
                    activateInPlace(arch_.activation, next, widths_[l]);
                }
                std::swap(cur, next);
            }
            return cur[0];
        }

        double EikonalNetwork::forwardTape(const double *x, double *tape) const
        {
            std::copy(x, x + widths_[0], tape);
            const std::size_t last = widths_.size() - 1;
            for (std::size_t l = 1; l <= last; ++l)
            {
                const unsigned int w = widths_[l];
                const double *hPrev = l == 1 ? tape : tape + tapeOffset_[l - 1] + widths_[l - 1];
                double *z = tape + tapeOffset_[l];
                double *h = z + w;
                VecMap zm(z, w);
                matVec(theta_.data() + weightOffset_[l], hPrev, z, w, widths_[l - 1]);
                zm += ConstVecMap(theta_.data() + biasOffset_[l], w);
                if (l < last)
                {
                    std::copy(z, z + w, h);
                    activateInPlace(arch_.activation, h, w);
                }
                else
                {
                    h[0] = z[0];
                }
            }
            return tape[tapeOffset_[last] + 1];
        }

        void EikonalNetwork::inputGradientFromTape(const double *tape, double *gradX, double *work) const
        {
            const std::size_t maxW = scratchSize() / 4;
            double *bar = work;  // dU/dh_l
            double *barPrev = work + maxW;
            const std::size_t last = widths_.size() - 1;
            bar[0] = 1.0;
            for (std::size_t l = last; l >= 1; --l)
            {
                const unsigned int w = widths_[l];
                const double *z = tape + tapeOffset_[l];
                if (l < last)
                {
                    const double *h = z + w;
                    double d1, d2;
                    for (unsigned int i = 0; i < w; ++i)
                    {
                        derivatives(arch_.activation, z[i], h[i], d1, d2);
                        bar[i] *= d1;
                    }
                }
                double *out = l == 1 ? gradX : barPrev;
                matTransposeVec(theta_.data() + weightOffset_[l], bar, out, w, widths_[l - 1]);
                std::swap(bar, barPrev);
            }
        }

        double EikonalNetwork::inputGradient(const double *x, double *gradX, double *scratch) const
        {
            double *tape = scratch + scratchSize();
            const double u = forwardTape(x, tape);
            inputGradientFromTape(tape, gradX, scratch);
            return u;
        }

        double EikonalNetwork::tangentFromTape(const double *v, double *tape) const
        {
            std::copy(v, v + widths_[0], tape + widths_[0]);
            const std::size_t last = widths_.size() - 1;
            for (std::size_t l = 1; l <= last; ++l)
            {
                const unsigned int w = widths_[l];
                const double *hdPrev = l == 1 ? tape + widths_[0] : tape + tapeOffset_[l - 1] + 3 * widths_[l - 1];
                const double *z = tape + tapeOffset_[l];
                double *zd = tape + tapeOffset_[l] + 2 * w;
                double *hd = zd + w;
                matVec(theta_.data() + weightOffset_[l], hdPrev, zd, w, widths_[l - 1]);
                if (l < last)
                {
                    const double *h = z + w;
                    double d1, d2;
                    for (unsigned int i = 0; i < w; ++i)
                    {
                        derivatives(arch_.activation, z[i], h[i], d1, d2);
                        hd[i] = d1 * zd[i];
                    }
                }
                else
                {
                    hd[0] = zd[0];
                }
            }
            return tape[tapeOffset_[last] + 3];
        }

        void EikonalNetwork::backwardFromTape(double alpha, double beta, const double *tape, double *gradTheta,
                                              double *work) const
        {
            const std::size_t maxW = scratchSize() / 4;
            double *hBar = work;
            double *hdBar = work + maxW;
            double *hBarPrev = work + 2 * maxW;
            double *hdBarPrev = work + 3 * maxW;
            const std::size_t last = widths_.size() - 1;
            hBar[0] = alpha;
            hdBar[0] = beta;
            for (std::size_t l = last; l >= 1; --l)
            {
                const unsigned int w = widths_[l];
                const unsigned int wPrev = widths_[l - 1];
                const double *z = tape + tapeOffset_[l];
                const double *zd = z + 2 * w;
                // hBar becomes zBar and hdBar becomes zdBar in place.
                if (l < last)
                {
                    const double *h = z + w;
                    double d1, d2;
                    for (unsigned int i = 0; i < w; ++i)
                    {
                        derivatives(arch_.activation, z[i], h[i], d1, d2);
                        hBar[i] = hBar[i] * d1 + hdBar[i] * d2 * zd[i];
                        hdBar[i] *= d1;
                    }
                }
                const double *hPrev = l == 1 ? tape : tape + tapeOffset_[l - 1] + wPrev;
                const double *hdPrev = l == 1 ? tape + wPrev : tape + tapeOffset_[l - 1] + 3 * wPrev;
                addTwoOuterProducts(gradTheta + weightOffset_[l], hBar, hPrev, hdBar, hdPrev, w, wPrev);
                VecMap(gradTheta + biasOffset_[l], w) += ConstVecMap(hBar, w);
                if (l > 1)
                {
                    matTransposeVec(theta_.data() + weightOffset_[l], hBar, hBarPrev, w, wPrev);
                    matTransposeVec(theta_.data() + weightOffset_[l], hdBar, hdBarPrev, w, wPrev);
                    std::swap(hBar, hBarPrev);
                    std::swap(hdBar, hdBarPrev);
                }
            }
        }
        std::size_t EikonalNetwork::columnScratchSize(std::size_t columns) const
        {
            std::size_t hidden = 0;
            for (unsigned int w : arch_.hidden)
            {
                hidden += w;
            }
            const std::size_t maxW = *std::max_element(widths_.begin(), widths_.end());
            return columns * (2 * hidden + 2 * maxW);
        }

        void EikonalNetwork::refreshColumnWeights()
        {
            columnWeights_.assign(static_cast<std::size_t>(theta_.size()), 0.0);
            for (std::size_t l = 1; l < widths_.size(); ++l)
            {
                const unsigned int rows = widths_[l], cols = widths_[l - 1];
                const double *W = theta_.data() + weightOffset_[l];
                double *Wc = columnWeights_.data() + weightOffset_[l];
                for (unsigned int i = 0; i < rows; ++i)
                {
                    for (unsigned int k = 0; k < cols; ++k)
                    {
                        Wc[static_cast<std::size_t>(k) * rows + i] = W[static_cast<std::size_t>(i) * cols + k];
                    }
                }
            }
        }

        void EikonalNetwork::evaluateColumns(const double *X, std::size_t columns, double *u, double *gradX,
                                             double *scratch, InputGradientRows rows) const
        {
            const int C = static_cast<int>(columns);
            const std::size_t last = widths_.size() - 1;
            const std::size_t maxW = *std::max_element(widths_.begin(), widths_.end());
            // scratch: H_l, D_l (w_l x C each) for every hidden layer, then two adjoint buffers of maxW x C.
            double *layer = scratch;
            const double *in = X;
            for (std::size_t l = 1; l < last; ++l)
            {
                const int w = static_cast<int>(widths_[l]);
                double *H = layer;
                double *D = H + static_cast<std::size_t>(w) * columns;
                // Z = W_l H_{l-1} + b_l, with W_l column-major so that each k reads one contiguous column.
                kernels::multiply(columnWeights_.data() + weightOffset_[l], w, in, widths_[l - 1], H, w, w,
                                  static_cast<int>(widths_[l - 1]), C, theta_.data() + biasOffset_[l]);
                activateColumns(arch_.activation, H, D, gradX != nullptr, w, columns);
                in = H;
                layer = D + static_cast<std::size_t>(w) * columns;
            }
            const int wLast = static_cast<int>(widths_[last - 1]);
            const double *wOut = theta_.data() + weightOffset_[last];
            kernels::multiply(wOut, 1, in, wLast, u, 1, 1, wLast, C, theta_.data() + biasOffset_[last]);
            if (gradX == nullptr)
            {
                return;
            }
            // Reverse pass: bar = du/dz of each hidden layer (D_l holds phi'(z_l)), down to the input.
            double *bar = layer;
            double *barNext = layer + maxW * columns;
            const double *D = in + static_cast<std::size_t>(wLast) * columns;
            for (int c = 0; c < C; ++c)
            {
                for (int k = 0; k < wLast; ++k)
                {
                    bar[k + c * wLast] = wOut[k] * D[k + c * wLast];
                }
            }
            const double *Dl = D;
            for (std::size_t l = last - 1; l >= 1; --l)
            {
                const int w = static_cast<int>(widths_[l]);
                const int wPrev = static_cast<int>(widths_[l - 1]);
                // W_l row-major is W_l^T column-major: bar_{l-1} = W_l^T bar_l.
                const double *WT = theta_.data() + weightOffset_[l];
                if (l == 1)
                {
                    inputGradientColumns(WT, bar, gradX, w, wPrev, C, rows == InputGradientRows::PAIR_HALVES);
                    break;
                }
                kernels::multiply(WT, wPrev, bar, w, barNext, wPrev, wPrev, w, C, nullptr);
                // The layout is H_{l-1}, D_{l-1}, H_l, D_l: step back from D_l to D_{l-1}.
                Dl = Dl - static_cast<std::size_t>(w) * columns - static_cast<std::size_t>(wPrev) * columns;
                for (std::size_t k = 0; k < static_cast<std::size_t>(wPrev) * columns; ++k)
                {
                    barNext[k] *= Dl[k];
                }
                std::swap(bar, barNext);
            }
        }

        EikonalNetwork::BatchWorkspace EikonalNetwork::createWorkspace(Eigen::Index capacity) const
        {
            BatchWorkspace ws;
            ws.x.resize(widths_[0], capacity);
            ws.gradX.resize(widths_[0], capacity);
            ws.u.resize(capacity);
            ws.scratch.resize(static_cast<Eigen::Index>(columnScratchSize(static_cast<std::size_t>(capacity))));
            return ws;
        }

        void EikonalNetwork::batch(BatchWorkspace &ws, Eigen::Index columns, bool gradient,
                                   InputGradientRows rows) const
        {
            // Every member is public: each one must hold the columns asked for (u and gradX are written).
            if (columns < 1 || columns > ws.x.cols() || ws.x.rows() != widths_[0] || ws.u.size() < columns ||
                (gradient && (ws.gradX.rows() != widths_[0] || ws.gradX.cols() < columns)) ||
                ws.scratch.size() < static_cast<Eigen::Index>(columnScratchSize(static_cast<std::size_t>(columns))))
            {
                throw util::Exception("neural batch workspace", "does not fit " + std::to_string(columns) +
                                                                    " inputs of this network; expected one from "
                                                                    "createWorkspace() with enough capacity");
            }
            evaluateColumns(ws.x.data(), static_cast<std::size_t>(columns), ws.u.data(),
                            gradient ? ws.gradX.data() : nullptr, ws.scratch.data(), rows);
        }
    }  // namespace neural
}  // namespace ompl_kef
