/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <iostream>
#include <random>
#include <utility>
#include <vector>

#include "base/TestRobots.h"

using namespace ompl_kef::robots;

namespace
{
    JointPath straightLine(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        return {a, b};
    }

    /** A wiggly path between a and b with \p points points. */
    JointPath wigglyPath(const Eigen::VectorXd &a, const Eigen::VectorXd &b, int points, double amplitude,
                         std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(-amplitude, amplitude);
        JointPath path;
        for (int i = 0; i < points; ++i)
        {
            const double t = static_cast<double>(i) / (points - 1);
            Eigen::VectorXd q = a + t * (b - a);
            if (i > 0 && i + 1 < points)
            {
                for (Eigen::Index k = 0; k < q.size(); ++k)
                {
                    q[k] += u(rng);
                }
            }
            path.push_back(q);
        }
        return path;
    }
}  // namespace

TEST(DiscreteGeodesic, EnergyGradientMatchesFiniteDifferencesPlanar2)
{
    auto robot = ompl_kef::catalogue::loadRobot("planar2");
    auto data = robot->createData();
    std::mt19937 rng(3);
    const JointPath path = wigglyPath(Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0), 7, 0.3, rng);
    Eigen::MatrixXd G;
    const double E = discretePathEnergy(*robot, *data, path, &G);
    EXPECT_DOUBLE_EQ(E, discretePathEnergy(*robot, *data, path));
    ASSERT_EQ(G.rows(), 2);
    ASSERT_EQ(G.cols(), 7);
    const double h = 1e-6;
    for (std::size_t j = 0; j < path.size(); ++j)
    {
        for (int k = 0; k < 2; ++k)
        {
            JointPath p = path, m = path;
            p[j][k] += h;
            m[j][k] -= h;
            const double fd = (discretePathEnergy(*robot, *data, p) - discretePathEnergy(*robot, *data, m)) / (2.0 * h);
            EXPECT_NEAR(G(k, static_cast<Eigen::Index>(j)), fd, 1e-6 * (1.0 + std::abs(fd))) << j << "," << k;
        }
    }
}

TEST(DiscreteGeodesic, EnergyGradientMatchesFiniteDifferencesFranka)
{
    auto robot = ompl_kef::catalogue::loadRobot("franka_nohand");
    auto data = robot->createData();
    std::mt19937 rng(5);
    const Eigen::VectorXd lo = robot->lowerBounds(), hi = robot->upperBounds();
    const Eigen::VectorXd a = lo + 0.3 * (hi - lo), b = lo + 0.7 * (hi - lo);
    const JointPath path = wigglyPath(a, b, 5, 0.2, rng);
    Eigen::MatrixXd G;
    discretePathEnergy(*robot, *data, path, &G);
    const double h = 1e-6;
    for (std::size_t j = 0; j < path.size(); ++j)
    {
        for (int k = 0; k < 7; ++k)
        {
            JointPath p = path, m = path;
            p[j][k] += h;
            m[j][k] -= h;
            const double fd = (discretePathEnergy(*robot, *data, p) - discretePathEnergy(*robot, *data, m)) / (2.0 * h);
            EXPECT_NEAR(G(k, static_cast<Eigen::Index>(j)), fd, 1e-6 * (1.0 + std::abs(fd))) << j << "," << k;
        }
    }
}

TEST(DiscreteGeodesic, EnergyOfConstantMetricStraightLineIsSquaredLength)
{
    // E = N sum dq^T A dq = (sqrt(Δ^T A Δ))^2 for N equal segments of a straight line.
    auto robot = kef_test::constantRobot();
    auto data = robot->createData();
    const Eigen::Vector2d a(-1.0, 0.5), b(2.0, -1.5);
    const JointPath path = subdividePath({a, b}, (b - a).norm() / 9.0);
    ASSERT_EQ(path.size(), 10u);
    const double L = robot->exactDistance(a, b);
    EXPECT_NEAR(discretePathEnergy(*robot, *data, path), L * L, 1e-12 * L * L);
}

TEST(DiscreteGeodesic, Planar2StraightLineConvergesToFastMarchingGeodesic)
{
    auto robot = ompl_kef::catalogue::loadRobot("planar2");
    const Eigen::Vector2d a(-0.5, -0.8), b(2.5, 2.0);
    DiscreteGeodesicOptions options;
    options.segments = 32;
    options.subdivisions = 1;
    const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, straightLine(a, b), options);
    EXPECT_TRUE(r.converged);
    std::cout << "planar2 discrete geodesic: " << r.metricLength << " after " << r.iterations << " iterations, "
              << r.time << " s" << std::endl;
    EXPECT_NEAR(r.initialMetricLength, 16.8497, 1e-3);
    // The converged fast-marching geodesic length of this query.
    EXPECT_NEAR(r.metricLength / 12.8803, 1.0, 2e-3) << r.metricLength;
    EXPECT_LE(r.metricLength, r.initialMetricLength);
    EXPECT_TRUE(r.path.front().isApprox(a));
    EXPECT_TRUE(r.path.back().isApprox(b));
    EXPECT_GE(r.path.size(), 60u);
    // Constant speed: every segment has about the same metric length.
    auto data = robot->createData();
    double shortest = 1e9, longest = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i)
    {
        const double l = segmentMetricLength(*robot, *data, r.path[i - 1], r.path[i]);
        shortest = std::min(shortest, l);
        longest = std::max(longest, l);
    }
    EXPECT_LT(longest / shortest, 1.05);
}

TEST(DiscreteGeodesic, ConstantMetricStraightLineStays)
{
    auto robot = kef_test::constantRobot();
    const Eigen::Vector2d a(-1.0, 0.5), b(2.0, -1.5);
    std::mt19937 rng(11);
    // From a wiggly path, the optimum is the straight line (the exact geodesic of a constant metric).
    const JointPath start = wigglyPath(a, b, 9, 0.3, rng);
    DiscreteGeodesicOptions tight;
    tight.energyTolerance = 1e-15;
    tight.gradientTolerance = 1e-10;
    const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, start, tight);
    EXPECT_NEAR(r.metricLength, robot->exactDistance(a, b), 1e-6);
    for (const auto &q : r.path)
    {
        // Distance of q from the line through a and b.
        const Eigen::Vector2d d = (b - a).normalized();
        const Eigen::Vector2d p = q - a;
        EXPECT_LT(std::abs(p.x() * d.y() - p.y() * d.x()), 1e-5);
    }
    // From the straight line itself, nothing moves.
    const DiscreteGeodesicResult s = minimizeDiscreteGeodesic(*robot, straightLine(a, b));
    EXPECT_TRUE(s.converged);
    EXPECT_NEAR(s.metricLength, robot->exactDistance(a, b), 1e-9);
    for (const auto &q : s.path)
    {
        const Eigen::Vector2d d = (b - a).normalized();
        const Eigen::Vector2d p = q - a;
        EXPECT_LT(std::abs(p.x() * d.y() - p.y() * d.x()), 1e-12);
    }
}

TEST(DiscreteGeodesic, NeverLongerThanInput)
{
    auto robot = ompl_kef::catalogue::loadRobot("planar2");
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 10; ++trial)
    {
        const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
        const JointPath start = wigglyPath(a, b, 2 + trial, 0.2, rng);
        DiscreteGeodesicOptions options;
        options.segments = 8 + trial;
        options.subdivisions = trial % 2;
        options.maxIterations = 3 * trial;  // includes runs that stop early
        const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, start, options);
        EXPECT_LE(r.metricLength, r.initialMetricLength) << trial;
        auto data = robot->createData();
        EXPECT_NEAR(r.metricLength, pathMetricLength(*robot, *data, r.path), 1e-12);
        for (const auto &q : r.path)
        {
            EXPECT_TRUE(robot->isWithinBounds(q));
        }
    }
}

TEST(DiscreteGeodesic, ConstraintsAreKept)
{
    // A disc the straight geodesic would cross: every point of the result stays outside it, and it is not longer.
    auto robot = kef_test::constantRobot();
    const Eigen::Vector2d centre(0.5, 0.0);
    const double radius = 0.4;
    auto outside = [&](const Eigen::VectorXd &q) { return (q - centre).norm() > radius; };
    DiscreteGeodesicConstraints constraints;
    constraints.stateValid = outside;
    constraints.motionValid = [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        for (int i = 0; i <= 50; ++i)
        {
            if (!outside(a + (i / 50.0) * (b - a)))
            {
                return false;
            }
        }
        return true;
    };
    const JointPath start = {Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(-1.0, 1.0), Eigen::Vector2d(2.0, 1.0),
                             Eigen::Vector2d(2.0, 0.0)};
    const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, start, {}, constraints);
    EXPECT_LT(r.metricLength, 0.95 * r.initialMetricLength);
    for (std::size_t i = 0; i < r.path.size(); ++i)
    {
        EXPECT_TRUE(outside(r.path[i]));
        if (i > 0)
        {
            EXPECT_TRUE(constraints.motionValid(r.path[i - 1], r.path[i]));
        }
    }
    // An input that violates the constraints is refused.
    EXPECT_THROW(
        minimizeDiscreteGeodesic(*robot, {Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(2.0, 0.0)}, {}, constraints),
        ompl_kef::util::Exception);
}

TEST(DiscreteGeodesic, BadInputThrows)
{
    auto robot = ompl_kef::catalogue::loadRobot("planar2");
    EXPECT_THROW(minimizeDiscreteGeodesic(*robot, {Eigen::Vector2d(0.0, 0.0)}), ompl_kef::util::Exception);
    EXPECT_THROW(minimizeDiscreteGeodesic(*robot, {Eigen::Vector2d(0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0)}),
                 ompl_kef::util::Exception);
    EXPECT_THROW(minimizeDiscreteGeodesic(*robot, {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(NAN, 0.0)}),
                 ompl_kef::util::Exception);
    EXPECT_THROW(subdividePath({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0)}, 0.0), ompl_kef::util::Exception);
    auto data = robot->createData();
    EXPECT_TRUE(std::isinf(discretePathEnergy(*robot, *data, {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(NAN, 0.0)})));
    // A degenerate query (start == goal) gives the zero-length path.
    const DiscreteGeodesicResult r =
        minimizeDiscreteGeodesic(*robot, {Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.3, 0.2)});
    EXPECT_EQ(r.metricLength, 0.0);
}

TEST(DiscreteGeodesic, RelaxesABentPathOntoTheKnownGeodesicAtTheElbowStretchedOut)
{
    // At q2 = pi the arm folds back: M11 = 12 + 8 cos q2 = 4 is its minimum over q2, dM/dq2 = 0 there, so the
    // line q2 = pi is a locally minimal geodesic of metric length sqrt(4) |dq1| = 2 |dq1|.
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    const double pi = M_PI;
    const JointPath bent = {Eigen::Vector2d(-1.0, pi), Eigen::Vector2d(0.0, pi - 0.4), Eigen::Vector2d(1.0, pi)};
    DiscreteGeodesicOptions options;
    options.segments = 32;
    options.subdivisions = 0;
    const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, bent, options);
    EXPECT_EQ(r.path.front(), bent.front());
    EXPECT_EQ(r.path.back(), bent.back());
    EXPECT_GT(r.initialMetricLength, 4.1);
    EXPECT_NEAR(r.metricLength, 4.0, 1e-4);
}

TEST(DiscreteGeodesic, ReproducesTheIssueReferenceLengthsFromTheSeedPoint)
{
    // The fast-marching issue's converged references from (-0.5, -0.8): U(2.5, 2.0) = 12.8803,
    // U(1.5, -2.0) = 5.6250.
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    DiscreteGeodesicOptions options;
    options.segments = 64;
    options.subdivisions = 1;  // 128 segments
    const Eigen::Vector2d seed(-0.5, -0.8);
    const std::vector<std::pair<Eigen::Vector2d, double>> references = {{Eigen::Vector2d(2.5, 2.0), 12.8803},
                                                                        {Eigen::Vector2d(1.5, -2.0), 5.6250}};
    for (const auto &[goal, expected] : references)
    {
        const DiscreteGeodesicResult r = minimizeDiscreteGeodesic(*robot, {seed, goal}, options);
        EXPECT_TRUE(r.converged) << goal.transpose();
        EXPECT_NEAR(r.metricLength, expected, 2e-4 * expected) << goal.transpose();
    }
}
