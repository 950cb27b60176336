/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/MetricBounds.h>
#include <ompl_kef/base/StockKineticEnergyObjective.h>
#include <ompl_kef/base/StockPathLengthObjective.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <iostream>
#include <limits>
#include <random>

#include "../TestTimeScale.h"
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

namespace
{
    /** A plain RealVectorStateSpace with the joint box of \p space: what a user of stock OMPL plans on. */
    ob::SpaceInformationPtr stockPlainSiLike(const RiemannianStateSpace &space)
    {
        auto plain = std::make_shared<ob::RealVectorStateSpace>(space.getDimension());
        plain->setBounds(space.getBounds());
        auto si = std::make_shared<ob::SpaceInformation>(plain);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    /** A problem on \p si from \p start to \p goal with objective \p objective. */
    ob::ProblemDefinitionPtr stockProblem(const ob::SpaceInformationPtr &si, const ob::ScopedState<> &start,
                                          const ob::ScopedState<> &goal, const ob::OptimizationObjectivePtr &objective)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(objective);
        return pdef;
    }
}  // namespace

TEST(StockPathLengthObjective, IsOmplsPathLengthObjectiveOnAPlainRealVectorSpace)
{
    // The oracle is OMPL's own PathLengthOptimizationObjective on a plain RealVectorStateSpace of the same box:
    // on the RiemannianStateSpace every figure must be the same bits, although the space's distance() is the
    // metric length (so OMPL's objective set on it directly would not be the stock baseline).
    auto si = planarSi();
    const auto &space = *si->getStateSpace()->as<RiemannianStateSpace>();
    auto plainSi = stockPlainSiLike(space);
    auto stock = std::make_shared<StockPathLengthObjective>(si);
    auto omplOwn = std::make_shared<ob::PathLengthOptimizationObjective>(plainSi);
    auto onMetricSpace = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ob::ScopedState<> a(si), b(si), g1(si), g2(si);
    ob::ScopedState<> pg1(plainSi), pg2(plainSi);
    g1[0] = pg1[0] = 2.5;
    g1[1] = pg1[1] = 2.0;
    g2[0] = pg2[0] = -0.7;
    g2[1] = pg2[1] = 0.4;
    auto goal = std::make_shared<ob::GoalState>(si);
    goal->setState(g1);
    goal->setThreshold(0.05);
    auto plainGoal = std::make_shared<ob::GoalState>(plainSi);
    plainGoal->setState(pg1);
    plainGoal->setThreshold(0.05);
    auto goals = std::make_shared<ob::GoalStates>(si);
    goals->addState(g1);
    goals->addState(g2);
    auto plainGoals = std::make_shared<ob::GoalStates>(plainSi);
    plainGoals->addState(pg1);
    plainGoals->addState(pg2);
    auto sampler = si->allocStateSampler();
    int metricDiffers = 0;
    for (int i = 0; i < 200; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        // The states of both spaces are RealVectorStateSpace::StateType: OMPL's objective reads them as its own.
        EXPECT_EQ(stock->motionCost(a.get(), b.get()).value(), omplOwn->motionCost(a.get(), b.get()).value());
        EXPECT_EQ(stock->motionCostHeuristic(a.get(), b.get()).value(),
                  omplOwn->motionCostHeuristic(a.get(), b.get()).value());
        EXPECT_EQ(stock->costToGo(a.get(), goal.get()).value(), omplOwn->costToGo(a.get(), plainGoal.get()).value());
        EXPECT_EQ(stock->costToGo(a.get(), goals.get()).value(), omplOwn->costToGo(a.get(), plainGoals.get()).value());
        EXPECT_EQ(stock->stateCost(a.get()).value(), 0.0);
        metricDiffers += std::abs(onMetricSpace->motionCost(a.get(), b.get()).value() -
                                  stock->motionCost(a.get(), b.get()).value()) > 1e-3;
    }
    EXPECT_GT(metricDiffers, 150);  // on the metric space OMPL's objective measures something else
    EXPECT_EQ(stock->getDescription(), omplOwn->getDescription());
    ob::ScopedState<> nan(si);
    nan[0] = std::numeric_limits<double>::quiet_NaN();
    nan[1] = 0.0;
    EXPECT_TRUE(std::isinf(stock->motionCost(nan.get(), a.get()).value()));

    // OMPL's direct informed sampler, which "length" (JointPathLengthObjective) does not have: that one uses
    // OMPL's default rejection sampler, so it is not the stock baseline.
    auto pdef = stockProblem(si, a, g1, stock);
    EXPECT_NE(std::dynamic_pointer_cast<ob::PathLengthDirectInfSampler>(stock->allocInformedStateSampler(pdef, 100)),
              nullptr);
    auto length = std::make_shared<JointPathLengthObjective>(si);
    EXPECT_EQ(std::dynamic_pointer_cast<ob::PathLengthDirectInfSampler>(
                  length->allocInformedStateSampler(stockProblem(si, a, g1, length), 100)),
              nullptr);

    // A space that is not a RealVectorStateSpace, and one whose joints wrap, are refused.
    auto so2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SO2StateSpace>());
    EXPECT_THROW(StockPathLengthObjective{so2}, ompl_kef::util::Exception);
    auto wrapping = std::make_shared<ob::SpaceInformation>(
        std::make_shared<RiemannianStateSpace>(kef_test::constantRobot(/*continuousFirstJoint=*/true)));
    EXPECT_THROW(StockPathLengthObjective{wrapping}, ompl_kef::util::Exception);
}

TEST(StockKineticEnergyObjective, MidpointRuleAgreesWithTheMetricLengthToItsAccuracy)
{
    // The Franka (the suites' robot): random segments inside the limits, from short hops to moves across the box.
    // The midpoint rule is second order: against the accurate quadrature its error must be small and fall about
    // fourfold when the points double (an error in dq, M or the weights would break either).
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<RiemannianStateSpace>(franka));
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    StockKineticEnergyObjective stock(si);
    StockKineticEnergyObjective fine(si, 2 * StockKineticEnergyObjective::DEFAULT_POINTS);
    EXPECT_EQ(stock.points(), StockKineticEnergyObjective::DEFAULT_POINTS);
    auto data = franka->createData();
    ob::ScopedState<> a(si), b(si);
    std::mt19937 rng(23);
    double worst = 0.0, errors = 0.0, fineErrors = 0.0;
    for (int i = 0; i < 300; ++i)
    {
        const double scale = (i % 3 == 0) ? 1.0 : (i % 3 == 1 ? 0.3 : 0.05);  // long, medium, short segments
        for (unsigned int j = 0; j < 7; ++j)
        {
            std::uniform_real_distribution<double> joint(franka->lowerBounds()[j], franka->upperBounds()[j]);
            a[j] = joint(rng);
            b[j] = a[j] + scale * (joint(rng) - a[j]);
        }
        const double exact = ompl_kef::robots::segmentMetricLength(*franka, *data, vec(a.get(), 7), vec(b.get(), 7));
        const double relative = std::abs(stock.motionCost(a.get(), b.get()).value() - exact) / exact;
        worst = std::max(worst, relative);
        errors += relative;
        fineErrors += std::abs(fine.motionCost(a.get(), b.get()).value() - exact) / exact;
        EXPECT_NEAR(stock.motionCost(a.get(), b.get()).value(), stock.motionCost(b.get(), a.get()).value(),
                    1e-12 * exact);  // the midpoints of a segment are those of its reverse
    }
    std::cout << "stock midpoint rule, " << stock.points() << " points: mean relative error " << errors / 300
              << ", worst " << worst << "; " << fine.points() << " points: mean " << fineErrors / 300 << "\n";
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(errors / 300, 2e-3);
    EXPECT_GT(errors / fineErrors, 3.0);
    EXPECT_LT(errors / fineErrors, 5.0);

    // OMPL's defaults: no heuristic, no cost-to-go, the rejection sampler; non-finite states cost +infinity.
    EXPECT_FALSE(stock.hasCostToGoHeuristic());
    EXPECT_EQ(stock.motionCostHeuristic(a.get(), b.get()).value(), 0.0);
    EXPECT_EQ(stock.stateCost(a.get()).value(), 0.0);
    auto obj = std::make_shared<StockKineticEnergyObjective>(si);
    EXPECT_NE(std::dynamic_pointer_cast<ob::RejectionInfSampler>(
                  obj->allocInformedStateSampler(stockProblem(si, a, b, obj), 100)),
              nullptr);
    ob::ScopedState<> nan(si);
    nan = a;
    nan[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isinf(stock.motionCost(a.get(), nan.get()).value()));
    EXPECT_TRUE(std::isinf(stock.motionCost(nan.get(), a.get()).value()));
}

TEST(StockKineticEnergyObjective, OnAPlainSpaceAndBadInputs)
{
    // On a plain RealVectorStateSpace (a stock user's), with a constant metric: the exact length, any points.
    auto robot = kef_test::constantRobot();
    auto plain = std::make_shared<ob::RealVectorStateSpace>(2);
    plain->setBounds(-M_PI, M_PI);
    auto si = std::make_shared<ob::SpaceInformation>(plain);
    StockKineticEnergyObjective one(si, robot, 1);
    ob::ScopedState<> a(si), b(si);
    a[0] = -1.0;
    a[1] = 0.5;
    b[0] = 2.0;
    b[1] = -1.5;
    EXPECT_NEAR(one.motionCost(a.get(), b.get()).value(), robot->exactDistance(vec(a.get(), 2), vec(b.get(), 2)),
                1e-12);
    EXPECT_THROW(StockKineticEnergyObjective(si, robot, 0), ompl_kef::util::Exception);
    EXPECT_THROW(StockKineticEnergyObjective(si, nullptr), ompl_kef::util::Exception);
    EXPECT_THROW(StockKineticEnergyObjective{si}, ompl_kef::util::Exception);  // no robot: needs a Riemannian space
    auto plain3 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
    EXPECT_THROW(StockKineticEnergyObjective(plain3, robot), ompl_kef::util::Exception);
    auto wrapping = std::make_shared<ob::SpaceInformation>(
        std::make_shared<RiemannianStateSpace>(kef_test::constantRobot(/*continuousFirstJoint=*/true)));
    EXPECT_THROW(StockKineticEnergyObjective{wrapping}, ompl_kef::util::Exception);
}

namespace
{
    /** planar2 from (-2, 0) to (2, 0) around a joint-space disc of radius 0.8 at the origin, which blocks the
        straight line, with the objective \p objective and planner \p planner; solved for \p seconds. */
    std::unique_ptr<ompl_kef::catalogue::KefSetup> stockSolvedAroundDisc(const std::string &objective,
                                                                         const std::string &planner, double seconds)
    {
        auto ks = std::make_unique<ompl_kef::catalogue::KefSetup>(ompl_kef::catalogue::loadRobot("planar2"));
        ks->setStateValidityChecker([](const ob::State *s) { return vec(s, 2).allFinite() && vec(s, 2).norm() > 0.8; });
        ks->setStartAndGoal(Eigen::Vector2d(-2.0, 0.0), Eigen::Vector2d(2.0, 0.0));
        ks->setObjectiveName(objective);
        ks->setHeuristic(HeuristicMode::NONE);
        ks->setPlannerName(planner);
        ks->solve(seconds);
        return ks;
    }
}  // namespace

TEST(StockObjectives, InformedPlannersSolveWithThemThroughKefSetup)
{
    // BIT* and InformedRRT* ask the objective for its informed sampler (OMPL's PathLengthDirectInfSampler for
    // stock-length, which throws on a space it does not support; the rejection sampler for stock-energy) and
    // must find a valid detour whose cost is the objective's: the midpoint-rule metric length for stock-energy
    // (the accurate metric length to the rule's accuracy), the Euclidean joint length for stock-length.
    for (const std::string planner : {"BITstar", "InformedRRTstar"})
    {
        for (const std::string objective : {"stock-energy", "stock-length"})
        {
            SCOPED_TRACE(planner + " " + objective);
            const auto ks = stockSolvedAroundDisc(objective, planner, kef_test::planTime(0.5));
            ASSERT_TRUE(ks->haveExactSolutionPath());
            EXPECT_EQ(ks->heuristicMode(), HeuristicMode::NONE);
            auto &path = ks->getSolutionPath();
            EXPECT_TRUE(path.check());
            const auto joints = ks->solutionJointPath();
            const double cost = path.cost(ks->getOptimizationObjective()).value();
            EXPECT_NEAR(ks->getProblemDefinition()->getSolutionPath()->cost(ks->getOptimizationObjective()).value(),
                        cost, 1e-9 * cost);
            EXPECT_GT(ompl_kef::robots::pathEuclideanLength(joints), 4.0);  // around the disc, not through it
            if (objective == "stock-length")
            {
                EXPECT_NE(std::dynamic_pointer_cast<StockPathLengthObjective>(ks->getOptimizationObjective()), nullptr);
                EXPECT_NEAR(cost, ompl_kef::robots::pathEuclideanLength(joints), 1e-9 * cost);
            }
            else
            {
                EXPECT_NE(std::dynamic_pointer_cast<StockKineticEnergyObjective>(ks->getOptimizationObjective()),
                          nullptr);
                EXPECT_NEAR(cost, ks->solutionMetricLength(), 0.02 * cost);
            }
        }
    }
}

TEST(StockObjectives, CatalogueNamesAndTheHeuristicsThatDoNotApply)
{
    namespace cat = ompl_kef::catalogue;
    const auto names = cat::objectiveNames();
    for (const std::string name : {"stock-energy", "stock-length"})
    {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end());
        EXPECT_TRUE(cat::isStockObjective(name));
        // Configuration names are planner_objective_heuristic, split on '_' by the plotting script.
        EXPECT_EQ(name.find('_'), std::string::npos);
    }
    EXPECT_FALSE(cat::isStockObjective("energy"));
    EXPECT_FALSE(cat::isStockObjective("length"));
    auto si = planarSi();
    EXPECT_NE(std::dynamic_pointer_cast<StockKineticEnergyObjective>(
                  cat::allocateObjective("stock-energy", si, HeuristicMode::ADMISSIBLE)),
              nullptr);
    EXPECT_NE(std::dynamic_pointer_cast<StockPathLengthObjective>(
                  cat::allocateObjective("stock-length", si, HeuristicMode::NONE)),
              nullptr);
    auto robot = kef_test::constantRobot();
    auto field = std::make_shared<FieldHeuristic>(
        std::make_shared<kef_test::ExactDistanceField>(robot, Eigen::Vector2d(0.0, 0.0)));
    EXPECT_THROW(cat::allocateObjective("stock-energy", si, HeuristicMode::FIELD, field), ompl_kef::util::Exception);
    const auto planar2 = cat::loadRobot("planar2");
    EXPECT_THROW(
        cat::allocateObjective("stock-length", si, planar2, defaultJointStateMap(si->getStateSpace(), *planar2)),
        ompl_kef::util::Exception);

    // KefSetup: the field refused on a stock objective, and at setup() when the objective changed after it.
    cat::KefSetup ks(cat::loadRobot("planar2"));
    ks.setObjectiveName("stock-energy");
    EXPECT_THROW(ks.setHeuristic(HeuristicMode::FIELD, field), ompl_kef::util::Exception);
    ks.setObjectiveName("energy");
    ks.setHeuristic(HeuristicMode::FIELD, field);
    EXPECT_EQ(ks.heuristicMode(), HeuristicMode::FIELD);
    ks.setObjectiveName("stock-length");
    EXPECT_EQ(ks.heuristicMode(), HeuristicMode::NONE);
    ks.setStartAndGoal(Eigen::Vector2d(-2.0, 0.0), Eigen::Vector2d(2.0, 0.0));
    EXPECT_THROW(ks.setup(), ompl_kef::util::Exception);
    ks.setHeuristic(HeuristicMode::NONE);
    EXPECT_NO_THROW(ks.setup());
}

TEST(StockObjectives, SuitesGiveEachStockObjectiveOneConfigurationWithoutHeuristic)
{
    namespace cat = ompl_kef::catalogue;
    cat::BenchmarkSuiteOptions o;
    o.planners = {"BITstar", "AITstar"};
    o.objectives = {"energy", "stock-energy", "length", "stock-length"};
    o.heuristics = {"admissible", "field"};
    std::vector<std::string> skipped;
    const auto configs = cat::benchmarkConfigurations(cat::benchmarkSuite("planar2_free"), o, skipped);
    // BIT*: energy x 2 heuristics, length, stock-energy, stock-length; AIT*: the same less energy with the field.
    EXPECT_EQ(configs.size(), 9u);
    for (const std::string planner : {"BITstar", "AITstar"})
    {
        for (const std::string objective : {"stock-energy", "stock-length"})
        {
            const auto n = std::count_if(configs.begin(), configs.end(),
                                         [&](const cat::BenchmarkConfiguration &c)
                                         { return c.planner == planner && c.objective == objective; });
            EXPECT_EQ(n, 1) << planner << " " << objective;
        }
    }
    for (const auto &c : configs)
    {
        EXPECT_EQ(c.heuristic == "none", cat::isStockObjective(c.objective)) << c.name();
    }
    o.objectives = {"stock-time"};
    try
    {
        cat::benchmarkConfigurations(cat::benchmarkSuite("planar2_free"), o, skipped);
        ADD_FAILURE() << "an unknown objective was accepted";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("stock-length"), std::string::npos) << e.what();
    }
}

TEST(JointPathLengthObjective, InformedSamplerReturnsWhenTheStraightLineIsTheSolution)
{
    // The length heuristic is exact, so with the straight line as the solution no state can improve it. AIT* asks
    // for unlimited draws per call and checks its termination condition only between calls: the sampler must give
    // up after MAX_INFORMED_DRAWS, and still find states where the informed set has volume.
    auto si = planarSi();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si), goal(si), sample(si);
    start[0] = -0.5;
    start[1] = -0.8;
    goal[0] = 2.5;
    goal[1] = 2.0;
    pdef->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<JointPathLengthObjective>(si);
    pdef->setOptimizationObjective(objective);
    auto sampler = objective->allocInformedStateSampler(pdef, std::numeric_limits<unsigned int>::max());
    const ob::Cost straight = objective->motionCost(start.get(), goal.get());
    EXPECT_FALSE(sampler->sampleUniform(sample.get(), straight));
    const ob::Cost looser(1.2 * straight.value());
    ASSERT_TRUE(sampler->sampleUniform(sample.get(), looser));
    EXPECT_LT(objective->motionCost(start.get(), sample.get()).value() +
                  objective->motionCost(sample.get(), goal.get()).value(),
              looser.value());
}

TEST(JointPathLengthObjective, AitStarOnTheLengthObjectiveStopsAtItsTimeLimit)
{
    // planar2 in free space: AIT* finds the straight line, which leaves it an informed set of measure zero.
    ompl_kef::catalogue::KefSetup ks(ompl_kef::catalogue::loadRobot("planar2"));
    ks.setStateValidityChecker([](const ob::State *s) { return vec(s, 2).allFinite(); });
    ks.setStartAndGoal(Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0));
    ks.setObjectiveName("length");
    ks.setPlannerName("AITstar");
    ASSERT_TRUE(ks.solve(kef_test::planTime(0.3)));
    EXPECT_TRUE(ks.haveExactSolutionPath());
    EXPECT_NEAR(ompl_kef::robots::pathEuclideanLength(ks.solutionJointPath()),
                (Eigen::Vector2d(2.5, 2.0) - Eigen::Vector2d(-0.5, -0.8)).norm(), 1e-6);
}
