/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Query speed of the neural field (issue target for franka: U + grad_{q1} U under 5 us per pair single,
// under 2 us batched). BM_Shipped*: the shipped models of models/ as they are (their pair distance included: a
// midpoint-metric model evaluates the robot's mass matrix, and its derivatives for gradients, per pair). The
// others: networks of the shipped shapes (3 x 64) and wider 7-joint ones with random weights and the Euclidean
// pair distance (the speed does not depend on the values of the weights, only on the shapes).

#include <benchmark/benchmark.h>
#include <ompl_kef/field/neural/NeuralEnergyField.h>
#include <ompl_kef/field/neural/NeuralModelFile.h>
#include <ompl_kef/field/neural/NeuralRandom.h>

#include <cmath>

namespace
{
    ompl_kef::field::NeuralEnergyField makeField(unsigned int joints, std::vector<unsigned int> hidden)
    {
        ompl_kef::field::NetworkArchitecture arch;
        arch.joints = joints;
        arch.hidden = std::move(hidden);
        ompl_kef::field::EikonalNetwork net(arch);
        net.initialise(1);
        return ompl_kef::field::NeuralEnergyField("bench", Eigen::VectorXd::Constant(joints, -M_PI),
                                                  Eigen::VectorXd::Constant(joints, M_PI), net, 1.0);
    }

    Eigen::MatrixXd randomConfigurations(unsigned int joints, int count, std::uint64_t seed)
    {
        ompl_kef::field::SplitMix64 rng(seed);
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

    void BM_NeuralValueSingle(benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        const auto field = makeField(n, hidden(state));
        const Eigen::MatrixXd q1 = randomConfigurations(n, 256, 1), q2 = randomConfigurations(n, 256, 2);
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(field.value(q1.col(k), q2.col(k)));
            k = (k + 1) & 255;
        }
    }
    BENCHMARK(BM_NeuralValueSingle)->Apply(configure);

    void BM_NeuralValueAndGradientSingle(benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        const auto field = makeField(n, hidden(state));
        const Eigen::MatrixXd q1 = randomConfigurations(n, 256, 1), q2 = randomConfigurations(n, 256, 2);
        Eigen::VectorXd g(n);
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(field.valueAndGradient(q1.col(k), q2.col(k), g));
            benchmark::DoNotOptimize(g.data());
            k = (k + 1) & 255;
        }
    }
    BENCHMARK(BM_NeuralValueAndGradientSingle)->Apply(configure);

    void BM_NeuralGradientBatch256(benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        const auto field = makeField(n, hidden(state));
        const Eigen::MatrixXd q1 = randomConfigurations(n, 256, 1), q2 = randomConfigurations(n, 256, 2);
        Eigen::VectorXd values(256);
        Eigen::MatrixXd g(n, 256);
        for (auto _ : state)
        {
            field.gradientBatch(q1, q2, values, g);
            benchmark::DoNotOptimize(g.data());
        }
        state.counters["pairs_per_s"] = benchmark::Counter(256.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_NeuralGradientBatch256)->Apply(configure);

    void BM_NeuralGradientBatch256MatrixProducts(benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        const auto field = makeField(n, hidden(state));
        const Eigen::MatrixXd q1 = randomConfigurations(n, 256, 1), q2 = randomConfigurations(n, 256, 2);
        Eigen::VectorXd values(256);
        Eigen::MatrixXd g(n, 256);
        auto ws = field.createBatchWorkspace(64);
        for (auto _ : state)
        {
            field.gradientBatch(q1, q2, values, g, ws);
            benchmark::DoNotOptimize(g.data());
        }
        state.counters["pairs_per_s"] = benchmark::Counter(256.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_NeuralGradientBatch256MatrixProducts)->Apply(configure);

    void BM_NeuralValueBatch256MatrixProducts(benchmark::State &state)
    {
        const unsigned int n = static_cast<unsigned int>(state.range(0));
        const auto field = makeField(n, hidden(state));
        const Eigen::MatrixXd q1 = randomConfigurations(n, 256, 1), q2 = randomConfigurations(n, 256, 2);
        Eigen::VectorXd values(256);
        auto ws = field.createBatchWorkspace(64);
        for (auto _ : state)
        {
            field.valueBatch(q1, q2, values, ws);
            benchmark::DoNotOptimize(values.data());
        }
        state.counters["pairs_per_s"] = benchmark::Counter(256.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_NeuralValueBatch256MatrixProducts)->Apply(configure);

    const char *const SHIPPED[] = {"planar2", "franka"};

    /** The shipped model state.range(0) indexes and 256 random pairs inside its joint box. */
    struct ShippedCase
    {
        std::shared_ptr<ompl_kef::field::NeuralEnergyField> field;
        Eigen::MatrixXd q1, q2;
    };

    ShippedCase shippedCase(benchmark::State &state)
    {
        const std::string name = SHIPPED[state.range(0)];
        state.SetLabel(name);
        ShippedCase c;
        c.field = ompl_kef::field::loadNeuralModel(std::string(OMPL_KEF_MODEL_DIR) + "/" + name + ".kefnn", name).field;
        const Eigen::Index n = c.field->dimension();
        ompl_kef::field::SplitMix64 rng(4);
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

    void BM_ShippedValueSingle(benchmark::State &state)
    {
        const ShippedCase c = shippedCase(state);
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(c.field->value(c.q1.col(k), c.q2.col(k)));
            k = (k + 1) & 255;
        }
    }
    BENCHMARK(BM_ShippedValueSingle)->DenseRange(0, 1);

    void BM_ShippedValueAndGradientSingle(benchmark::State &state)
    {
        const ShippedCase c = shippedCase(state);
        Eigen::VectorXd g(c.field->dimension());
        int k = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(c.field->valueAndGradient(c.q1.col(k), c.q2.col(k), g));
            benchmark::DoNotOptimize(g.data());
            k = (k + 1) & 255;
        }
    }
    BENCHMARK(BM_ShippedValueAndGradientSingle)->DenseRange(0, 1);

    void BM_ShippedGradientBatch256(benchmark::State &state)
    {
        const ShippedCase c = shippedCase(state);
        Eigen::VectorXd values(256);
        Eigen::MatrixXd g(c.field->dimension(), 256);
        auto ws = c.field->createBatchWorkspace(64);
        for (auto _ : state)
        {
            c.field->gradientBatch(c.q1, c.q2, values, g, ws);
            benchmark::DoNotOptimize(g.data());
        }
        state.counters["pairs_per_s"] = benchmark::Counter(256.0, benchmark::Counter::kIsIterationInvariantRate);
    }
    BENCHMARK(BM_ShippedGradientBatch256)->DenseRange(0, 1);
}  // namespace

int main(int argc, char **argv)
{
    // Which query kernels ran (AVX-512, AVX2 + FMA or portable; OMPL_KEF_KERNELS forces one).
    benchmark::AddCustomContext("ompl_kef query kernels", ompl_kef::field::queryKernels());
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
    {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
