/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The metric properties of addMetricLengthProperties() under an ompl::tools::Benchmark request with simplification
// off and on (OMPL 1.5.2 simplifies the planner's path in place before the post-run event).

#include <gtest/gtest.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/planners/BenchmarkProperties.h>
#include <ompl_kef/planners/InformedTrees.h>

#include "PlanarProblem.h"
#include "TestTimeScale.h"

namespace
{
    /** Two runs of RRT* on the paper's planar2 query with the metric properties, simplification \p simplify. */
    std::vector<ompl::tools::Benchmark::RunProperties> metricRuns(bool simplify)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        auto ks = kef_test::paperSetup("RRTstar");
        ks->setup();
        ompl::tools::Benchmark b(*ks, "planar2");
        b.addPlanner(ompl_kef::catalogue::allocatePlanner("RRTstar", ks->getSpaceInformation()));
        ompl_kef::planners::addMetricLengthProperties(b, ks->robot());
        ompl::tools::Benchmark::Request req(kef_test::planTime(0.3), 1000.0, 2, 0.05, false, false, simplify);
        b.benchmark(req);
        return b.getRecordedExperimentData().planners.at(0).runs;
    }
}  // namespace

TEST(BenchmarkProperties, WithoutSimplificationTheMetricLengthIsThePlannersPath)
{
    for (const auto &run : metricRuns(false))
    {
        ASSERT_EQ(run.at("solved BOOLEAN"), "1");
        EXPECT_FALSE(ompl_kef::planners::runWasSimplified(run));
        ASSERT_EQ(run.count("metric length REAL"), 1u);
        EXPECT_EQ(run.count("simplified metric length REAL"), 0u);
        // OMPL's own "solution length REAL" of the planner's path sums the state space's distance, the same
        // metric length at 1e-4.
        const double metric = std::stod(run.at("metric length REAL"));
        EXPECT_NEAR(std::stod(run.at("solution length REAL")), metric, 1e-3 * metric);
        EXPECT_LT(metric, kef_test::STRAIGHT_LINE_LENGTH);
        EXPECT_GT(metric, 0.999 * kef_test::GEODESIC_LENGTH);
        EXPECT_GT(std::stod(run.at("joint length REAL")), (kef_test::paperGoal() - kef_test::paperStart()).norm());
    }
}

TEST(BenchmarkProperties, UnderSimplificationTheSimplifiedPathIsLoggedUnderItsOwnName)
{
    for (const auto &run : metricRuns(true))
    {
        ASSERT_EQ(run.at("solved BOOLEAN"), "1");
        EXPECT_TRUE(ompl_kef::planners::runWasSimplified(run));
        // The planner's own path is gone when the post-run event runs: no figure claims to be its.
        EXPECT_EQ(run.count("metric length REAL"), 0u);
        EXPECT_EQ(run.count("joint length REAL"), 0u);
        ASSERT_EQ(run.count("simplified metric length REAL"), 1u);
        ASSERT_EQ(run.count("simplified joint length REAL"), 1u);
        // The figure is the simplified path's: OMPL's "simplified solution length REAL", not its "solution length".
        const double metric = std::stod(run.at("simplified metric length REAL"));
        EXPECT_NEAR(std::stod(run.at("simplified solution length REAL")), metric, 1e-3 * metric);
        EXPECT_GT(metric, 0.999 * kef_test::GEODESIC_LENGTH);
        EXPECT_GE(std::stod(run.at("simplified joint length REAL")),
                  (kef_test::paperGoal() - kef_test::paperStart()).norm() * (1 - 1e-9));
    }
}

TEST(BenchmarkProperties, BitStarsOfTheFactoryLeaveOutTheProgressPropertiesThatRaceWithSolve)
{
    // ompl::tools::Benchmark reads progress properties from its own thread during solve(); OMPL 1.5.2's BIT* has
    // two that read its graph unlocked. The factory's BIT* and ABIT* drop exactly those, and keep the rest.
    auto ks = kef_test::paperSetup("BITstar");
    const auto si = ks->getSpaceInformation();
    const ompl::geometric::BITstar stock(si);
    for (const std::string &name : ompl_kef::planners::unsafeBitStarProgressProperties())
    {
        EXPECT_EQ(stock.getPlannerProgressProperties().count(name), 1u) << name << ": OMPL's BIT* has it";
    }
    for (const std::string planner : {"BITstar", "ABITstar"})
    {
        SCOPED_TRACE(planner);
        const auto p = ompl_kef::catalogue::allocatePlanner(planner, si);
        ASSERT_NE(dynamic_cast<ompl::geometric::BITstar *>(p.get()), nullptr);
        const auto &props = p->getPlannerProgressProperties();
        for (const std::string &name : ompl_kef::planners::unsafeBitStarProgressProperties())
        {
            EXPECT_EQ(props.count(name), 0u) << name;
        }
        EXPECT_EQ(props.count("best cost DOUBLE"), 1u);
        EXPECT_EQ(props.size() + 2u, stock.getPlannerProgressProperties().size());
    }
}
