/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/JointMotionValidity.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/trajectory/ConstantEnergy.h>
#include <ompl_kef/trajectory/PathTimer.h>
#include <ompl_kef/trajectory/TimeOptimal.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>

#include "TrajectoryCases.h"

using namespace ompl_kef;
using ompl_kef_test::INF;

namespace
{
    robots::JointLimits frankaLimits(const robots::RobotModel &franka)
    {
        robots::JointLimits limits = robots::jointLimits(franka);
        limits.acceleration = ompl_kef_test::frankaAccelerationLimits();
        return limits;
    }

    /** An L-shaped planar2 path: (0, 0) -> (1, 0) -> (1, 1). */
    robots::JointPath lPath()
    {
        return {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0)};
    }

    /** Distance of \p q from the L of lPath() (max norm). */
    double distanceFromL(const Eigen::VectorXd &q)
    {
        const double toFirst = std::max(std::abs(q[1]), std::max(0.0, q[0] - 1.0) + std::max(0.0, -q[0]));
        const double toSecond = std::max(std::abs(q[0] - 1.0), std::max(0.0, q[1] - 1.0) + std::max(0.0, -q[1]));
        return std::min(toFirst, toSecond);
    }

    /** A motion validity callback that accepts the segment a-b when both ends lie within \p width of the L. */
    trajectory::MotionValidity insideL(double width)
    {
        return [width](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
        { return distanceFromL(a) <= width && distanceFromL(b) <= width; };
    }
}  // namespace

TEST(PathTimer, TimesAsTheFreeFunctionsDo)
{
    const auto franka = catalogue::loadRobot("franka");
    const robots::JointLimits limits = frankaLimits(*franka);
    const robots::JointPath path = ompl_kef_test::bentPath(*franka, 40);
    const trajectory::PathTimer timer(franka, limits);

    trajectory::TimingRequest request;
    const trajectory::TimedPath fastest = timer.time(path, request);
    const trajectory::SmoothPath curve(path);
    const double expected = trajectory::timeOptimal(curve, *franka, limits, request.options).duration();
    EXPECT_EQ(fastest.smoothing, trajectory::Smoothing::SPLINE);
    EXPECT_DOUBLE_EQ(fastest.profile.duration(), expected);
    EXPECT_DOUBLE_EQ(fastest.figures.duration, expected);
    EXPECT_TRUE(fastest.figures.limitsRespected);
    EXPECT_EQ(fastest.trajectory.samples(), static_cast<Eigen::Index>(std::floor(expected * 100.0 - 1e-9)) + 2);

    request.mode = trajectory::TimingMode::CONSTANT_ENERGY;
    const trajectory::TimedPath shortest = timer.time(path, request);
    EXPECT_DOUBLE_EQ(shortest.figures.duration,
                     trajectory::shortestConstantEnergyDuration(curve, *franka, limits, request.options));
    EXPECT_GT(shortest.figures.duration, fastest.figures.duration);  // rest to rest is not constant speed
    request.duration = 2.0 * shortest.figures.duration;
    const trajectory::TimedPath slower = timer.time(path, request);
    EXPECT_DOUBLE_EQ(slower.figures.duration, request.duration);
    // Constant speed: the action is L^2 / (2T), so doubling T halves it.
    EXPECT_NEAR(slower.figures.action, 0.5 * shortest.figures.action, 2e-3 * shortest.figures.action);
}

TEST(PathTimer, RefusesWhatCannotBeTimed)
{
    const auto franka = catalogue::loadRobot("franka");
    const robots::JointLimits limits = frankaLimits(*franka);
    const robots::JointPath path = ompl_kef_test::bentPath(*franka, 5);
    const trajectory::PathTimer timer(franka, limits);
    const auto refuses = [&](const robots::JointPath &p, const trajectory::TimingRequest &r, const std::string &needle)
    {
        try
        {
            timer.time(p, r);
            ADD_FAILURE() << "no exception; expected one with '" << needle << "'";
        }
        catch (const util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    trajectory::TimingRequest request;
    refuses({path[0]}, request, "at least 2");
    refuses({path[0], Eigen::VectorXd::Zero(3)}, request, "waypoint 1: has 3 entries; expected one per joint");
    request.rateHz = 0.0;
    refuses(path, request, "sample rate");
    request = {};
    request.duration = 1.0;
    refuses(path, request, "applies to constant-energy timing only");
    request.mode = trajectory::TimingMode::CONSTANT_ENERGY;
    request.duration = 0.01;
    refuses(path, request, "too short for the joint limits");

    robots::JointLimits none = limits;
    none.velocity.setConstant(INF);
    none.acceleration.setConstant(INF);
    none.effort.setConstant(INF);
    const trajectory::PathTimer unlimited(franka, none);
    EXPECT_THROW(unlimited.time(path, {}), util::Exception);  // time-optimal needs velocity limits
    trajectory::TimingRequest constant;
    constant.mode = trajectory::TimingMode::CONSTANT_ENERGY;
    EXPECT_THROW(unlimited.time(path, constant), util::Exception);
    constant.duration = 3.0;
    EXPECT_DOUBLE_EQ(unlimited.time(path, constant).figures.duration, 3.0);

    robots::JointLimits shortLimits = limits;
    shortLimits.effort.resize(6);
    EXPECT_THROW(trajectory::PathTimer(franka, shortLimits), util::Exception);
    EXPECT_THROW(trajectory::PathTimer(nullptr, limits), util::Exception);
}

TEST(PathTimer, ASplineThatLeavesTheCorridorIsDensified)
{
    const auto planar2 = catalogue::loadRobot("planar2");
    trajectory::PathTimer timer(planar2, ompl_kef_test::uniformLimits(2, 2.0, 10.0, INF));
    // The spline through the corner (one parabola) cuts it by far more than 0.02.
    const trajectory::TimedPath loose = timer.time(lPath(), {});
    EXPECT_EQ(loose.smoothing, trajectory::Smoothing::SPLINE);
    timer.setMotionValidity(insideL(0.02), 0.01);
    const trajectory::TimedPath tight = timer.time(lPath(), {});
    EXPECT_EQ(tight.smoothing, trajectory::Smoothing::DENSIFIED_SPLINE);
    double farthest = 0.0;
    for (Eigen::Index k = 0; k < tight.trajectory.samples(); ++k)
        farthest = std::max(farthest, distanceFromL(tight.trajectory.position.col(k)));
    EXPECT_LE(farthest, 0.02);
    EXPECT_TRUE(tight.figures.limitsRespected) << "peak acceleration ratio " << tight.figures.peakAccelerationRatio;
    EXPECT_GT(tight.figures.duration, loose.figures.duration);  // the corner is taken slowly

    timer.setMotionValidity([](const Eigen::VectorXd &, const Eigen::VectorXd &) { return false; });
    EXPECT_THROW(timer.time(lPath(), {}), util::Exception);
    EXPECT_THROW(timer.setMotionValidity(insideL(0.02), 0.0), util::Exception);
}

TEST(PathTimer, NamesItsModes)
{
    EXPECT_EQ(trajectory::toString(trajectory::TimingMode::CONSTANT_ENERGY), "constant-energy");
    EXPECT_EQ(trajectory::parseTimingMode("time-optimal"), trajectory::TimingMode::TIME_OPTIMAL);
    EXPECT_THROW(trajectory::parseTimingMode("fastest"), util::Exception);
    EXPECT_EQ(trajectory::toString(trajectory::Smoothing::DENSIFIED_SPLINE), "densified spline");
    EXPECT_EQ(trajectory::toString(trajectory::Smoothing::WAYPOINTS), "waypoints");
}

TEST(PathTimer, JointMotionValidityAsksTheSpaceInformation)
{
    const auto planar2 = catalogue::loadRobot("planar2");
    auto si = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<base::RiemannianStateSpace>(planar2));
    // Valid where joint 1 stays below 1 rad.
    si->setStateValidityChecker([](const ompl::base::State *s) { return base::stateVector(s, 2)[0] < 1.0; });
    si->setup();
    const base::JointMotionValidity valid = base::jointMotionValidity(si, *planar2);
    EXPECT_TRUE(valid(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.9, 2.0)));
    EXPECT_FALSE(valid(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.2, 0.0)));  // the end is invalid
    EXPECT_FALSE(valid(Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(0.5, 0.0) + Eigen::Vector2d(0.6, 0.0)));

    // A PathTimer with it keeps the curve where the validator says, or refuses it.
    trajectory::PathTimer timer(planar2, ompl_kef_test::uniformLimits(2, 2.0, 10.0, INF));
    timer.setMotionValidity(valid);
    EXPECT_EQ(timer.time({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.9, 1.0)}, {}).smoothing,
              trajectory::Smoothing::SPLINE);
    EXPECT_THROW(timer.time({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.5, 1.0)}, {}), util::Exception);

    EXPECT_THROW(base::jointMotionValidity(nullptr, *planar2), util::Exception);
    EXPECT_THROW(base::jointMotionValidity(si, nullptr), util::Exception);
}

TEST(PathTimer, ACurveThatOvershootsAJointLimitIsNotTakenForValid)
{
    // Along joint 1's upper limit (pi) and back: every spline through the corners overshoots the limit, and the
    // validity of an OMPL space refuses a state outside its bounds rather than clamp it; so the timer falls back on
    // the waypoints' straight segments and stops at each.
    const auto planar2 = catalogue::loadRobot("planar2");
    auto si = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<base::RiemannianStateSpace>(planar2));
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    const robots::JointPath alongLimit = {Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(M_PI, -1.0),
                                          Eigen::Vector2d(M_PI, 1.0), Eigen::Vector2d(0.0, 2.0)};
    robots::JointLimits limits = ompl_kef_test::uniformLimits(2, 2.0, 10.0, INF);
    limits.lower = planar2->lowerBounds();
    limits.upper = planar2->upperBounds();
    trajectory::PathTimer timer(planar2, limits);
    const trajectory::TimedPath free = timer.time(alongLimit, {});
    EXPECT_GT(free.trajectory.position.row(0).maxCoeff(), M_PI + 1e-3);  // the plain spline leaves the box
    EXPECT_FALSE(free.figures.withinPositionBounds);
    EXPECT_FALSE(free.figures.limitsRespected);
    timer.setMotionValidity(base::jointMotionValidity(si, *planar2));
    trajectory::TimingRequest request;
    request.rateHz = 1000.0;
    const trajectory::TimedPath checked = timer.time(alongLimit, request);
    EXPECT_EQ(checked.smoothing, trajectory::Smoothing::WAYPOINTS);
    EXPECT_LE(checked.trajectory.position.row(0).maxCoeff(), M_PI + 1e-12);
    EXPECT_TRUE(checked.figures.withinPositionBounds);
    EXPECT_TRUE(checked.figures.limitsRespected)
        << checked.figures.peakVelocityRatio << " " << checked.figures.peakAccelerationRatio;
    // It stops at each interior waypoint: the sample nearest to each passes it at (almost) no speed.
    for (int w = 1; w <= 2; ++w)
    {
        double nearest = INF, speed = 0.0;
        for (Eigen::Index k = 0; k < checked.trajectory.samples(); ++k)
        {
            const double d = (checked.trajectory.position.col(k) - alongLimit[w]).norm();
            if (d < nearest)
            {
                nearest = d;
                speed = checked.trajectory.velocity.col(k).norm();
            }
        }
        EXPECT_LT(speed, 0.05) << "waypoint " << w;
    }
    // Constant speed cannot stop at a corner: refused.
    request.mode = trajectory::TimingMode::CONSTANT_ENERGY;
    request.duration = 10.0;
    EXPECT_THROW(timer.time(alongLimit, request), util::Exception);
}
