/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl_kef/base/KineticEnergyInformedSampler.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include "TestRobots.h"

using namespace ompl_kef::base;
namespace ob = ompl::base;

namespace
{
    struct Problem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<KineticEnergyObjective> obj;
        Eigen::Vector2d s, g;
    };

    Problem makeProblem(const ompl_kef::robots::RobotModelConstPtr &robot, Eigen::Vector2d s, Eigen::Vector2d g)
    {
        Problem p;
        p.s = s;
        p.g = g;
        p.si = std::make_shared<ob::SpaceInformation>(std::make_shared<RiemannianStateSpace>(robot));
        p.si->setStateValidityChecker([](const ob::State *) { return true; });
        p.si->setup();
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        ob::ScopedState<> a(p.si), b(p.si);
        a[0] = s[0];
        a[1] = s[1];
        b[0] = g[0];
        b[1] = g[1];
        p.pdef->setStartAndGoalStates(a, b);
        p.obj = std::make_shared<KineticEnergyObjective>(p.si);
        p.pdef->setOptimizationObjective(p.obj);
        return p;
    }

    Eigen::Vector2d vec(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1]};
    }
}  // namespace

TEST(KineticEnergyInformedSampler, SamplesLieInTheInformedSetAndInBounds)
{
    Problem p = makeProblem(ompl_kef::catalogue::paper2LinkArm(), {-0.5, -0.8}, {2.5, 2.0});
    auto sampler = p.obj->allocInformedStateSampler(p.pdef, 1000);
    ASSERT_TRUE(sampler->hasInformedMeasure());
    ob::ScopedState<> x(p.si);
    const ob::Cost c(13.5);
    for (int i = 0; i < 2000; ++i)
    {
        ASSERT_TRUE(sampler->sampleUniform(x.get(), c));
        EXPECT_TRUE(p.si->satisfiesBounds(x.get()));
        EXPECT_LT(p.obj->sqrtLambdaMin() * ((vec(x.get()) - p.s).norm() + (vec(x.get()) - p.g).norm()), 13.5);
        EXPECT_LT(sampler->heuristicSolnCost(x.get()).value(), 13.5);
    }
    // The [min, max) shell.
    const ob::Cost lo(6.0);
    for (int i = 0; i < 500; ++i)
    {
        ASSERT_TRUE(sampler->sampleUniform(x.get(), lo, c));
        const double f = sampler->heuristicSolnCost(x.get()).value();
        EXPECT_GE(f, 6.0);
        EXPECT_LT(f, 13.5);
    }
}

TEST(KineticEnergyInformedSampler, DirectSamplingIsUniformInTheHyperspheroid)
{
    // A cost just above the focal bound gives a small ellipse inside the box: its measure is pi a b, the sample
    // mean is its centre and a quarter of the samples fall in the ellipse shrunk by half about the centre.
    Problem p = makeProblem(ompl_kef::catalogue::paper2LinkArm(), {-0.5, -0.8}, {0.5, 0.2});
    auto sampler = p.obj->allocInformedStateSampler(p.pdef, 1000);
    const double focal = (p.g - p.s).norm();
    const double diameter = 1.3 * focal;
    const ob::Cost c(diameter * p.obj->sqrtLambdaMin());
    const double a = 0.5 * diameter, b = 0.5 * std::sqrt(diameter * diameter - focal * focal);
    EXPECT_NEAR(sampler->getInformedMeasure(c), boost::math::constants::pi<double>() * a * b, 1e-9);
    const Eigen::Vector2d centre = 0.5 * (p.s + p.g);
    const Eigen::Vector2d u = (p.g - p.s) / focal;
    const Eigen::Vector2d v(-u[1], u[0]);
    ob::ScopedState<> x(p.si);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int inner = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
    {
        ASSERT_TRUE(sampler->sampleUniform(x.get(), c));
        const Eigen::Vector2d d = vec(x.get()) - centre;
        mean += d / n;
        const double r2 = std::pow(d.dot(u) / a, 2) + std::pow(d.dot(v) / b, 2);
        EXPECT_LE(r2, 1.0 + 1e-9);
        inner += r2 <= 0.25 ? 1 : 0;
    }
    EXPECT_LT(mean.norm(), 0.02 * a);
    EXPECT_NEAR(static_cast<double>(inner) / n, 0.25, 0.015);
}

TEST(KineticEnergyInformedSampler, HeuristicSolutionCostNeverUndercutsBitstarsMinimum)
{
    // The invariant behind the BIT* fix: f(x) = h(start, x) + costToGo(x) >= h(start, goal) (BIT*'s minCost_)
    // for every x, in admissible and in field mode, so BIT*'s [minCost_, c) shell rejects nothing useful.
    auto robot = kef_test::constantRobot();
    Problem p = makeProblem(robot, {-2.0, -1.0}, {2.0, 1.5});
    auto field = std::make_shared<kef_test::ExactDistanceField>(robot, p.g);
    auto sampler = p.obj->allocInformedStateSampler(p.pdef, 1000);
    ob::ScopedState<> x(p.si);
    const ob::State *start = p.pdef->getStartState(0);
    const ob::State *goal = p.pdef->getGoal()->as<ob::GoalState>()->getState();
    auto uniform = p.si->allocStateSampler();
    for (int mode = 0; mode < 2; ++mode)
    {
        if (mode == 1)
        {
            p.obj->setFieldHeuristic(std::make_shared<FieldHeuristic>(field, 1.0));
        }
        const double minCost = p.obj->motionCostHeuristic(start, goal).value();
        for (int i = 0; i < 2000; ++i)
        {
            uniform->sampleUniform(x.get());
            EXPECT_GE(sampler->heuristicSolnCost(x.get()).value(), minCost - 1e-12);
        }
    }
    // With the exact field, informed samples of cost c all have U-based estimates below c.
    const ob::Cost c(1.02 * robot->exactDistance(p.s, p.g));
    for (int i = 0; i < 500; ++i)
    {
        ASSERT_TRUE(sampler->sampleUniform(x.get(), c));
        EXPECT_LT(p.obj->admissibleBound(start, x.get()) + field->value(vec(x.get())), c.value() + 1e-12);
    }
}

TEST(KineticEnergyInformedSampler, NeedsTheKineticEnergyObjective)
{
    Problem p = makeProblem(ompl_kef::catalogue::paper2LinkArm(), {-0.5, -0.8}, {2.5, 2.0});
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    EXPECT_THROW(KineticEnergyInformedSampler(p.pdef, 10), ompl_kef::util::Exception);
}
