/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <iostream>

#include "TestTimeScale.h"
#include "base/TestRobots.h"
#include "planners/PlanarProblem.h"

using ompl_kef::planners::MetricPathRefiner;
using ompl_kef::planners::MetricPathRefinerReport;
using ompl_kef::robots::JointPath;

namespace
{
    /** The C-space discs of the obstacle issue: centres (1.0, 0.5), (-1.5, 1.5), radii 0.6, 0.5. */
    bool outsideDiscs(const Eigen::VectorXd &q)
    {
        return std::hypot(q[0] - 1.0, q[1] - 0.5) > 0.6 && std::hypot(q[0] + 1.5, q[1] - 1.5) > 0.5;
    }

    std::shared_ptr<ompl_kef::catalogue::KefSetup> discSetup(const std::string &planner)
    {
        auto ks = kef_test::paperSetup(planner);
        ks->setStateValidityChecker(
            [](const ompl::base::State *s)
            {
                const double *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                return outsideDiscs(Eigen::Vector2d(v[0], v[1]));
            });
        ks->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        return ks;
    }

    /** Signed clearance of q from the discs (negative inside). */
    double clearance(const Eigen::VectorXd &q)
    {
        return std::min(std::hypot(q[0] - 1.0, q[1] - 0.5) - 0.6, std::hypot(q[0] + 1.5, q[1] - 1.5) - 0.5);
    }

    /** Every state is valid; between states, a fine independent check of each straight segment: a discrete
        motion validator may graze a disc between its samples by about spacing^2 / (8 r) (a few 1e-4 at this
        resolution, where the refined path touches a disc), never by more than \p graze. */
    void expectValid(const JointPath &path, double graze = 1e-3)
    {
        double worst = 1e9;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            EXPECT_TRUE(outsideDiscs(path[i])) << i;
            if (i > 0)
            {
                for (int k = 0; k <= 1000; ++k)
                {
                    worst = std::min(worst, clearance(path[i - 1] + (k / 1000.0) * (path[i] - path[i - 1])));
                }
            }
        }
        std::cout << "smallest clearance along the path: " << worst << std::endl;
        EXPECT_GT(worst, -graze);
    }
}  // namespace

TEST(MetricPathRefiner, FreeStraightLineReachesGeodesic)
{
    auto ks = kef_test::paperSetup("RRTstar");
    ks->setup();
    MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot());
    JointPath path = {kef_test::paperStart(), kef_test::paperGoal()};
    const MetricPathRefinerReport r = refiner.refine(path);
    std::cout << "straight line " << r.initialMetricLength << " -> " << r.metricLength << " in " << r.time << " s, "
              << r.iterations << " iterations" << std::endl;
    EXPECT_NEAR(r.initialMetricLength, kef_test::STRAIGHT_LINE_LENGTH, 1e-3);
    EXPECT_NEAR(r.metricLength / kef_test::GEODESIC_LENGTH, 1.0, 5e-3);
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.points, path.size());
    EXPECT_TRUE(path.front().isApprox(kef_test::paperStart()));
    EXPECT_TRUE(path.back().isApprox(kef_test::paperGoal()));
    EXPECT_NEAR(r.metricLength, ks->metricLength(path), 1e-9);
}

TEST(MetricPathRefiner, FreeRrtStarPathReachesGeodesic)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto ks = kef_test::paperSetup("RRTstar");
    ASSERT_EQ(ks->solve(kef_test::planTime(0.3)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::geometric::PathGeometric path = ks->getSolutionPath();
    const double before = ks->solutionMetricLength();
    MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot());
    const MetricPathRefinerReport r = refiner.refine(path);
    std::cout << "RRT* " << before << " -> shortcuts " << r.shortcutMetricLength << " -> " << r.metricLength << " in "
              << r.time << " s" << std::endl;
    EXPECT_NEAR(r.initialMetricLength, before, 1e-9 * before);
    EXPECT_LE(r.shortcutMetricLength, r.initialMetricLength);
    EXPECT_NEAR(r.metricLength / kef_test::GEODESIC_LENGTH, 1.0, 5e-3);
    EXPECT_EQ(path.getStateCount(), r.points);
    EXPECT_TRUE(path.check());
}

TEST(MetricPathRefiner, DiscsStayValidAndNotLonger)
{
    auto ks = discSetup("RRTstar");
    ks->setup();
    MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot());
    // Round the first disc on its lower side.
    JointPath path = {kef_test::paperStart(), Eigen::Vector2d(1.0, -0.3), Eigen::Vector2d(2.0, 0.5),
                      kef_test::paperGoal()};
    ASSERT_EQ(refiner.checkPath(path), "");
    const MetricPathRefinerReport r = refiner.refine(path);
    std::cout << "discs: " << r.initialMetricLength << " -> " << r.metricLength << " (" << r.shortcuts << " shortcuts, "
              << r.iterations << " iterations, " << r.time << " s)" << std::endl;
    EXPECT_TRUE(r.valid);
    EXPECT_LE(r.metricLength, r.initialMetricLength);
    EXPECT_LT(r.metricLength, 0.95 * r.initialMetricLength);
    EXPECT_GT(r.metricLength, kef_test::GEODESIC_LENGTH * (1.0 - 1e-3));  // obstacles cannot shorten it
    expectValid(path);
}

TEST(MetricPathRefiner, DiscsPlannerPathStaysValid)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto ks = discSetup("RRTstar");
    ASSERT_EQ(ks->solve(kef_test::planTime(0.3)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::geometric::PathGeometric path = ks->getSolutionPath();
    MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot());
    const MetricPathRefinerReport r = refiner.refine(path);
    std::cout << "discs RRT*: " << r.initialMetricLength << " -> " << r.metricLength << std::endl;
    EXPECT_TRUE(r.valid);
    EXPECT_LE(r.metricLength, r.initialMetricLength);
    EXPECT_TRUE(path.check());
    expectValid(ks->solutionJointPath().empty() ? JointPath{} : [&] {
        JointPath q;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            q.emplace_back(Eigen::Vector2d(v[0], v[1]));
        }
        return q;
    }());
}

TEST(MetricPathRefiner, InvalidInputIsReported)
{
    auto ks = discSetup("RRTstar");
    ks->setup();
    MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot());
    auto message = [&](JointPath path)
    {
        try
        {
            refiner.refine(path);
        }
        catch (const ompl_kef::util::Exception &e)
        {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const std::string through = message({kef_test::paperStart(), kef_test::paperGoal()});
    EXPECT_NE(through.find("motion 0-1"), std::string::npos) << through;
    const std::string inside = message({kef_test::paperStart(), Eigen::Vector2d(1.0, 0.5), kef_test::paperGoal()});
    EXPECT_NE(inside.find("state 1"), std::string::npos) << inside;
    EXPECT_NE(inside.find("collision"), std::string::npos) << inside;
    const std::string outside = message({kef_test::paperStart(), Eigen::Vector2d(9.0, 0.0)});
    EXPECT_NE(outside.find("bounds"), std::string::npos) << outside;
    const std::string nan = message({kef_test::paperStart(), Eigen::Vector2d(NAN, 0.0)});
    EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
    const std::string joints = message({kef_test::paperStart(), Eigen::Vector3d(0.0, 0.0, 0.0)});
    EXPECT_NE(joints.find("3 joints; expected 2"), std::string::npos) << joints;
    const std::string single = message({kef_test::paperStart()});
    EXPECT_NE(single.find("expected at least 2"), std::string::npos) << single;
    EXPECT_THROW(MetricPathRefiner(nullptr, ks->robot()), ompl_kef::util::Exception);
    EXPECT_THROW(MetricPathRefiner(ks->getSpaceInformation(), ompl_kef::catalogue::loadRobot("franka_nohand")),
                 ompl_kef::util::Exception);
    // Two joints but not a real-vector space (the refiner writes RealVectorStateSpace states).
    auto compound = std::make_shared<ompl::base::CompoundStateSpace>();
    compound->addSubspace(std::make_shared<ompl::base::SO2StateSpace>(), 1.0);
    compound->addSubspace(std::make_shared<ompl::base::SO2StateSpace>(), 1.0);
    ASSERT_EQ(compound->getDimension(), 2u);
    EXPECT_THROW(MetricPathRefiner(std::make_shared<ompl::base::SpaceInformation>(compound), ks->robot()),
                 ompl_kef::util::Exception);
}

TEST(MetricPathRefiner, ContinuousJointWrapsTheShortWay)
{
    // Joint 0 is continuous on [-pi, pi): from 3.0 to -3.0 the short way crosses the wrap (0.283 rad).
    auto robot = kef_test::constantRobot(true);
    ompl_kef::catalogue::KefSetup ks(robot);
    ks.setStateValidityChecker([](const ompl::base::State *) { return true; });
    ks.setStartAndGoal(Eigen::Vector2d(3.0, 0.2), Eigen::Vector2d(-3.0, -0.2));
    ks.setup();
    MetricPathRefiner refiner(ks.getSpaceInformation(), robot);
    // A detour in joint 1, stored in wrapped coordinates.
    JointPath path = {Eigen::Vector2d(3.0, 0.2), Eigen::Vector2d(3.1, 0.8), Eigen::Vector2d(-3.1, 0.8),
                      Eigen::Vector2d(-3.0, -0.2)};
    const MetricPathRefinerReport r = refiner.refine(path);
    const double exact = robot->exactDistance(Eigen::Vector2d(3.0, 0.2), Eigen::Vector2d(-3.0, -0.2));
    EXPECT_TRUE(r.valid);
    EXPECT_NEAR(r.metricLength, exact, 1e-6 * exact);
    for (const auto &q : path)
    {
        EXPECT_TRUE(robot->isWithinBounds(q));
        EXPECT_GE(q[0], -M_PI);
        EXPECT_LT(q[0], M_PI);
    }
    EXPECT_TRUE(path.front().isApprox(Eigen::Vector2d(3.0, 0.2)));
    EXPECT_TRUE(path.back().isApprox(Eigen::Vector2d(-3.0, -0.2)));
}
