/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The field heuristic's guide (FieldHeuristic::setGuide()) and the informed sampler's tube around it.

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl_kef/base/KineticEnergyInformedSampler.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "TestRobots.h"

using namespace ompl_kef::base;
namespace ob = ompl::base;

namespace
{
    /** Distance from \p x to the segment [a, b]. */
    double segmentDistance(const Eigen::Vector2d &x, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d d = b - a;
        const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        return (x - (a + t * d)).norm();
    }
}  // namespace

TEST(FieldHeuristicGuide, PointsFollowTheArcLengthAndBadGuidesAreRefused)
{
    auto robot = kef_test::constantRobot();
    auto field = std::make_shared<kef_test::ExactDistanceField>(robot, Eigen::Vector2d(1.0, 2.0));
    FieldHeuristic h(field, 1.0);
    EXPECT_FALSE(h.hasGuide());
    double out[2] = {7.0, 7.0};
    h.guidePoint(0.5, out);  // no guide: nothing written
    EXPECT_EQ(out[0], 7.0);
    // An L of arc length 3: (0,0) -> (1,0) -> (1,2).
    h.setGuide({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 2.0)}, 0.1, 0.5);
    EXPECT_TRUE(h.hasGuide());
    EXPECT_DOUBLE_EQ(h.guideRadius(), 0.1);
    EXPECT_DOUBLE_EQ(h.guideFraction(), 0.5);
    const double expected[][3] = {
        {0.0, 0.0, 0.0}, {0.25, 0.75, 0.0}, {0.5, 1.0, 0.5}, {1.0, 1.0, 2.0}, {2.0, 1.0, 2.0}};
    for (const auto &e : expected)
    {
        h.guidePoint(e[0], out);
        EXPECT_NEAR(out[0], e[1], 1e-15) << e[0];
        EXPECT_NEAR(out[1], e[2], 1e-15) << e[0];
    }
    const Eigen::Vector2d p(0.0, 0.0);
    EXPECT_THROW(h.setGuide({p}, 0.1, 0.5), ompl_kef::util::Exception);
    EXPECT_THROW(h.setGuide({p, Eigen::Vector3d(1.0, 1.0, 1.0)}, 0.1, 0.5), ompl_kef::util::Exception);
    EXPECT_THROW(h.setGuide({p, Eigen::Vector2d(std::nan(""), 0.0)}, 0.1, 0.5), ompl_kef::util::Exception);
    EXPECT_THROW(h.setGuide({p, Eigen::Vector2d(1.0, 0.0)}, -0.1, 0.5), ompl_kef::util::Exception);
    EXPECT_THROW(h.setGuide({p, Eigen::Vector2d(1.0, 0.0)}, 0.1, 1.0), ompl_kef::util::Exception);
    EXPECT_THROW(h.setGuide({p, Eigen::Vector2d(1.0, 0.0)}, 0.1, -0.5), ompl_kef::util::Exception);
}

TEST(FieldHeuristicGuide, TheSamplerDrawsItsShareFromTheTubeAndKeepsTheCostShell)
{
    // Constant metric: the geodesic is the straight segment, the exact field is the cost-to-go.
    auto robot = kef_test::constantRobot();
    const Eigen::Vector2d s(-2.0, -1.0), g(2.0, 1.5);
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<RiemannianStateSpace>(robot));
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(si), b(si), x(si);
    a[0] = s[0];
    a[1] = s[1];
    b[0] = g[0];
    b[1] = g[1];
    pdef->setStartAndGoalStates(a, b);
    auto obj = std::make_shared<KineticEnergyObjective>(si);
    pdef->setOptimizationObjective(obj);
    auto field = std::make_shared<kef_test::ExactDistanceField>(robot, g);
    const double radius = 0.01, fraction = 0.6;
    const ob::Cost c(1.5 * robot->exactDistance(s, g));
    const ob::State *start = pdef->getStartState(0);
    double share[2] = {0.0, 0.0};
    for (int guided = 0; guided < 2; ++guided)
    {
        auto heuristic = std::make_shared<FieldHeuristic>(field, 1.0);
        if (guided == 1)
        {
            heuristic->setGuide({s, 0.5 * (s + g), g}, radius, fraction);
        }
        obj->setFieldHeuristic(heuristic);
        auto sampler = obj->allocInformedStateSampler(pdef, 1000);
        const int n = 4000;
        int near = 0;
        for (int i = 0; i < n; ++i)
        {
            ASSERT_TRUE(sampler->sampleUniform(x.get(), c));
            const Eigen::Vector2d q(x[0], x[1]);
            // The cost shell holds for every sample, guided or not.
            EXPECT_LT(obj->admissibleBound(start, x.get()) + field->value(q), c.value() + 1e-12);
            EXPECT_TRUE(si->satisfiesBounds(x.get()));
            near += segmentDistance(q, s, g) < 5.0 * radius ? 1 : 0;
        }
        share[guided] = static_cast<double>(near) / n;
    }
    // Unguided, the 5-radius band is a thin slice of the informed set; guided, it holds the tube's share too
    // (the Gaussian tube puts > 99.9% of its draws within 5 radii).
    EXPECT_LT(share[0], 0.15);
    EXPECT_GT(share[1], fraction - 0.04 + (1.0 - fraction) * share[0] * 0.5);
}
