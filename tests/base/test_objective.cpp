/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/MetricBounds.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Eigenvalues>
#include <iostream>
#include <limits>
#include <random>

#include "TestRobots.h"

using namespace ompl_kef::base;
namespace ob = ompl::base;

namespace
{
    ob::SpaceInformationPtr planarSi()
    {
        auto space = std::make_shared<RiemannianStateSpace>(ompl_kef::catalogue::paper2LinkArm());
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    Eigen::VectorXd vec(const ob::State *s, unsigned int n)
    {
        return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
    }
}  // namespace

TEST(MetricBounds, Planar2SmallestEigenvalueMatchesTheClosedForm)
{
    // M(q2 = 0) = [[20, 8], [8, 4]] has the smallest eigenvalue over the box: 12 - sqrt(128).
    const MetricBounds b = computeMetricBounds(*ompl_kef::catalogue::paper2LinkArm());
    EXPECT_NEAR(b.lambdaMinFound, 12.0 - std::sqrt(128.0), 1e-9);
    EXPECT_NEAR(b.lambdaMaxFound, 12.0 + std::sqrt(128.0), 1e-9);
    EXPECT_DOUBLE_EQ(b.lambdaMin, 0.98 * b.lambdaMinFound);
    EXPECT_DOUBLE_EQ(b.lambdaMax, 1.02 * b.lambdaMaxFound);
    MetricBoundsOptions bad;
    bad.margin = 1.5;
    EXPECT_THROW(computeMetricBounds(*ompl_kef::catalogue::paper2LinkArm(), bad), ompl_kef::util::Exception);
}

TEST(MetricBounds, FrankaBoundsContainTheSampledEigenvalues)
{
    // 7 joints take the coarser, cheaper refinement: its bounds must still contain every sampled eigenvalue, and
    // the search must find values at least as extreme as 20,000 random samples (not a vacuous margin).
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    const MetricBounds b = computeMetricBounds(*franka);
    auto data = franka->createData();
    std::mt19937 rng(11);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    Eigen::VectorXd q(7);
    for (int s = 0; s < 20000; ++s)
    {
        for (unsigned int i = 0; i < 7; ++i)
        {
            q[i] = std::uniform_real_distribution<double>(franka->lowerBounds()[i], franka->upperBounds()[i])(rng);
        }
        eig.compute(ompl_kef::robots::computeMassMatrix(*franka, *data, q), Eigen::EigenvaluesOnly);
        lo = std::min(lo, eig.eigenvalues()[0]);
        hi = std::max(hi, eig.eigenvalues()[6]);
    }
    std::cout << "Franka bounds found [" << b.lambdaMinFound << ", " << b.lambdaMaxFound << "], sampled [" << lo << ", "
              << hi << "]\n";
    EXPECT_LE(b.lambdaMinFound, lo);
    EXPECT_GE(b.lambdaMaxFound, hi);
    EXPECT_GT(b.lambdaMinFound, 0.0);
    // Nor too wide: found [0.00439, 4.659] against sampled [0.00440, 4.647]; the margin is the documented 2%.
    EXPECT_GE(b.lambdaMinFound, 0.9 * lo);
    EXPECT_LE(b.lambdaMaxFound, 1.1 * hi);
    EXPECT_DOUBLE_EQ(b.lambdaMin, 0.98 * b.lambdaMinFound);
    EXPECT_DOUBLE_EQ(b.lambdaMax, 1.02 * b.lambdaMaxFound);
}

TEST(KineticEnergyObjective, MotionCostIsTheMetricLengthAndTheHeuristicIsBelowIt)
{
    auto si = planarSi();
    KineticEnergyObjective obj(si);
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    auto data = robot->createData();  // a workspace of this model (not of a temporary one)
    ob::ScopedState<> a(si), b(si);
    auto sampler = si->allocStateSampler();
    for (int i = 0; i < 300; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double tight = ompl_kef::robots::segmentMetricLength(*robot, *data, vec(a.get(), 2), vec(b.get(), 2));
        const double cost = obj.motionCost(a.get(), b.get()).value();
        EXPECT_NEAR(cost, tight, 1e-4 * tight);
        const double h = obj.motionCostHeuristic(a.get(), b.get()).value();
        EXPECT_LE(h, tight);
        EXPECT_NEAR(h, obj.sqrtLambdaMin() * (vec(b.get(), 2) - vec(a.get(), 2)).norm(), 1e-12);
        EXPECT_EQ(obj.stateCost(a.get()).value(), 0.0);
    }
    obj.setHeuristicMode(HeuristicMode::NONE);
    EXPECT_EQ(obj.motionCostHeuristic(a.get(), b.get()).value(), 0.0);
    EXPECT_FALSE(obj.hasCostToGoHeuristic());
    EXPECT_THROW(obj.setHeuristicMode(HeuristicMode::FIELD), ompl_kef::util::Exception);
}

TEST(KineticEnergyObjective, CostToGoIsTheHeuristicToTheGoal)
{
    auto si = planarSi();
    auto obj = std::make_shared<KineticEnergyObjective>(si);
    ob::ScopedState<> g(si), x(si);
    g[0] = 2.5;
    g[1] = 2.0;
    auto goal = std::make_shared<ob::GoalState>(si);
    goal->setState(g);
    auto sampler = si->allocStateSampler();
    ASSERT_TRUE(obj->hasCostToGoHeuristic());
    for (int i = 0; i < 50; ++i)
    {
        sampler->sampleUniform(x.get());
        EXPECT_DOUBLE_EQ(obj->costToGo(x.get(), goal.get()).value(),
                         obj->motionCostHeuristic(x.get(), g.get()).value());
    }
}

TEST(Objectives, NonFiniteStatesCostInfinityAndGoalStatesGiveTheNearestGoal)
{
    // Both objectives: a NaN state costs +infinity in motionCost and motionCostHeuristic (never NaN,
    // which compares false with everything), and the cost-to-go to a set of goal states is the smallest
    // heuristic to one of them (for both objectives, not only for a single GoalState).
    auto si = planarSi();
    const std::vector<ob::OptimizationObjectivePtr> objectives = {std::make_shared<KineticEnergyObjective>(si),
                                                                  std::make_shared<JointPathLengthObjective>(si)};
    ob::ScopedState<> nan(si), x(si), g1(si), g2(si);
    nan[0] = std::numeric_limits<double>::quiet_NaN();
    nan[1] = 0.0;
    x[0] = 0.5;
    x[1] = -0.5;
    g1[0] = 2.5;
    g1[1] = 2.0;
    g2[0] = 0.7;
    g2[1] = -0.2;
    auto goals = std::make_shared<ob::GoalStates>(si);
    goals->addState(g1);
    goals->addState(g2);
    for (const auto &obj : objectives)
    {
        SCOPED_TRACE(obj->getDescription());
        EXPECT_TRUE(std::isinf(obj->motionCost(nan.get(), x.get()).value()));
        EXPECT_TRUE(std::isinf(obj->motionCost(x.get(), nan.get()).value()));
        EXPECT_TRUE(std::isinf(obj->motionCostHeuristic(nan.get(), x.get()).value()));
        ASSERT_TRUE(obj->hasCostToGoHeuristic());
        const double near = obj->motionCostHeuristic(x.get(), g2.get()).value();
        EXPECT_GT(near, 0.0);
        EXPECT_LT(near, obj->motionCostHeuristic(x.get(), g1.get()).value());
        EXPECT_DOUBLE_EQ(obj->costToGo(x.get(), goals.get()).value(), near);
    }
}

TEST(KineticEnergyObjective, FieldHeuristicOnAConstantMetricIsTheExactCostToGo)
{
    auto robot = kef_test::constantRobot();
    auto space = std::make_shared<RiemannianStateSpace>(robot);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    const Eigen::Vector2d goalQ(1.0, -0.5);
    auto field = std::make_shared<kef_test::ExactDistanceField>(robot, goalQ);
    auto obj = std::make_shared<KineticEnergyObjective>(si);
    obj->setFieldHeuristic(std::make_shared<FieldHeuristic>(field, 1.0));
    EXPECT_EQ(obj->heuristicMode(), HeuristicMode::FIELD);
    ob::ScopedState<> g(si), a(si), b(si);
    g[0] = goalQ[0];
    g[1] = goalQ[1];
    auto goal = std::make_shared<ob::GoalState>(si);
    goal->setState(g);
    auto sampler = si->allocStateSampler();
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double exact = robot->exactDistance(vec(a.get(), 2), goalQ);
        // Cost-to-go: the field's value, exact here (and far above the lambda_min bound).
        EXPECT_NEAR(obj->costToGo(a.get(), goal.get()).value(), exact, 1e-12);
        EXPECT_NEAR(obj->motionCostHeuristic(a.get(), g.get()).value(), exact, 1e-12);
        // Between any two states: max(bound, |U(a) - U(b)|) stays a lower bound of the true distance.
        const double h = obj->motionCostHeuristic(a.get(), b.get()).value();
        EXPECT_LE(h, obj->motionCost(a.get(), b.get()).value() + 1e-9);
        EXPECT_GE(h, obj->admissibleBound(a.get(), b.get()));
    }
    // Scale and bad inputs.
    FieldHeuristic half(field, 0.5);
    EXPECT_NEAR(half.estimate(Eigen::Vector2d(0.0, 0.0), goalQ),
                0.5 * robot->exactDistance(Eigen::Vector2d(0, 0), goalQ), 1e-12);
    EXPECT_EQ(half.estimate(Eigen::Vector2d(std::nan(""), 0.0), goalQ), 0.0);
    EXPECT_THROW(FieldHeuristic(field, 1.5), ompl_kef::util::Exception);
    EXPECT_THROW(FieldHeuristic(field, 0.0), ompl_kef::util::Exception);
    EXPECT_THROW(FieldHeuristic{ompl_kef::field::KineticEnergyFieldConstPtr()}, ompl_kef::util::Exception);
    EXPECT_EQ(parseHeuristicMode("field"), HeuristicMode::FIELD);
    EXPECT_THROW(parseHeuristicMode("fast"), ompl_kef::util::Exception);
}

TEST(KineticEnergyObjective, RejectsOtherStateSpacesAndWrongFieldDimensions)
{
    auto plain = std::make_shared<ob::RealVectorStateSpace>(2);
    plain->setBounds(-1, 1);
    auto si = std::make_shared<ob::SpaceInformation>(plain);
    EXPECT_THROW(KineticEnergyObjective{si}, ompl_kef::util::Exception);
    auto robot = kef_test::constantRobot();
    auto field = std::make_shared<kef_test::ExactDistanceField>(robot, Eigen::Vector2d(0, 0));
    auto arm3 = std::make_shared<ompl_kef::robots::PlanarArm>(
        "arm3", std::vector<ompl_kef::robots::PlanarLink>{{1, 1, 1, 0}, {1, 1, 1, 0}, {1, 1, 1, 0}},
        Eigen::VectorXd::Constant(3, -3.0), Eigen::VectorXd::Constant(3, 3.0));
    auto si3 = std::make_shared<ob::SpaceInformation>(std::make_shared<RiemannianStateSpace>(arm3));
    KineticEnergyObjective obj3(si3);
    EXPECT_THROW(obj3.setFieldHeuristic(std::make_shared<FieldHeuristic>(field)), ompl_kef::util::Exception);
}
