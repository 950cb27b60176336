/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The geometric Jacobian of any model (analytic on the Franka against differences of its link poses, differences on
// planar2 against the rotation about its first axis) and the task-space metric Lambda = (J M^-1 J^T)^-1: its
// identities, the least-energy property of the M-weighted pseudo-inverse, and the metric length of a straight
// end-effector segment against the joint path that tracks it; the gradient of a straight segment's metric length
// against differences.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/SegmentLengthGradient.h>
#include <ompl_kef/robots/TaskSpaceMetric.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <functional>
#include <random>

using namespace ompl_kef::robots;

namespace
{
    const char *const TOOL = "panda_hand_tcp";

    /** The Franka's ready configuration (away from singularities and limits). */
    Eigen::VectorXd ready()
    {
        Eigen::VectorXd q(7);
        q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
        return q;
    }

    /** Entries uniform in [-1, 1). */
    Eigen::VectorXd randomVector(std::mt19937_64 &rng, Eigen::Index n)
    {
        return ompl_kef::util::uniformInBox(rng, Eigen::VectorXd::Constant(n, -1.0), Eigen::VectorXd::Constant(n, 1.0));
    }

    Eigen::Vector3d rotationVectorOf(const Eigen::Matrix3d &R)
    {
        const Eigen::AngleAxisd aa(R);
        return aa.angle() * aa.axis();
    }

    /** The joint velocity field that tracks a task-space velocity: minimum-energy or minimum-norm. */
    using Tracker = std::function<Eigen::VectorXd(const Eigen::VectorXd &q)>;

    /** RK4 of dq/ds = velocity(q) over s in [0, 1] in \p steps steps, every point kept. */
    JointPath track(const Eigen::VectorXd &q0, const Tracker &velocity, int steps)
    {
        JointPath path{q0};
        const double h = 1.0 / steps;
        for (int i = 0; i < steps; ++i)
        {
            const Eigen::VectorXd &q = path.back();
            const Eigen::VectorXd k1 = velocity(q);
            const Eigen::VectorXd k2 = velocity(q + 0.5 * h * k1);
            const Eigen::VectorXd k3 = velocity(q + 0.5 * h * k2);
            const Eigen::VectorXd k4 = velocity(q + h * k3);
            path.push_back(q + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
        }
        return path;
    }

    /** Composite Simpson's rule of sqrt(x'^T Lambda(q(s)) x') over the tracked points (an even number of
        steps): the task-space metric length of the segment x(s) = x0 + s x'. */
    double taskSpaceLength(const RobotModel &robot, RobotData &data, int link, const JointPath &path,
                           const Eigen::VectorXd &xdot, TaskSpace space)
    {
        const auto steps = static_cast<int>(path.size()) - 1;
        double sum = 0.0;
        for (int i = 0; i <= steps; ++i)
        {
            const double w = (i == 0 || i == steps) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
            const Eigen::MatrixXd lambda =
                computeTaskSpaceMetric(robot, data, link, path[static_cast<std::size_t>(i)], space);
            sum += w * std::sqrt(xdot.dot(lambda * xdot));
        }
        return sum / (3.0 * steps);
    }
}  // namespace

TEST(LinkJacobian, FrankaMatchesDifferencesOfItsLinkPoses)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    const int tool = linkIndexOrThrow(*franka, TOOL);
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 5; ++trial)
    {
        const Eigen::VectorXd q = ompl_kef::util::uniformInBox(rng, franka->lowerBounds(), franka->upperBounds());
        LinkJacobian J;
        computeGeometricJacobian(*franka, *data, tool, q, J);
        ASSERT_EQ(J.cols(), 7);
        const double h = 1e-6;
        for (Eigen::Index k = 0; k < 7; ++k)
        {
            Eigen::VectorXd qp = q, qm = q;
            qp[k] += h;
            qm[k] -= h;
            const LinkPose p = computeLinkPose(*franka, *data, tool, qp);
            const LinkPose m = computeLinkPose(*franka, *data, tool, qm);
            const Eigen::Vector3d v = (p.position - m.position) / (2.0 * h);
            const Eigen::Vector3d w =
                rotationVectorOf(p.orientation.toRotationMatrix() * m.orientation.toRotationMatrix().transpose()) /
                (2.0 * h);
            EXPECT_LT((J.col(k).head<3>() - v).norm(), 1e-7) << "joint " << k;
            EXPECT_LT((J.col(k).tail<3>() - w).norm(), 1e-7) << "joint " << k;
        }
    }
}

TEST(LinkJacobian, Planar2FirstColumnIsTheRotationAboutTheBaseAxis)
{
    // planar2's joints turn about the world z axis, the first through the origin: the frame of link2 (at joint 2)
    // moves with v = e_z x p for joint 1 and not at all for joint 2; both turn it at unit rate about z.
    const auto planar = ompl_kef::catalogue::loadRobot("planar2");
    auto data = planar->createData();
    const int link2 = linkIndexOrThrow(*planar, "link2");
    Eigen::VectorXd q(2);
    q << 0.7, -1.2;
    LinkJacobian J;
    computeGeometricJacobian(*planar, *data, link2, q, J);
    const Eigen::Vector3d p = data->linkFrames[static_cast<std::size_t>(link2)].translation();
    ASSERT_GT(p.norm(), 0.1);
    EXPECT_LT((J.col(0).head<3>() - Eigen::Vector3d::UnitZ().cross(p)).norm(), 1e-8);
    EXPECT_LT(J.col(1).head<3>().norm(), 1e-8);
    EXPECT_LT((J.col(0).tail<3>() - Eigen::Vector3d::UnitZ()).norm(), 1e-8);
    EXPECT_LT((J.col(1).tail<3>() - Eigen::Vector3d::UnitZ()).norm(), 1e-8);
}

TEST(LinkJacobian, RefusesABadLinkOrConfiguration)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    LinkJacobian J;
    EXPECT_THROW(computeGeometricJacobian(*franka, *data, -1, ready(), J), ompl_kef::util::Exception);
    EXPECT_THROW(computeGeometricJacobian(*franka, *data, 1000, ready(), J), ompl_kef::util::Exception);
    EXPECT_THROW(computeGeometricJacobian(*franka, *data, 1, Eigen::VectorXd::Zero(3), J), ompl_kef::util::Exception);
    Eigen::VectorXd nan = ready();
    nan[2] = std::nan("");
    EXPECT_THROW(computeGeometricJacobian(*franka, *data, 1, nan, J), ompl_kef::util::Exception);
}

TEST(TaskSpaceMetric, IsThePullBackByTheMassWeightedPseudoInverse)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    const int tool = linkIndexOrThrow(*franka, TOOL);
    std::mt19937_64 rng(8);
    for (TaskSpace space : {TaskSpace::POSITION, TaskSpace::POSE})
    {
        const int m = taskSpaceDimension(space);
        const Eigen::VectorXd q = ready() + 0.3 * randomVector(rng, 7);
        const Eigen::MatrixXd lambda = computeTaskSpaceMetric(*franka, *data, tool, q, space);
        LinkJacobian full;
        computeGeometricJacobian(*franka, *data, tool, q, full);
        const Eigen::MatrixXd J = full.topRows(m);
        const Eigen::MatrixXd M = computeMassMatrix(*franka, *data, q);
        const Eigen::MatrixXd Jsharp = M.inverse() * J.transpose() * lambda;  // M-weighted pseudo-inverse
        EXPECT_LT((Jsharp.transpose() * M * Jsharp - lambda).norm(), 1e-9 * lambda.norm());
        EXPECT_LT((lambda * (J * M.inverse() * J.transpose()) - Eigen::MatrixXd::Identity(m, m)).norm(), 1e-9);
        for (int trial = 0; trial < 5; ++trial)
        {
            const Eigen::VectorXd xdot = randomVector(rng, m);
            const Eigen::VectorXd qdot = minimumEnergyJointVelocity(*franka, *data, tool, q, xdot, space);
            EXPECT_LT((J * qdot - xdot).norm(), 1e-9 * xdot.norm());
            const double least = qdot.dot(M * qdot);
            EXPECT_NEAR(least, xdot.dot(lambda * xdot), 1e-9 * least);
            // Any other joint velocity with the same task velocity (plus a null-space motion) has more energy,
            // the minimum-norm one of the Euclidean pseudo-inverse among them.
            const Eigen::MatrixXd pinv = J.completeOrthogonalDecomposition().pseudoInverse();
            const Eigen::VectorXd minimumNorm = pinv * xdot;
            const Eigen::VectorXd other = qdot + (Eigen::MatrixXd::Identity(7, 7) - pinv * J) * randomVector(rng, 7);
            EXPECT_GT(minimumNorm.dot(M * minimumNorm), least * (1.0 + 1e-6));
            EXPECT_GE(other.dot(M * other), least);
        }
    }
}

TEST(TaskSpaceMetric, StraightSegmentLengthIsTheMetricLengthOfTheJointMotionTrackingIt)
{
    // A 5.4 cm straight motion of the Franka's tool, tracked in joint space by the least-energy velocity
    // q' = J# x' (RK4, 64 steps). Both sides approximate int_0^1 sqrt(q'^T M q') ds = int_0^1 sqrt(x'^T Lambda x')
    // ds: the task side by Simpson's rule over the tracked points (error O(h^4)), the joint side by
    // pathMetricLength() of the tracking polyline, whose chords are shorter than the curve by a relative
    // O(h^2 kappa^2 / 24) (here about 1e-7: the joint path bends little over 5 cm). So they must agree to 1e-5,
    // while the joint motion of the Euclidean pseudo-inverse along the same segment is longer (by 10% and more
    // for the position alone), never shorter.
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    const int tool = linkIndexOrThrow(*franka, TOOL);
    for (TaskSpace space : {TaskSpace::POSITION, TaskSpace::POSE})
    {
        Eigen::VectorXd xdot = Eigen::VectorXd::Zero(taskSpaceDimension(space));
        xdot.head<3>() << 0.03, -0.02, 0.04;  // a fixed orientation for POSE
        const Tracker leastEnergy = [&](const Eigen::VectorXd &q)
        { return minimumEnergyJointVelocity(*franka, *data, tool, q, xdot, space); };
        const JointPath path = track(ready(), leastEnergy, 64);
        const LinkPose begin = computeLinkPose(*franka, *data, tool, path.front());
        const LinkPose end = computeLinkPose(*franka, *data, tool, path.back());
        ASSERT_LT((end.position - begin.position - xdot.head<3>()).norm(), 1e-8) << "the tracking drifted";
        const double task = taskSpaceLength(*franka, *data, tool, path, xdot, space);
        const double joint = pathMetricLength(*franka, *data, path);
        EXPECT_NEAR(joint / task, 1.0, 1e-5) << "task " << task << ", joint " << joint;

        const Tracker leastNorm = [&](const Eigen::VectorXd &q)
        {
            LinkJacobian J;
            computeGeometricJacobian(*franka, *data, tool, q, J);
            return Eigen::VectorXd(J.topRows(xdot.size()).completeOrthogonalDecomposition().pseudoInverse() * xdot);
        };
        const double minimumNormLength = pathMetricLength(*franka, *data, track(ready(), leastNorm, 64));
        // Measured: 22.6% longer for POSITION (a 4-D null space to waste energy in), 2.3e-5 for POSE (1-D).
        EXPECT_GT(minimumNormLength, (space == TaskSpace::POSITION ? 1.1 : 1.0 - 1e-6) * task);
    }
}

TEST(TaskSpaceMetric, RefusesASingularityAndABadVelocity)
{
    const auto planar = ompl_kef::catalogue::loadRobot("planar2");
    auto data = planar->createData();
    const int link2 = linkIndexOrThrow(*planar, "link2");
    EXPECT_THROW(computeTaskSpaceMetric(*planar, *data, link2, Eigen::Vector2d(0.3, 0.4), TaskSpace::POSE),
                 ompl_kef::util::Exception);
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto fdata = franka->createData();
    const int tool = linkIndexOrThrow(*franka, TOOL);
    EXPECT_THROW(
        minimumEnergyJointVelocity(*franka, *fdata, tool, ready(), Eigen::VectorXd::Zero(6), TaskSpace::POSITION),
        ompl_kef::util::Exception);
    EXPECT_THROW(minimumEnergyJointVelocity(*franka, *fdata, tool, ready(), Eigen::Vector3d(std::nan(""), 0.0, 0.0),
                                            TaskSpace::POSITION),
                 ompl_kef::util::Exception);
}

TEST(SegmentLengthGradient, MatchesCentralDifferencesOfTheMetricLength)
{
    // The straight-line fallback of energy-aware IK descends this gradient; central differences of the adaptive
    // segmentMetricLength() (relative accuracy 1e-12 here) with h = 1e-5 are accurate to about 1e-8.
    for (const char *name : {"franka", "planar2"})
    {
        const auto robot = ompl_kef::catalogue::loadRobot(name);
        auto data = robot->createData();
        std::mt19937_64 rng(11);
        QuadratureOptions accurate;
        accurate.relativeTolerance = 1e-12;
        for (int trial = 0; trial < 3; ++trial)
        {
            const Eigen::VectorXd a = ompl_kef::util::uniformInBox(rng, robot->lowerBounds(), robot->upperBounds());
            const Eigen::VectorXd b = a + 0.6 * randomVector(rng, a.size());
            Eigen::VectorXd g;
            const double length = segmentMetricLengthGradient(*robot, *data, a, b, g);
            EXPECT_NEAR(length, segmentMetricLength(*robot, *data, a, b, accurate), 1e-6 * length) << name;
            const double h = 1e-5;
            for (Eigen::Index k = 0; k < a.size(); ++k)
            {
                Eigen::VectorXd bp = b, bm = b;
                bp[k] += h;
                bm[k] -= h;
                const double fd = (segmentMetricLength(*robot, *data, a, bp, accurate) -
                                   segmentMetricLength(*robot, *data, a, bm, accurate)) /
                                  (2.0 * h);
                EXPECT_NEAR(g[k], fd, 1e-6 * (1.0 + g.norm())) << name << " joint " << k;
            }
        }
    }
}

TEST(SegmentLengthGradient, IsZeroForAPointAndRefusesBadPoints)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    Eigen::VectorXd g;
    EXPECT_EQ(segmentMetricLengthGradient(*franka, *data, ready(), ready(), g), 0.0);
    EXPECT_EQ(g, Eigen::VectorXd::Zero(7));
    EXPECT_THROW(segmentMetricLengthGradient(*franka, *data, ready(), Eigen::VectorXd::Zero(3), g),
                 ompl_kef::util::Exception);
    Eigen::VectorXd nan = ready();
    nan[0] = std::nan("");
    EXPECT_THROW(segmentMetricLengthGradient(*franka, *data, nan, ready(), g), ompl_kef::util::Exception);
}
