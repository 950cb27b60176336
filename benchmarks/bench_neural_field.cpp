/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Query speed of the neural field (issue target for franka: U + grad_{q1} U under 5 us per pair single,
// under 2 us batched). BM_Shipped*: the shipped models of models/ as they are (their pair distance included: a
// midpoint-metric model evaluates the robot's mass matrix, and its derivatives for gradients, per pair). The
// others: networks of the shipped shapes (3 x 64) and wider 7-joint ones with random weights and the Euclidean
// pair distance (the speed does not depend on the values of the weights, only on the shapes). BM_Kernel*: the
// query kernels alone on the shapes of the shipped Franka model's batched pass (64 x 64 weights times 64 x 128
// columns, tanh over 64 x 128, sin and cos of a pair's 14 angles); OMPL_KEF_KERNELS=avx512|avx2|portable picks
// the implementation, as for the queries.

#include <benchmark/benchmark.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "DenseKernels.h"

namespace
{
    ompl_kef::neural::NeuralEnergyField makeField(unsigned int joints, std::vector<unsigned int> hidden)
    {
        ompl_kef::neural::NetworkArchitecture arch;
        arch.joints = joints;
        arch.hidden = std::move(hidden);
        ompl_kef::neural::EikonalNetwork net(arch);
        net.initialise(1);
        return ompl_kef::neural::NeuralEnergyField("bench", Eigen::VectorXd::Constant(joints, -M_PI),
                                                   Eigen::VectorXd::Constant(joints, M_PI), net, 1.0);
    }

    Eigen::MatrixXd randomConfigurations(unsigned int joints, int count, std::uint64_t seed)
    {
        ompl_kef::util::SplitMix64 rng(seed);
        Eigen::MatrixXd q(joints, count);
        for (int k = 0; k < count; ++k)
        {
            for (unsigned int i = 0; i < joints; ++i)
            {
                q(i, k) = M_PI * (2.0 * rng.uniform() - 1.0);
            }
        }
        return q;
    }

    void configure(benchmark::internal::Benchmark *b)
    {
        b->Args({2, 64, 3})
            ->Args({7, 64, 3})
            ->Args({7, 128, 3})
            ->Args({7, 256, 3})
            ->ArgNames({"joints", "width", "layers"});
    }

    std::vector<unsigned int> hidden(const benchmark::State &state)
    {
        return std::vector<unsigned int>(static_cast<std::size_t>(state.range(2)),
                                         static_cast<unsigned int>(state.range(1)));
    }

    /** A field and 256 pairs (q1.col(k), q2.col(k)) to query it on. */
    struct PairsCase
    {
        std::shared_ptr<const ompl_kef::neural::NeuralEnergyField> field;
        Eigen::MatrixXd q1, q2;
    };

    /** A network of the shape of state's arguments (joints, width, layers) with random weights, and 256 random
        pairs in its joint box. */
    PairsCase randomCase(const benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        PairsCase c;
        c.field = std::make_shared<const ompl_kef::neural::NeuralEnergyField>(makeField(n, hidden(state)));
        c.q1 = randomConfigurations(n, 256, 1);
        c.q2 = randomConfigurations(n, 256, 2);
        return c;
    }

    /** Reports the rate of pairs of a loop that answers 256 pairs an iteration. */
    void countPairs(benchmark::State &state)
    {
        state.counters["pairs_per_s"] = benchmark::Counter(256.0, benchmark::Counter::kIsIterationInvariantRate);
    }

    /** U of one pair an iteration, cycling through the case's pairs. */
    void runValueSingle(benchmark::State &state, const PairsCase &c)
    {
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(c.field->value(c.q1.col(k), c.q2.col(k)));
            k = (k + 1) & 255;
        }
    }

    /** U and grad_{q1} U of one pair an iteration, cycling through the case's pairs. */
    void runValueAndGradientSingle(benchmark::State &state, const PairsCase &c)
    {
        Eigen::VectorXd g(c.field->dimension());
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(c.field->valueAndGradient(c.q1.col(k), c.q2.col(k), g));
            benchmark::DoNotOptimize(g.data());
            k = (k + 1) & 255;
        }
    }

    /** U and grad_{q1} U of the case's 256 pairs an iteration, through a batch workspace of 64 columns. */
    void runGradientBatchMatrixProducts(benchmark::State &state, const PairsCase &c)
    {
        Eigen::VectorXd values(256);
        Eigen::MatrixXd g(c.field->dimension(), 256);
        auto ws = c.field->createBatchWorkspace(64);
        for (auto _ : state)
        {
            c.field->gradientBatch(c.q1, c.q2, values, g, ws);
            benchmark::DoNotOptimize(g.data());
        }
        countPairs(state);
    }

    /** U and grad_{q1} U of the case's 256 pairs an iteration, with a workspace made per call. */
    void runGradientBatch(benchmark::State &state, const PairsCase &c)
    {
        Eigen::VectorXd values(256);
        Eigen::MatrixXd g(c.field->dimension(), 256);
        for (auto _ : state)
        {
            c.field->gradientBatch(c.q1, c.q2, values, g);
            benchmark::DoNotOptimize(g.data());
        }
        countPairs(state);
    }

    /** U of the case's 256 pairs an iteration, through a batch workspace of 64 columns. */
    void runValueBatchMatrixProducts(benchmark::State &state, const PairsCase &c)
    {
        Eigen::VectorXd values(256);
        auto ws = c.field->createBatchWorkspace(64);
        for (auto _ : state)
        {
            c.field->valueBatch(c.q1, c.q2, values, ws);
            benchmark::DoNotOptimize(values.data());
        }
        countPairs(state);
    }

    const char *const SHIPPED[] = {"planar2", "franka"};

    /** The shipped model state.range(0) indexes and 256 random pairs inside its joint box. */
    PairsCase shippedCase(benchmark::State &state)
    {
        const std::string name = SHIPPED[state.range(0)];
        state.SetLabel(name);
        PairsCase c;
        c.field =
            ompl_kef::catalogue::loadNeuralModel(std::string(OMPL_KEF_MODEL_DIR) + "/" + name + ".kefnn", name).field;
        const Eigen::Index n = c.field->dimension();
        ompl_kef::util::SplitMix64 rng(4);
        c.q1.resize(n, 256);
        c.q2.resize(n, 256);
        for (int k = 0; k < 256; ++k)
        {
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const double lo = c.field->lowerBounds()[i], hi = c.field->upperBounds()[i];
                c.q1(i, k) = lo + rng.uniform() * (hi - lo);
                c.q2(i, k) = lo + rng.uniform() * (hi - lo);
            }
        }
        return c;
    }

    /** A loop of the ones above, by the name of its results. */
    struct NamedRun
    {
        const char *name;
        void (*run)(benchmark::State &, const PairsCase &);
    };

    /** Registers the loops on random networks of every configure() shape (BM_Neural*), then on each shipped model
        (BM_Shipped*), in the order of the results. */
    [[maybe_unused]] const bool PAIR_BENCHMARKS_REGISTERED = []
    {
        for (const NamedRun &r : {NamedRun{"BM_NeuralValueSingle", runValueSingle},
                                  NamedRun{"BM_NeuralValueAndGradientSingle", runValueAndGradientSingle},
                                  NamedRun{"BM_NeuralGradientBatch256", runGradientBatch},
                                  NamedRun{"BM_NeuralGradientBatch256MatrixProducts", runGradientBatchMatrixProducts},
                                  NamedRun{"BM_NeuralValueBatch256MatrixProducts", runValueBatchMatrixProducts}})
        {
            benchmark::RegisterBenchmark(r.name,
                                         [run = r.run](benchmark::State &state) { run(state, randomCase(state)); })
                ->Apply(configure);
        }
        for (const NamedRun &r : {NamedRun{"BM_ShippedValueSingle", runValueSingle},
                                  NamedRun{"BM_ShippedValueAndGradientSingle", runValueAndGradientSingle},
                                  NamedRun{"BM_ShippedGradientBatch256", runGradientBatchMatrixProducts}})
        {
            benchmark::RegisterBenchmark(r.name,
                                         [run = r.run](benchmark::State &state) { run(state, shippedCase(state)); })
                ->DenseRange(0, 1);
        }
        return true;
    }();

    std::vector<double> kernelValues(std::size_t count, double scale, std::uint64_t seed)
    {
        ompl_kef::util::SplitMix64 rng(seed);
        std::vector<double> v(count);
        for (double &x : v)
        {
            x = scale * (2.0 * rng.uniform() - 1.0);
        }
        return v;
    }

    void BM_KernelMultiply(benchmark::State &state)
    {
        const int m = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1)),
                  C = static_cast<int>(state.range(2));
        const auto A = kernelValues(static_cast<std::size_t>(m * K), 0.2, 1);
        const auto B = kernelValues(static_cast<std::size_t>(K * C), 1.0, 2);
        const auto bias = kernelValues(static_cast<std::size_t>(m), 0.1, 3);
        std::vector<double> Y(static_cast<std::size_t>(m * C));
        for (auto _ : state)
        {
            ompl_kef::neural::kernels::multiply(A.data(), m, B.data(), K, Y.data(), m, m, K, C, bias.data());
            benchmark::DoNotOptimize(Y.data());
        }
        state.counters["GFLOP_per_s"] =
            benchmark::Counter(2.0 * m * K * C * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
    }
    // Hidden layer (64 x 64), first layer (64 x 42), input gradient halves (24 x 64), output layer (1 x 64), single
    // query (64 x 64 x 2).
    BENCHMARK(BM_KernelMultiply)
        ->Args({64, 64, 128})
        ->Args({64, 42, 128})
        ->Args({24, 64, 64})
        ->Args({1, 64, 128})
        ->Args({64, 64, 2})
        ->ArgNames({"m", "K", "C"});

    void BM_KernelTanh(benchmark::State &state)
    {
        // In place again and again: the formula has no branch, so its time does not depend on the values.
        std::vector<double> Z = kernelValues(64 * 128, 3.0, 4), D(Z.size());
        for (auto _ : state)
        {
            ompl_kef::neural::kernels::tanhInPlace(Z.data(), D.data(), 64, 64, 128);
            benchmark::DoNotOptimize(D.data());
        }
        state.counters["values_per_s"] =
            benchmark::Counter(64.0 * 128.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_KernelTanh);

    void BM_KernelSinCos(benchmark::State &state)
    {
        const auto x = kernelValues(14, 2.9, 5);
        double s[14], c[14];
        for (auto _ : state)
        {
            ompl_kef::neural::kernels::sinCos(x.data(), s, c, 14);
            benchmark::DoNotOptimize(s);
            benchmark::DoNotOptimize(c);
        }
    }
    BENCHMARK(BM_KernelSinCos);

    void BM_GlibcSinCos(benchmark::State &state)
    {
        const auto x = kernelValues(14, 2.9, 5);
        double s[14], c[14];
        for (auto _ : state)
        {
            for (int i = 0; i < 14; ++i)
            {
                ::sincos(x[static_cast<std::size_t>(i)], &s[i], &c[i]);
            }
            benchmark::DoNotOptimize(s);
            benchmark::DoNotOptimize(c);
        }
    }
    BENCHMARK(BM_GlibcSinCos);
}  // namespace

int main(int argc, char **argv)
{
    // Which query kernels ran (AVX-512, AVX2 + FMA or portable; OMPL_KEF_KERNELS forces one).
    benchmark::AddCustomContext("ompl_kef query kernels", ompl_kef::neural::queryKernels());
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
    {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
