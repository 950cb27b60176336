/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/neural/RiemannianMala.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/LU>
#include <cmath>

#include "TestTimeScale.h"
#include "base/TestRobots.h"

using namespace ompl_kef;
using namespace ompl_kef::field;
using namespace ompl_kef::neural;

namespace
{
    constexpr int BINS = 20;
    /** chi-square with 19 degrees of freedom: P(X > 43.82) = 0.001. */
    constexpr double CHI2_CRITICAL_19 = 43.82;

    /** Expected fraction of samples per bin of joint \p joint under rho ~ sqrt(det M(q)), integrated on a
        fine grid of the whole box (midpoint rule, 400 x 400) from the robot's own mass matrix. */
    std::vector<double> gridMarginal(const robots::RobotModel &robot, int joint)
    {
        auto data = robot.createData();
        const int G = 400;
        std::vector<double> mass(BINS, 0.0);
        double total = 0.0;
        Eigen::Vector2d q;
        const Eigen::VectorXd &lo = robot.lowerBounds(), &hi = robot.upperBounds();
        for (int i = 0; i < G; ++i)
        {
            for (int j = 0; j < G; ++j)
            {
                q[0] = lo[0] + (i + 0.5) * (hi[0] - lo[0]) / G;
                q[1] = lo[1] + (j + 0.5) * (hi[1] - lo[1]) / G;
                const double w = std::sqrt(robots::computeMassMatrix(robot, *data, q).determinant());
                const int k = (joint == 0 ? i : j) * BINS / G;
                mass[k] += w;
                total += w;
            }
        }
        for (double &m : mass)
        {
            m /= total;
        }
        return mass;
    }

    double chiSquare(const std::vector<Eigen::VectorXd> &samples, int joint, const robots::RobotModel &robot,
                     const std::vector<double> &expected)
    {
        std::vector<double> counts(BINS, 0.0);
        const double lo = robot.lowerBounds()[joint], hi = robot.upperBounds()[joint];
        for (const auto &q : samples)
        {
            const int k = std::min(BINS - 1, static_cast<int>((q[joint] - lo) / (hi - lo) * BINS));
            counts[k] += 1.0;
        }
        double chi2 = 0.0;
        for (int k = 0; k < BINS; ++k)
        {
            const double e = expected[k] * samples.size();
            chi2 += (counts[k] - e) * (counts[k] - e) / e;
        }
        return chi2;
    }
}  // namespace

TEST(RiemannianMala, SamplesFollowSqrtDetMOnPlanar2AndAUniformSamplerFailsTheSameTest)
{
    // Independent samples: the final states of 20000 chains, each started uniformly (not the target: rho
    // varies by a factor sqrt(2) along q2) and run 150 steps. Thinning one long chain instead would make the
    // samples correlated and the chi-square statistic meaningless. Under the sanitizers (OMPL_KEF_TEST_TIME_SCALE
    // > 1), whose run checks memory rather than statistics, 10000 chains: the uniform start points still fail
    // the test by a wide margin (chi-square 183 against 43.8; 334 with 20000).
    const auto robot = catalogue::loadRobot("planar2");
    ompl_kef::neural::RiemannianMala mala(robot, 0.7);
    ompl_kef::util::SplitMix64 rng(2024);
    std::vector<Eigen::VectorXd> samples, uniformSamples;
    unsigned long accepted = 0, proposed = 0;
    const Eigen::VectorXd &lo = robot->lowerBounds(), &hi = robot->upperBounds();
    const int chains = kef_test::timeScale() > 1.0 ? 10000 : 20000;
    for (int c = 0; c < chains; ++c)
    {
        Eigen::Vector2d q(lo[0] + rng.uniform() * (hi[0] - lo[0]), lo[1] + rng.uniform() * (hi[1] - lo[1]));
        uniformSamples.push_back(q);
        ompl_kef::neural::RiemannianMala::Chain chain = mala.start(q);
        for (int s = 0; s < 150; ++s)
        {
            mala.step(chain, rng);
        }
        ASSERT_TRUE(robot->isWithinBounds(chain.q));
        samples.push_back(chain.q);
        accepted += chain.accepted;
        proposed += chain.proposed;
    }
    const double acceptance = static_cast<double>(accepted) / proposed;
    EXPECT_GT(acceptance, 0.5);
    EXPECT_LT(acceptance, 0.95);
    for (int joint = 0; joint < 2; ++joint)
    {
        const std::vector<double> expected = gridMarginal(*robot, joint);
        const double chi2 = chiSquare(samples, joint, *robot, expected);
        EXPECT_LT(chi2, CHI2_CRITICAL_19) << "joint " << joint;
        RecordProperty("chi2_joint" + std::to_string(joint), std::to_string(chi2));
        if (joint == 1)
        {
            // The same test rejects the uniform start points.
            const double uniformChi2 = chiSquare(uniformSamples, joint, *robot, expected);
            RecordProperty("chi2_uniform_joint1", std::to_string(uniformChi2));
            EXPECT_GT(uniformChi2, 3.0 * CHI2_CRITICAL_19);
        }
    }
}

TEST(RiemannianMala, RejectsBadInput)
{
    const auto robot = catalogue::loadRobot("planar2");
    EXPECT_THROW(ompl_kef::neural::RiemannianMala(robot, 0.0), ompl_kef::util::Exception);
    EXPECT_THROW(ompl_kef::neural::RiemannianMala(robot, NAN), ompl_kef::util::Exception);
    EXPECT_THROW(ompl_kef::neural::RiemannianMala(nullptr, 0.1), ompl_kef::util::Exception);
    ompl_kef::neural::RiemannianMala mala(robot, 0.1);
    EXPECT_THROW(mala.start(Eigen::Vector2d(5.0, 0.0)), ompl_kef::util::Exception);
    EXPECT_TRUE(std::isinf(mala.logDensity(Eigen::Vector2d(5.0, 0.0))));
    // log rho = 0.5 log det M = 0.5 log(16 (2 - cos^2 q2)) for the paper's arm.
    EXPECT_NEAR(mala.logDensity(Eigen::Vector2d(0.3, 0.7)), 0.5 * std::log(16.0 * (2.0 - std::pow(std::cos(0.7), 2))),
                1e-8);
}

TEST(RiemannianMala, ChainsRunFreelyAlongAContinuousJointAndWrapIntoItsBox)
{
    // Joint 0 continuous on [-pi, pi), joint 1 bounded: the chain leaves the box along joint 0 (rho is periodic
    // there; nothing rejects it) and wrapped() maps it back, as the trainer's batches take it.
    const auto robot = kef_test::constantRobot(true);
    ompl_kef::neural::RiemannianMala mala(robot, 1.0);
    ompl_kef::util::SplitMix64 rng(5);
    ompl_kef::neural::RiemannianMala::Chain chain = mala.start(Eigen::Vector2d(3.0, 0.0));
    bool left = false;
    for (int s = 0; s < 2000; ++s)
    {
        mala.step(chain, rng);
        left = left || chain.q[0] >= M_PI || chain.q[0] < -M_PI;
        ASSERT_GE(chain.q[1], -M_PI);
        ASSERT_LE(chain.q[1], M_PI);
        const Eigen::VectorXd w = mala.wrapped(chain.q);
        ASSERT_GE(w[0], -M_PI);
        ASSERT_LT(w[0], M_PI);
        ASSERT_NEAR(std::remainder(w[0] - chain.q[0], 2.0 * M_PI), 0.0, 1e-9);
        ASSERT_EQ(w[1], chain.q[1]);
    }
    EXPECT_TRUE(left);
    // Bounded joints only: wrapped() is the identity, bit for bit (the shipped models' batches are unchanged).
    ompl_kef::neural::RiemannianMala bounded(catalogue::loadRobot("planar2"), 0.1);
    const Eigen::Vector2d q(3.0999, -2.5);
    EXPECT_EQ(bounded.wrapped(q), Eigen::VectorXd(q));
}
