/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <random>

#include "RobotTestSupport.h"

using namespace ompl_kef::robots;

namespace
{
    /** The fine reference of the issue: a midpoint rule with \p samples points per segment. */
    double midpointReference(const RobotModel &robot, const JointPath &path, int samples = 100000)
    {
        auto data = robot.createData();
        double total = 0.0;
        for (std::size_t s = 1; s < path.size(); ++s)
        {
            const Eigen::VectorXd dq = path[s] - path[s - 1];
            double sum = 0.0;
            for (int i = 0; i < samples; ++i)
            {
                const double t = (i + 0.5) / samples;
                const Eigen::MatrixXd &M = computeMassMatrix(robot, *data, path[s - 1] + t * dq);
                sum += std::sqrt(dq.dot(M * dq));
            }
            total += sum / samples;
        }
        return total;
    }

    std::shared_ptr<PlanarArm> makeThreeLinkArm()
    {
        std::vector<PlanarLink> links = {{1.0, 2.0, 0.4, 0.1}, {0.8, 1.5, 0.5, 0.05}, {0.6, 0.7, 0.6, 0.0}};
        return std::make_shared<PlanarArm>("general3", links, Eigen::VectorXd::Constant(3, -3.0),
                                           Eigen::VectorXd::Constant(3, 3.0));
    }
}  // namespace

TEST(MetricLength, Planar2StraightLineReference)
{
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();
    const JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
    const double length = pathMetricLength(*robot, *data, line);
    EXPECT_NEAR(length, 16.8497, 1e-3);
    EXPECT_NEAR(length, midpointReference(*robot, line), 1e-6 * length);
    // The other straight line of the fast-marching issue's targets.
    const JointPath second = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(1.5, -2.0)};
    EXPECT_NEAR(pathMetricLength(*robot, *data, second), 6.0403, 1e-3);
}

TEST(MetricLength, AgreesWithFineMidpointRuleOnRandomPaths)
{
    std::mt19937 rng(7);
    for (const auto &robot : {std::shared_ptr<const RobotModel>(ompl_kef::catalogue::paper2LinkArm()),
                              std::shared_ptr<const RobotModel>(makeThreeLinkArm())})
    {
        auto data = robot->createData();
        for (int trial = 0; trial < 5; ++trial)
        {
            JointPath path;
            for (int p = 0; p < 4; ++p)
            {
                Eigen::VectorXd q(robot->dimension());
                for (unsigned int i = 0; i < robot->dimension(); ++i)
                {
                    q[i] =
                        std::uniform_real_distribution<double>(robot->lowerBounds()[i], robot->upperBounds()[i])(rng);
                }
                path.push_back(q);
            }
            const double length = pathMetricLength(*robot, *data, path);
            EXPECT_NEAR(length, midpointReference(*robot, path), 1e-6 * length) << robot->name();
        }
    }
}

TEST(MetricLength, ConstantMetricIsExact)
{
    // One link: M = m c^2 + I is constant, so the length is sqrt(M) |dq|.
    const PlanarArm arm("one", {PlanarLink{1.5, 2.0, 0.7, 0.3}}, Eigen::VectorXd::Constant(1, -3.0),
                        Eigen::VectorXd::Constant(1, 3.0));
    auto data = arm.createData();
    const double M = 2.0 * 0.7 * 0.7 + 0.3;
    const JointPath path = {Eigen::VectorXd::Constant(1, -2.0), Eigen::VectorXd::Constant(1, 1.0),
                            Eigen::VectorXd::Constant(1, 0.5)};
    EXPECT_NEAR(pathMetricLength(arm, *data, path), std::sqrt(M) * 3.5, 1e-13);
}

TEST(MetricLength, SegmentAlongQ1HasClosedForm)
{
    // Moving joint 1 only, M11 = 12 + 8 cos q2 is constant along the segment.
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();
    const double q2 = 0.9;
    const double expected = std::sqrt(12.0 + 8.0 * std::cos(q2)) * 2.5;
    EXPECT_NEAR(segmentMetricLength(*robot, *data, Eigen::Vector2d(-1.0, q2), Eigen::Vector2d(1.5, q2)), expected,
                1e-13);
}

TEST(MetricLength, DegenerateAndNonFiniteInput)
{
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();
    const Eigen::Vector2d a(0.3, 0.4);
    EXPECT_EQ(segmentMetricLength(*robot, *data, a, a), 0.0);
    EXPECT_EQ(pathMetricLength(*robot, *data, {}), 0.0);
    EXPECT_EQ(pathMetricLength(*robot, *data, {a}), 0.0);
    EXPECT_TRUE(std::isinf(segmentMetricLength(*robot, *data, a, Eigen::Vector2d(std::nan(""), 0.0))));
    EXPECT_TRUE(std::isinf(segmentMetricLength(*robot, *data, a, Eigen::Vector2d(INFINITY, 0.0))));
    EXPECT_THROW(segmentMetricLength(*robot, *data, a, Eigen::Vector3d(0.0, 0.0, 0.0)), ompl_kef::util::Exception);
}

TEST(MetricLength, BoundedWorkForImpossibleTolerance)
{
    // A zero tolerance cannot be met; the piece budget ends the bisection and the value stays accurate.
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();
    QuadratureOptions options;
    options.relativeTolerance = 0.0;
    options.absoluteTolerance = 0.0;
    options.maxPieces = 64;
    const JointPath line = {Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
    EXPECT_NEAR(pathMetricLength(*robot, *data, line, options), pathMetricLength(*robot, *data, line), 1e-10);
}

TEST(MetricLength, EuclideanLength)
{
    const JointPath path = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.0, 4.0), Eigen::Vector2d(3.0, 5.0)};
    EXPECT_DOUBLE_EQ(pathEuclideanLength(path), 6.0);
}

TEST(MetricLength, LooseToleranceStaysAccurateOnLongSegments)
{
    // Regression: on a segment spanning several radians the 3- and 7-point rules agreed to 1e-4 while both were
    // 3.2e-4 off; segments are now cut into pieces of at most maxInitialStep (0.5 rad) first.
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();
    QuadratureOptions loose;
    loose.relativeTolerance = 1e-4;
    QuadratureOptions tight;
    tight.relativeTolerance = 1e-13;
    tight.absoluteTolerance = 0.0;
    const Eigen::Vector2d a(1.85355, -1.77192), b(-0.437822, 3.12714);
    const double reference = segmentMetricLength(*robot, *data, a, b, tight);
    EXPECT_NEAR(segmentMetricLength(*robot, *data, a, b, loose), reference, 1e-4 * reference);
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i)
    {
        const Eigen::Vector2d p(u(rng), u(rng)), q(u(rng), u(rng));
        const double t = segmentMetricLength(*robot, *data, p, q, tight);
        worst = std::max(worst, std::abs(segmentMetricLength(*robot, *data, p, q, loose) - t) / t);
    }
    EXPECT_LT(worst, 1e-4);
    // Without the cut the old behaviour comes back: the test can tell.
    QuadratureOptions uncut = loose;
    uncut.maxInitialStep = 0.0;
    EXPECT_GT(std::abs(segmentMetricLength(*robot, *data, a, b, uncut) - reference) / reference, 1e-4);
}

TEST(MetricLength, ContinuousJointGoesTheShortWayRound)
{
    // tree.urdf's j_b is continuous: a segment from 3.0 to -3.0 crosses the seam (0.283 rad), as the state space
    // interpolates, and measures what the segment from 3.0 to 2 pi - 3.0 measures.
    KinematicTreeOptions options;
    options.plannedJoints = {"j_b", "j_a"};
    const KinematicTree tree(parseUrdfFile(kef_test::urdfTestFile("tree.urdf")), options);
    ASSERT_TRUE(tree.isContinuous(0));
    ASSERT_FALSE(tree.isContinuous(1));
    auto data = tree.createData();
    const Eigen::Vector2d a(3.0, 0.2), b(-3.0, 0.15), unwrapped(2.0 * M_PI - 3.0, 0.15);
    const double across = segmentMetricLength(tree, *data, a, b);
    EXPECT_NEAR(across, segmentMetricLength(tree, *data, a, unwrapped), 1e-12 * across);
    EXPECT_NEAR(across, midpointReference(tree, {a, unwrapped}, 20000), 1e-6 * across);
    // The long way (6 rad in j_b) is what the segment measured before: several times longer.
    EXPECT_GT(midpointReference(tree, {a, b}, 20000), 5.0 * across);
    EXPECT_NEAR(pathMetricLength(tree, *data, {a, b, a}), 2.0 * across, 1e-12 * across);
}
