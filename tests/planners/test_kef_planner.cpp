/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The KEF planner follows the fast-marching field's geodesic flow, or a neural field's gradient flow, from the start
// to the goal.

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/neural/GradientFlowGeodesic.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <limits>

#include "PlanarProblem.h"
#include "TestTimeScale.h"

using namespace ompl_kef;

namespace
{
    struct Problem
    {
        explicit Problem(const std::string &sceneYaml) : robot(catalogue::loadRobot("planar2")), ks(robot)
        {
            ks.setStartAndGoal(Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0));
            ks.setObjectiveName("energy");
            ks.setPlannerName("KEF");
            const auto checker =
                catalogue::makeCollisionChecker("planar2", robot, collision::parseScene(sceneYaml, "kef.yaml", ""));
            ks.setStateValidityChecker(
                std::make_shared<collision::CollisionValidityChecker>(ks.getSpaceInformation(), checker));
            ks.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
            ks.setHeuristic(base::HeuristicMode::ADMISSIBLE);
        }
        robots::RobotModelConstPtr robot;
        catalogue::KefSetup ks;
    };
}  // namespace

TEST(KefPlanner, FollowsTheGeodesicToTheGoal)
{
    Problem p("");
    p.ks.setup();
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // The converged geodesic length of the fast-marching issue: 12.8803.
    EXPECT_NEAR(p.ks.solutionMetricLength(), 12.8803, 0.001 * 12.8803);
    EXPECT_TRUE(p.ks.getSolutionPath().check());
}

TEST(KefPlanner, RefusesAnObjectiveOfAnotherSpaceInformation)
{
    Problem p("");
    p.ks.setup();
    Problem other("");
    other.ks.setup();
    const ompl::base::PlannerPtr planner = p.ks.getPlanner();
    p.ks.getProblemDefinition()->setOptimizationObjective(other.ks.getOptimizationObjective());
    EXPECT_THROW(planner->solve(kef_test::planTime(1.0)), ompl_kef::util::Exception);
}

TEST(KefPlanner, SolvesAgainWithoutClear)
{
    // KEF keeps no tree: a second solve() of the same problem (and one after a new goal) plans from the start
    // again, where handing each start out once left it none (INVALID_START).
    Problem p("");
    p.ks.setup();
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const double first = p.ks.solutionMetricLength();
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(p.ks.solutionMetricLength(), first, 1e-9 * first);
    p.ks.getProblemDefinition()->clearSolutionPaths();
    p.ks.setStartAndGoal(Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(1.0, 1.5));
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const robots::JointPath path = p.ks.solutionJointPath();
    EXPECT_EQ(path.front(), Eigen::VectorXd(Eigen::Vector2d(-0.5, -0.8)));
    EXPECT_LT((path.back() - Eigen::Vector2d(1.0, 1.5)).norm(), 1e-9);
}

TEST(KefPlanner, GoesAroundObstaclesTheValidityCheckerKnows)
{
    // A disc on the obstacle-free geodesic (which passes (-1.0, 1.2) and (-0.99, 1.85)).
    Problem p("cspace_obstacles:\n  - {type: ball, center: [-0.95, 1.6], radius: 0.35}\n");
    p.ks.setup();
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.ks.getSolutionPath().check());
    EXPECT_GT(p.ks.solutionMetricLength(), 12.8803 * 1.001);  // a detour
}

TEST(KefPlanner, BlockedGeodesicIsApproximateOrHandedToTheFallback)
{
    // The planner is given a field that knows no obstacle, while the validity checker has a disc on the way.
    // The obstacle-free geodesic passes (-1.0, 1.2) and (-0.99, 1.85).
    const std::string disc = "cspace_obstacles:\n  - {type: ball, center: [-0.95, 1.6], radius: 0.35}\n";
    const auto robot = catalogue::loadRobot("planar2");
    const field::GridFieldPtr blind =
        field::fastMarch(*robot, planners::jointGrid(*robot, 101), {Eigen::Vector2d(2.5, 2.0)});

    Problem approximate(disc);
    auto kef = std::make_shared<planners::KEF>(approximate.ks.getSpaceInformation());
    kef->setField(blind);
    kef->params().setParam("repair", "0");  // without the repair (below)
    approximate.ks.setPlanner(kef);
    approximate.ks.setup();
    EXPECT_EQ(approximate.ks.solve(kef_test::planTime(1.0)), ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(approximate.ks.getSolutionPath().check());  // the valid prefix

    Problem fallback(disc);
    auto kef2 = std::make_shared<planners::KEF>(fallback.ks.getSpaceInformation());
    kef2->setField(blind);
    kef2->setRepair(false);
    // A KEF built directly knows no planner names until it is given a factory (allocatePlanner("KEF") sets it).
    EXPECT_THROW(kef2->setFallback("RRTstar"), ompl_kef::util::Exception);
    kef2->setPlannerByName(ompl_kef::catalogue::allocatePlanner);
    kef2->params().setParam("fallback", "RRTstar");
    EXPECT_EQ(kef2->getFallback(), "RRTstar");
    fallback.ks.setPlanner(kef2);
    // Any path satisfies the objective: the fallback stops at its first valid path, which is what is checked.
    kef_test::stopWhenCostBelow(fallback.ks, std::numeric_limits<double>::infinity());
    EXPECT_EQ(fallback.ks.solve(kef_test::planTime(1.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(fallback.ks.getSolutionPath().check());
    EXPECT_THROW(kef2->setFallback("KEF"), ompl_kef::util::Exception);
    EXPECT_THROW(kef2->setFallback("NoSuchPlanner"), ompl_kef::util::Exception);

    // With the repair (the default) the blocked stretch is bridged by RRT-Connect: an exact, valid solution from
    // the start to the goal that follows the blind geodesic outside the disc, longer than the free geodesic (a
    // detour around the disc: not a geodesic, MetricPathRefiner's business). The bridge is random and its length
    // has a long tail, so the bound on the detour is asserted on the shortest of three repairs.
    double shortestRepair = std::numeric_limits<double>::infinity();
    for (int run = 0; run < 3; ++run)
    {
        Problem repaired(disc);
        auto kef3 = std::make_shared<planners::KEF>(repaired.ks.getSpaceInformation());
        kef3->setField(blind);
        EXPECT_TRUE(kef3->getRepair());
        EXPECT_THROW(kef3->setRepairTime(0.0), ompl_kef::util::Exception);
        repaired.ks.setPlanner(kef3);
        repaired.ks.setup();
        ASSERT_EQ(repaired.ks.solve(kef_test::planTime(1.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(repaired.ks.getSolutionPath().check());
        const robots::JointPath path = repaired.ks.solutionJointPath();
        EXPECT_EQ(path.front(), Eigen::VectorXd(Eigen::Vector2d(-0.5, -0.8)));
        EXPECT_LT((path.back() - Eigen::Vector2d(2.5, 2.0)).norm(), 1e-9);
        EXPECT_GT(repaired.ks.solutionMetricLength(), 12.8803);
        shortestRepair = std::min(shortestRepair, repaired.ks.solutionMetricLength());
    }
    EXPECT_LT(shortestRepair, 2.5 * 12.8803);
}

namespace
{
    field::PairwiseEnergyFieldConstPtr shippedPlanar2Field()
    {
        return catalogue::loadNeuralModel(std::string(OMPL_KEF_SOURCE_DIR) + "/models/planar2.kefnn", "planar2").field;
    }
}  // namespace

TEST(KefPlanner, FollowsTheNeuralGradientFlowToTheGoal)
{
    Problem p("");
    auto kef = std::make_shared<planners::KEF>(p.ks.getSpaceInformation());
    EXPECT_EQ(kef->getFieldKind(), "fast-marching");
    kef->setPairwiseField(shippedPlanar2Field());
    EXPECT_EQ(kef->getFieldKind(), "pairwise");
    p.ks.setPlanner(kef);
    p.ks.setup();
    ASSERT_EQ(p.ks.solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.ks.getSolutionPath().check());
    // Oracle: the converged fast-marching geodesic length 12.8803; the shipped model's flow is within 1%
    // (the target) and, being a path between the same ends, not shorter than the geodesic.
    EXPECT_LT(p.ks.solutionMetricLength(), 12.8803 * 1.01);
    EXPECT_GT(p.ks.solutionMetricLength(), 12.8803 * 0.999);
    const auto &states = p.ks.getSolutionPath().getStates();
    const auto *last = states.back()->as<ompl::base::RealVectorStateSpace::StateType>();
    EXPECT_NEAR(last->values[0], 2.5, 1e-12);
    EXPECT_NEAR(last->values[1], 2.0, 1e-12);
}

TEST(KefPlanner, BlockedNeuralFlowIsApproximateOrHandedToTheFallback)
{
    // The neural field knows no obstacle; the disc lies on the obstacle-free geodesic.
    const std::string disc = "cspace_obstacles:\n  - {type: ball, center: [-0.95, 1.6], radius: 0.35}\n";
    Problem approximate(disc);
    auto kef = std::make_shared<planners::KEF>(approximate.ks.getSpaceInformation());
    kef->setPairwiseField(shippedPlanar2Field());
    kef->setRepair(false);  // the flows as they are; the repair is tested with the fast-marching field
    approximate.ks.setPlanner(kef);
    approximate.ks.setup();
    EXPECT_EQ(approximate.ks.solve(kef_test::planTime(1.0)), ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(approximate.ks.getSolutionPath().check());

    Problem fallback(disc);
    auto kef2 = std::make_shared<planners::KEF>(fallback.ks.getSpaceInformation());
    kef2->setPairwiseField(shippedPlanar2Field());
    kef2->setRepair(false);
    kef2->setPlannerByName(ompl_kef::catalogue::allocatePlanner);
    kef2->setFallback("RRTstar");
    fallback.ks.setPlanner(kef2);
    // Any path satisfies the objective: the fallback stops at its first valid path, which is what is checked.
    kef_test::stopWhenCostBelow(fallback.ks, std::numeric_limits<double>::infinity());
    EXPECT_EQ(fallback.ks.solve(kef_test::planTime(1.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(fallback.ks.getSolutionPath().check());
}

namespace
{
    /** Joint-space distance from \p q to the polyline \p path. */
    double distanceToPath(const Eigen::VectorXd &q, const robots::JointPath &path)
    {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const Eigen::VectorXd d = path[i] - path[i - 1];
            const double t =
                d.squaredNorm() > 0.0 ? std::clamp((q - path[i - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (path[i - 1] + t * d - q).norm());
        }
        return best;
    }
}  // namespace

TEST(KefPlanner, TwoWayFlowGoesFromTheGoalWhenTheFlowFromTheStartIsBlocked)
{
    // A small ball on the flow from the start, where it is farthest from the flow from the goal (the field is
    // the shipped planar2 model: the two flows are near the geodesic but not the same curve).
    const auto robot = catalogue::loadRobot("planar2");
    auto data = robot->createData();
    const auto neural = shippedPlanar2Field();
    const Eigen::Vector2d start(-0.5, -0.8), goal(2.5, 2.0);
    const field::GeodesicPath forward = neural::gradientFlowGeodesic(*neural, *robot, *data, start, goal);
    field::GeodesicPath backward = neural::gradientFlowGeodesic(*neural, *robot, *data, goal, start);
    ASSERT_TRUE(forward.reached && backward.reached);
    std::size_t farthest = 0;
    double separation = 0.0;
    for (std::size_t i = 1; i + 1 < forward.path.size(); ++i)
    {
        const double d = distanceToPath(forward.path[i], backward.path);
        if (d > separation)
        {
            separation = d;
            farthest = i;
        }
    }
    RecordProperty("flow_separation", std::to_string(separation));
    ASSERT_GT(separation, 1e-3) << "the two flows are the same curve: nothing to choose between";
    const Eigen::Vector2d center = forward.path[farthest];

    for (const bool twoWay : {true, false})
    {
        Problem p("cspace_obstacles:\n  - {type: ball, center: [" + robots::formatDouble(center[0]) + ", " +
                  robots::formatDouble(center[1]) + "], radius: " + robots::formatDouble(0.5 * separation) + "}\n");
        // Interpolated motion checks every 0.1 separation (joint space) at most.
        p.ks.getSpaceInformation()->setStateValidityCheckingResolution(
            0.1 * separation / p.ks.riemannianSpace()->RealVectorStateSpace::getMaximumExtent());
        auto kef = std::make_shared<planners::KEF>(p.ks.getSpaceInformation());
        EXPECT_TRUE(kef->getTwoWayFlow());  // the default
        kef->params().setParam("two_way_flow", twoWay ? "1" : "0");
        EXPECT_EQ(kef->getTwoWayFlow(), twoWay);
        kef->setRepair(false);  // which flow gets through, not how a blocked one is bridged
        kef->setPairwiseField(neural);
        p.ks.setPlanner(kef);
        p.ks.setup();
        const auto status = p.ks.solve(kef_test::planTime(5.0));
        EXPECT_TRUE(p.ks.getSolutionPath().check());
        if (twoWay)
        {
            ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
            std::reverse(backward.path.begin(), backward.path.end());
            EXPECT_NEAR(p.ks.solutionMetricLength(), robots::pathMetricLength(*robot, *data, backward.path), 1e-9);
        }
        else
        {
            EXPECT_EQ(status, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
        }
    }
}

TEST(KefPlanner, PairwiseFieldOfAnotherDimensionIsRejected)
{
    Problem p("");
    auto kef = std::make_shared<planners::KEF>(p.ks.getSpaceInformation());
    neural::NetworkArchitecture arch;
    arch.joints = 3;
    arch.hidden = {4};
    const auto three = std::make_shared<neural::NeuralEnergyField>("three", Eigen::VectorXd::Constant(3, -1.0),
                                                                   Eigen::VectorXd::Constant(3, 1.0),
                                                                   neural::EikonalNetwork(arch), 1.0);
    try
    {
        kef->setPairwiseField(three);
        FAIL() << "expected an exception";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("3 joints; expected 2"), std::string::npos) << e.what();
    }
    EXPECT_EQ(kef->getFieldKind(), "fast-marching");
    kef->setPairwiseField(nullptr);
    EXPECT_EQ(kef->getFieldKind(), "fast-marching");
}
