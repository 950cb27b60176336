/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The speed model of the eikonal training (TrainingOptions::speed): residuals against 1 / s, their parameter
// gradients, the anchors as lower bounds, the training without a speed unchanged, and a fine-tune that lowers the
// speed residual.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <atomic>
#include <cmath>

#include "ParameterGradientCheck.h"
#include "RandomNetwork.h"

using namespace ompl_kef;

namespace
{
    /** Pairs uniform in \p robot's joint box: columns of \p q1 and \p q2. */
    void speedTestPairs(const robots::RobotModel &robot, std::uint64_t seed, int count, Eigen::MatrixXd &q1,
                        Eigen::MatrixXd &q2)
    {
        util::SplitMix64 rng(seed);
        const auto n = static_cast<Eigen::Index>(robot.dimension());
        q1.resize(n, count);
        q2.resize(n, count);
        for (int k = 0; k < count; ++k)
        {
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const double lo = robot.lowerBounds()[i], hi = robot.upperBounds()[i];
                q1(i, k) = lo + rng.uniform() * (hi - lo);
                q2(i, k) = lo + rng.uniform() * (hi - lo);
            }
        }
    }

    /** A smooth speed in [0.35, 1] that varies over planar2's box. */
    double wavySpeed(const Eigen::Ref<const Eigen::VectorXd> &q)
    {
        return 0.675 + 0.325 * std::cos(q[0]) * std::cos(0.5 * q[1]);
    }

    /** Short planar2 training options without anchors. */
    neural::TrainingOptions shortSpeedOptions(unsigned int steps)
    {
        neural::TrainingOptions options;
        options.steps = steps;
        options.batchSize = 64;
        options.malaChains = 16;
        options.warmupSteps = 5;
        options.seed = 5;
        options.threads = 2;
        return options;
    }

    neural::NetworkArchitecture smallSpeedArchitecture()
    {
        neural::NetworkArchitecture arch;
        arch.joints = 2;
        arch.hidden = {16, 16};
        return arch;
    }
}  // namespace

TEST(EikonalSpeed, HalfSpeedDoublesTheTargetGradientNorm)
{
    const auto robot = catalogue::loadRobot("planar2");
    const neural::EikonalNetwork net = kef_test::randomNetwork(2, {7, 5}, 3, 0.5);
    const neural::NeuralEnergyField field("planar2", robot->lowerBounds(), robot->upperBounds(), net, 1.5);
    const neural::NeuralEnergyField doubled("planar2", robot->lowerBounds(), robot->upperBounds(), net, 3.0);
    Eigen::MatrixXd q1, q2;
    speedTestPairs(*robot, 17, 40, q1, q2);
    const neural::SpeedModel half = [](const Eigen::Ref<const Eigen::VectorXd> &) { return 0.5; };
    // ||grad (2U)|| = 1 / 0.5 exactly where ||grad U|| = 1: the half-speed residual of 2U is U's plain residual.
    const Eigen::VectorXd plain = neural::eikonalResiduals(field, *robot, q1, q2);
    const Eigen::VectorXd slow = neural::eikonalResiduals(doubled, *robot, q1, q2, half);
    const Eigen::VectorXd slowSame = neural::eikonalResiduals(field, *robot, q1, q2, half);
    ASSERT_EQ(plain.size(), 40);
    double differs = 0.0;
    for (Eigen::Index k = 0; k < plain.size(); ++k)
    {
        EXPECT_NEAR(slow[k], plain[k], 1e-12 * (1.0 + plain[k])) << k;
        differs = std::max(differs, std::abs(slowSame[k] - plain[k]));
    }
    EXPECT_GT(differs, 0.1);  // the speed does change the residual of the same field
    EXPECT_NEAR(neural::eikonalLoss(doubled, *robot, q1, q2, nullptr, 2, half),
                neural::eikonalLoss(field, *robot, q1, q2, nullptr, 2), 1e-12);
    const neural::SpeedModel outside = [](const Eigen::Ref<const Eigen::VectorXd> &) { return 1.5; };
    EXPECT_TRUE(std::isnan(neural::eikonalResiduals(field, *robot, q1, q2, outside)[0]));
}

TEST(EikonalSpeed, LossGradientsWithASpeedAndLowerBoundAnchorsMatchFiniteDifferences)
{
    const auto robot = catalogue::loadRobot("planar2");
    neural::NeuralEnergyField field("planar2", robot->lowerBounds(), robot->upperBounds(),
                                    kef_test::randomNetwork(2, {7, 5}, 11, 0.5), 2.0);
    Eigen::MatrixXd q1, q2;
    speedTestPairs(*robot, 23, 12, q1, q2);
    Eigen::VectorXd grad;
    const neural::SpeedModel speed = wavySpeed;
    neural::eikonalLoss(field, *robot, q1, q2, &grad, 1, speed);
    kef_test::expectParameterGradient(field, grad,
                                      [&] { return neural::eikonalLoss(field, *robot, q1, q2, nullptr, 1, speed); });
    // Half the anchors below U and half above: only the ones above U count as lower bounds.
    Eigen::VectorXd d(12);
    for (Eigen::Index k = 0; k < 12; ++k)
    {
        const double u = field.value(q1.col(k), q2.col(k));
        d[k] = (k % 2 == 0) ? 0.5 * u : 1.5 * u;
    }
    neural::anchorLoss(field, q1, q2, d, &grad, true);
    kef_test::expectParameterGradient(field, grad, [&] { return neural::anchorLoss(field, q1, q2, d, nullptr, true); });
    const double lower = neural::anchorLoss(field, q1, q2, d, nullptr, true);
    const double full = neural::anchorLoss(field, q1, q2, d, nullptr);
    EXPECT_NEAR(lower, std::sqrt(0.5 * (1.0 / 9.0)), 1e-9);  // e = 1 / 1.5 - 1 = -1/3 on half the anchors
    EXPECT_GT(full, lower);
    const Eigen::VectorXd below = 0.5 * d;  // every anchor now below U: no lower bound is violated
    EXPECT_EQ(neural::anchorLoss(field, q1, q2, below, nullptr, true), 0.0);
}

TEST(EikonalSpeed, UnitSpeedTrainsTheSameParametersAsNoSpeed)
{
    const auto robot = catalogue::loadRobot("planar2");
    const neural::TrainingOptions plain = shortSpeedOptions(30);
    neural::TrainingOptions unit = plain;
    std::atomic<long> calls{0};
    unit.speed = [&calls](const Eigen::Ref<const Eigen::VectorXd> &)
    {
        ++calls;
        return 1.0;
    };
    const auto a = neural::trainEikonalField(robot, smallSpeedArchitecture(), plain);
    const auto b = neural::trainEikonalField(robot, smallSpeedArchitecture(), unit);
    EXPECT_GT(calls.load(), 30 * 64);
    const Eigen::VectorXd &pa = a->network().parameters(), &pb = b->network().parameters();
    ASSERT_EQ(pa.size(), pb.size());
    for (Eigen::Index i = 0; i < pa.size(); ++i)
    {
        ASSERT_EQ(pa[i], pb[i]) << i;  // bit for bit
    }
    const neural::TrainingOptions again = shortSpeedOptions(30);
    EXPECT_EQ(neural::trainEikonalField(robot, smallSpeedArchitecture(), again)->network().parameters(), pa);
}

TEST(EikonalSpeed, FineTuningWithASpeedLowersItsResidual)
{
    const auto robot = catalogue::loadRobot("planar2");
    const auto base = neural::trainEikonalField(robot, smallSpeedArchitecture(), shortSpeedOptions(150));
    Eigen::MatrixXd q1, q2;
    speedTestPairs(*robot, 31, 400, q1, q2);
    const neural::SpeedModel speed = wavySpeed;
    const double before = neural::eikonalResiduals(*base, *robot, q1, q2, speed).mean();
    neural::TrainingOptions tune = shortSpeedOptions(150);
    tune.seed = 6;
    tune.speed = speed;
    tune.initialParameters = base->network().parameters();
    const auto tuned = neural::trainEikonalField(robot, smallSpeedArchitecture(), tune);
    const double after = neural::eikonalResiduals(*tuned, *robot, q1, q2, speed).mean();
    RecordProperty("mean_speed_residual_before", std::to_string(before));
    RecordProperty("mean_speed_residual_after", std::to_string(after));
    EXPECT_LT(after, 0.8 * before) << "before " << before << " after " << after;
}

TEST(EikonalSpeed, RefusesAnchorGradientsWithASpeed)
{
    const auto robot = catalogue::loadRobot("planar2");
    neural::TrainingOptions options = shortSpeedOptions(2);
    options.speed = wavySpeed;
    options.anchorGeodesics = 2;
    options.anchorGradientWeight = 1.0;
    EXPECT_THROW(neural::trainEikonalField(robot, smallSpeedArchitecture(), options), util::Exception);
}
