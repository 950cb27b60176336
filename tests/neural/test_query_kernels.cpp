/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The neural field's query kernels (src/neural/DenseKernels). CTest runs this executable with the best instruction
// set the CPU has (avx512 where it has it), then forced to avx2 and to portable code (OMPL_KEF_KERNELS); a set the
// CPU lacks is skipped.

#include <gtest/gtest.h>
#include <ompl_kef/neural/EikonalNetwork.h>
#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "DenseKernels.h"
#include "RandomNetwork.h"

using namespace ompl_kef;
using namespace ompl_kef::field;
using namespace ompl_kef::neural;

namespace
{
    /** Whether OMPL_KEF_KERNELS asks for a set this CPU does not have: the kernels' own check, which then refuses
        every query with ompl_kef::util::Exception. */
    bool requestedKernelsUnavailable()
    {
        try
        {
            ompl_kef::neural::queryKernels();
            return false;
        }
        catch (const ompl_kef::util::Exception &)
        {
            return true;
        }
    }

#define SKIP_UNLESS_KERNELS_AVAILABLE()                                                        \
    if (requestedKernelsUnavailable())                                                         \
    {                                                                                          \
        GTEST_SKIP() << "this CPU lacks OMPL_KEF_KERNELS=" << std::getenv("OMPL_KEF_KERNELS"); \
    }

    std::vector<double> randomValues(ompl_kef::util::SplitMix64 &rng, std::size_t n, double scale)
    {
        std::vector<double> v(n);
        for (double &x : v)
        {
            x = scale * (2.0 * rng.uniform() - 1.0);
        }
        return v;
    }

}  // namespace

TEST(QueryKernels, ReportTheRequestedInstructionSet)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    const char *requested = std::getenv("OMPL_KEF_KERNELS");
    const std::string used = ompl_kef::neural::queryKernels();
    if (requested != nullptr && *requested != '\0')
    {
        EXPECT_EQ(used, requested);
    }
    else
    {
        EXPECT_TRUE(used == "avx512" || used == "avx2" || used == "portable") << used;
    }
}

TEST(QueryKernels, MultiplyMatchesTheNaiveProductForEveryShape)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    ompl_kef::util::SplitMix64 rng(5);
    // Row counts around the packs (2, 4, 8) and blocks (up to 4 packs), column counts around the blocks (4 and
    // 6 columns, the last one or two, four remainder columns at a time).
    for (int m : {1, 3, 8, 12, 16, 17, 24, 42, 64, 70})
    {
        for (int K : {1, 5, 64})
        {
            for (int C : {1, 2, 3, 4, 5, 6, 7, 9, 13})
            {
                for (bool withBias : {false, true})
                {
                    const int lda = m + 3, ldb = K + 1, ldy = m + 2;
                    const auto A = randomValues(rng, static_cast<std::size_t>(lda * K), 1.0);
                    const auto B = randomValues(rng, static_cast<std::size_t>(ldb * C), 1.0);
                    const auto bias = randomValues(rng, static_cast<std::size_t>(m), 1.0);
                    std::vector<double> Y(static_cast<std::size_t>(ldy * C), 7.0);
                    kernels::multiply(A.data(), lda, B.data(), ldb, Y.data(), ldy, m, K, C,
                                      withBias ? bias.data() : nullptr);
                    for (int j = 0; j < C; ++j)
                    {
                        // Each column alone gives the same bits: the blocking never changes a result.
                        std::vector<double> y1(static_cast<std::size_t>(m));
                        kernels::multiply(A.data(), lda, B.data() + j * ldb, ldb, y1.data(), m, m, K, 1,
                                          withBias ? bias.data() : nullptr);
                        for (int i = 0; i < m; ++i)
                        {
                            ASSERT_EQ(y1[static_cast<std::size_t>(i)], Y[static_cast<std::size_t>(i + j * ldy)])
                                << m << " x " << K << " x " << C << " (" << i << ", " << j << ")";
                        }
                        for (int i = 0; i < ldy; ++i)
                        {
                            const double y = Y[static_cast<std::size_t>(i + j * ldy)];
                            if (i >= m)
                            {
                                EXPECT_EQ(y, 7.0) << "wrote past row " << m;  // padding untouched
                                continue;
                            }
                            double s = withBias ? bias[static_cast<std::size_t>(i)] : 0.0;
                            for (int k = 0; k < K; ++k)
                            {
                                s +=
                                    A[static_cast<std::size_t>(i + k * lda)] * B[static_cast<std::size_t>(k + j * ldb)];
                            }
                            EXPECT_NEAR(y, s, 1e-13 * (1.0 + K))
                                << m << " x " << K << " x " << C << " (" << i << ", " << j << ")";
                        }
                    }
                }
            }
        }
    }
}

namespace
{
    using ActivationKernel = void (*)(double *, double *, std::ptrdiff_t, int, int);

    /** Runs \p kernel in place on 2,000 blocks of 21 x 3 values in [-30, 30] with a leading dimension of 24 (a
        partial last pack, padding between columns), checks that the padding is untouched and calls
        \p check(z, phi(z), phi'(z)) with the kernel's values of every other entry. */
    void forEachActivatedEntry(ActivationKernel kernel, const std::function<void(double, double, double)> &check)
    {
        const int m = 21, C = 3, ld = 24;
        std::vector<double> Z(static_cast<std::size_t>(ld * C)), D(Z.size()), z0(Z.size());
        for (int trial = 0; trial < 2000; ++trial)
        {
            for (std::size_t k = 0; k < Z.size(); ++k)
            {
                Z[k] = z0[k] = -30.0 +
                               60.0 * static_cast<double>((trial * 97 + static_cast<int>(k) * 13) % 4001) / 4000.0 +
                               1e-3 * trial;
            }
            kernel(Z.data(), D.data(), ld, m, C);
            for (int j = 0; j < C; ++j)
            {
                for (int i = 0; i < ld; ++i)
                {
                    const std::size_t k = static_cast<std::size_t>(i + j * ld);
                    if (i >= m)
                    {
                        ASSERT_EQ(Z[k], z0[k]);  // padding untouched
                        continue;
                    }
                    check(z0[k], Z[k], D[k]);
                }
            }
        }
    }
}  // namespace

TEST(QueryKernels, TanhIsAccurateSaturatesAndPropagatesNaN)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    double worst = 0.0, worstDerivative = 0.0;
    forEachActivatedEntry(kernels::tanhInPlace,
                          [&](double z, double h, double d)
                          {
                              worst = std::max(worst, std::abs(h - std::tanh(z)));
                              worstDerivative = std::max(worstDerivative, std::abs(d - (1.0 - h * h)));
                          });
    EXPECT_LT(worst, 4e-16);  // absolute: 1 - 2 / (exp(2 z) + 1) has a few ulps of 1
    EXPECT_LE(worstDerivative, 1e-15);
    double z[3] = {1e6, -1e6, std::numeric_limits<double>::quiet_NaN()};
    kernels::tanhInPlace(z, nullptr, 3, 3, 1);
    EXPECT_EQ(z[0], 1.0);
    EXPECT_EQ(z[1], -1.0);
    EXPECT_TRUE(std::isnan(z[2]));
}

TEST(QueryKernels, SiluIsAccurateAndPropagatesNaN)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    double worstValue = 0.0, worstDerivative = 0.0;
    forEachActivatedEntry(kernels::siluInPlace,
                          [&](double z, double h, double d)
                          {
                              const double s = 1.0 / (1.0 + std::exp(-z));
                              worstValue = std::max(worstValue, std::abs(h - z * s) / std::max(1.0, std::abs(z)));
                              worstDerivative = std::max(worstDerivative, std::abs(d - (s + z * s * (1.0 - s))));
                          });
    EXPECT_LT(worstValue, 1e-15);       // relative to max(1, |z|)
    EXPECT_LT(worstDerivative, 2e-15);  // a few ulps of silu' <= 1.1
    double z[3] = {1e6, -1e6, std::numeric_limits<double>::quiet_NaN()};
    kernels::siluInPlace(z, nullptr, 3, 3, 1);
    EXPECT_EQ(z[0], 1e6);
    EXPECT_LE(std::abs(z[1]), 2e-16 * 1e6);  // z exp(z) is 0 in double precision; the clamped exp leaves 4e-18 z
    EXPECT_TRUE(std::isnan(z[2]));
}

namespace
{
    /** |a - b| in units of the last place of the larger magnitude (both finite). */
    double ulpsBetween(double a, double b)
    {
        if (a == b)
        {
            return 0.0;
        }
        const double big = std::max(std::abs(a), std::abs(b));
        return std::abs(a - b) / (big - std::nextafter(big, 0.0));
    }
}  // namespace

TEST(QueryKernels, SinCosIsWithinAnUlpAndTheSameBitsWhereverAValueStands)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    ompl_kef::util::SplitMix64 rng(9);
    // Joint angles and beyond: uniform in [-20, 20], near multiples of pi / 4 (quadrant edges), tiny and huge.
    std::vector<double> x = randomValues(rng, 20000, 20.0);
    for (int k = -40; k <= 40; ++k)
    {
        const double edge = k * M_PI / 4.0;
        for (double d : {0.0, 1e-12, -1e-12, 1e-6, -1e-6})
        {
            x.push_back(edge + d);
        }
    }
    for (double v : {0.0, -0.0, 1e-300, -1e-17, 1e5, -1e5, 99999.9, 1e5 + 0.01, 3e7, -1e300})
    {
        x.push_back(v);
    }
    const int count = static_cast<int>(x.size());
    std::vector<double> s(x.size()), c(x.size());
    kernels::sinCos(x.data(), s.data(), c.data(), count);
    double worstSin = 0.0, worstCos = 0.0;
    for (int i = 0; i < count; ++i)
    {
        const auto k = static_cast<std::size_t>(i);
        worstSin = std::max(worstSin, ulpsBetween(s[k], std::sin(x[k])));
        worstCos = std::max(worstCos, ulpsBetween(c[k], std::cos(x[k])));
        ASSERT_LE(std::abs(s[k]), 1.0);
        ASSERT_LE(std::abs(c[k]), 1.0);
    }
    // Within an ulp of glibc's (itself within an ulp of the exact value): two ulps apart at most.
    RecordProperty("worst_sin_ulps", std::to_string(worstSin));
    RecordProperty("worst_cos_ulps", std::to_string(worstCos));
    EXPECT_LE(worstSin, 2.0);
    EXPECT_LE(worstCos, 2.0);
    EXPECT_EQ(s[x.size() - 10], 0.0);  // sin 0 (the sign of sin(-0) is not kept)
    EXPECT_EQ(c[x.size() - 10], 1.0);
    // Every value alone, and at odd offsets (other lanes, the padded last pack), gives the same bits.
    for (int i = 0; i < count; i += 37)
    {
        double s1, c1;
        kernels::sinCos(&x[static_cast<std::size_t>(i)], &s1, &c1, 1);
        ASSERT_EQ(s1, s[static_cast<std::size_t>(i)]) << x[static_cast<std::size_t>(i)];
        ASSERT_EQ(c1, c[static_cast<std::size_t>(i)]) << x[static_cast<std::size_t>(i)];
        if (i + 11 <= count)
        {
            double s11[11], c11[11];
            kernels::sinCos(&x[static_cast<std::size_t>(i)], s11, c11, 11);
            for (int j = 0; j < 11; ++j)
            {
                ASSERT_EQ(s11[j], s[static_cast<std::size_t>(i + j)]);
                ASSERT_EQ(c11[j], c[static_cast<std::size_t>(i + j)]);
            }
        }
    }
    const double special[3] = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()};
    double ss[3], cs[3];
    kernels::sinCos(special, ss, cs, 3);
    for (int i = 0; i < 3; ++i)
    {
        EXPECT_TRUE(std::isnan(ss[i]) && std::isnan(cs[i])) << special[i];
    }
}

TEST(QueryKernels, PairHalvesGiveTheSameBitsInTheRowsTheyFill)
{
    // PAIR_HALVES (the field's queries without grad_q2) computes only a run of whole packs over each column's
    // half of the input rows: those rows must carry the bits of a full evaluation, for input halves that are
    // and are not a multiple of the pack (7 joints with sin/cos: 21 rows a half; 2 joints: 6; 12 joints: 12).
    SKIP_UNLESS_KERNELS_AVAILABLE();
    for (unsigned int joints : {7u, 2u, 12u})
    {
        for (ompl_kef::neural::InputFeatures features :
             {ompl_kef::neural::InputFeatures::JOINTS_SIN_COS, ompl_kef::neural::InputFeatures::JOINTS})
        {
            ompl_kef::neural::NetworkArchitecture arch;
            arch.joints = joints;
            arch.hidden = {64, 64, 64};
            arch.features = features;
            const ompl_kef::neural::EikonalNetwork net = kef_test::randomNetwork(arch, 5, 0.6);
            const std::size_t in = arch.inputSize(), F = in / 2;
            ompl_kef::util::SplitMix64 rng(9);
            for (std::size_t C : {std::size_t(2), std::size_t(10), std::size_t(128)})
            {
                const auto X = randomValues(rng, in * C, 1.5);
                std::vector<double> u(C), g(in * C), uHalf(C), gHalf(in * C, std::nan("")),
                    scratch(net.columnScratchSize(C));
                net.evaluateColumns(X.data(), C, u.data(), g.data(), scratch.data());
                net.evaluateColumns(X.data(), C, uHalf.data(), gHalf.data(), scratch.data(),
                                    ompl_kef::neural::EikonalNetwork::InputGradientRows::PAIR_HALVES);
                for (std::size_t c = 0; c < C; ++c)
                {
                    EXPECT_EQ(uHalf[c], u[c]);
                    const std::size_t first = c < C / 2 ? 0 : F;
                    for (std::size_t i = first; i < first + F; ++i)
                    {
                        ASSERT_EQ(gHalf[c * in + i], g[c * in + i])
                            << joints << " joints, " << in << " inputs, C = " << C << ", column " << c << ", row " << i;
                    }
                }
            }
        }
    }
}

TEST(QueryKernels, ColumnsMatchTheTrainingPassesAndDoNotDependOnTheBatch)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    for (ompl_kef::neural::Activation act : {ompl_kef::neural::Activation::TANH, ompl_kef::neural::Activation::SOFTPLUS,
                                             ompl_kef::neural::Activation::SILU})
    {
        for (const std::vector<unsigned int> &hidden :
             {std::vector<unsigned int>{13}, std::vector<unsigned int>{9, 6, 5}, std::vector<unsigned int>{64, 64, 64}})
        {
            ompl_kef::neural::NetworkArchitecture arch;
            arch.joints = 7;
            arch.hidden = hidden;
            arch.activation = act;
            arch.features = ompl_kef::neural::InputFeatures::JOINTS_SIN_COS;
            const ompl_kef::neural::EikonalNetwork net = kef_test::randomNetwork(arch, 11, 0.6);
            const std::size_t in = arch.inputSize();
            ompl_kef::util::SplitMix64 rng(3);
            const std::size_t C = 11;
            const auto X = randomValues(rng, in * C, 1.5);
            std::vector<double> u(C), g(in * C), scratch(net.columnScratchSize(C));
            net.evaluateColumns(X.data(), C, u.data(), g.data(), scratch.data());
            std::vector<double> uValue(C);
            net.evaluateColumns(X.data(), C, uValue.data(), nullptr, scratch.data());
            std::vector<double> tapeScratch(net.querySize()), gx(in), u1(1), g1(in), scratch1(net.columnScratchSize(1));
            for (std::size_t c = 0; c < C; ++c)
            {
                const double *x = X.data() + c * in;
                // Against the training passes (tapes, Eigen's tanh): equal to rounding.
                const double uTape = net.inputGradient(x, gx.data(), tapeScratch.data());
                EXPECT_NEAR(u[c], uTape, 1e-13 * (1.0 + std::abs(uTape))) << toString(act);
                EXPECT_EQ(uValue[c], u[c]);
                for (std::size_t i = 0; i < in; ++i)
                {
                    EXPECT_NEAR(g[c * in + i], gx[i], 1e-13 * (1.0 + std::abs(gx[i]))) << toString(act) << " " << i;
                }
                // Alone, the same column gives the same bits as in the batch of 11.
                net.evaluateColumns(x, 1, u1.data(), g1.data(), scratch1.data());
                EXPECT_EQ(u1[0], u[c]);
                for (std::size_t i = 0; i < in; ++i)
                {
                    EXPECT_EQ(g1[i], g[c * in + i]);
                }
            }
        }
    }
}

TEST(QueryKernels, SingleAndBatchedFieldQueriesGiveTheSameBits)
{
    SKIP_UNLESS_KERNELS_AVAILABLE();
    ompl_kef::neural::NetworkArchitecture arch;
    arch.joints = 7;
    arch.hidden = {64, 64, 64};
    const ompl_kef::neural::NeuralEnergyField field("bench", Eigen::VectorXd::Constant(7, -3.0),
                                                    Eigen::VectorXd::Constant(7, 3.0),
                                                    kef_test::randomNetwork(arch, 2, 0.6), 1.3);
    ompl_kef::util::SplitMix64 rng(9);
    const int m = 45;
    Eigen::MatrixXd q1(7, m), q2(7, m), g(7, m);
    for (int k = 0; k < m; ++k)
    {
        for (int i = 0; i < 7; ++i)
        {
            q1(i, k) = 3.0 * (2.0 * rng.uniform() - 1.0);
            q2(i, k) = 3.0 * (2.0 * rng.uniform() - 1.0);
        }
    }
    auto ws = field.createBatchWorkspace(16);
    Eigen::VectorXd values(m);
    field.gradientBatch(q1, q2, values, g, ws);
    Eigen::VectorXd g1(7);
    for (int k = 0; k < m; ++k)
    {
        EXPECT_EQ(field.valueAndGradient(q1.col(k), q2.col(k), g1), values[k]);
        EXPECT_EQ((g1 - g.col(k)).cwiseAbs().maxCoeff(), 0.0);
    }
}
