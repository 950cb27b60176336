/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The benchmark suites' problems: fixed, collision-free queries; the Franka ones random but reproducible and
// FRANKA_QUERY_MARGIN inside the joint limits; suites that block the free geodesic really do.

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>

using namespace ompl_kef;

TEST(BenchmarkSuites, QueriesAreCollisionFreeAndInsideTheLimits)
{
    for (const std::string &name : catalogue::benchmarkSuiteNames())
    {
        const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite(name);
        EXPECT_EQ(suite.name, name);
        ASSERT_TRUE(suite.robot && suite.collision) << name;
        const bool franka = name.rfind("franka", 0) == 0;
        const bool tabletop = name == "franka_tabletop";  // fixed poses a user would use
        EXPECT_EQ(suite.queries.size(), tabletop ? 6u : franka ? catalogue::FRANKA_QUERY_COUNT : 1u) << name;
        EXPECT_EQ(suite.sceneFile.empty(), name == "planar2_free" || name == "franka_free") << name;
        // An independent check through the OMPL validity checker the planners use (on a plain vector space:
        // a RiemannianStateSpace would compute 7-D metric bounds for nothing).
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(suite.robot->dimension());
        ompl::base::RealVectorBounds bounds(suite.robot->dimension());
        for (unsigned int k = 0; k < suite.robot->dimension(); ++k)
        {
            bounds.setLow(k, suite.robot->lowerBounds()[k]);
            bounds.setHigh(k, suite.robot->upperBounds()[k]);
        }
        space->setBounds(bounds);
        const collision::CollisionValidityChecker checker(std::make_shared<ompl::base::SpaceInformation>(space),
                                                          suite.collision);
        for (const auto &q : suite.queries)
        {
            for (const Eigen::VectorXd *c : {&q.start, &q.goal})
            {
                EXPECT_TRUE(checker.isValid(*c)) << name << ": " << c->transpose();
                if (franka)
                {
                    const Eigen::VectorXd lo =
                        suite.robot->lowerBounds().array() + catalogue::FRANKA_QUERY_MARGIN - 1e-12;
                    const Eigen::VectorXd hi =
                        suite.robot->upperBounds().array() - catalogue::FRANKA_QUERY_MARGIN + 1e-12;
                    EXPECT_TRUE((c->array() >= lo.array()).all() && (c->array() <= hi.array()).all()) << name;
                }
            }
            EXPECT_GT((q.goal - q.start).norm(), 0.1) << name;
        }
    }
}

TEST(BenchmarkSuites, FrankaQueriesAreReproducibleAndDifferPerScene)
{
    const auto a = catalogue::benchmarkSuite("franka_table");
    const auto b = catalogue::benchmarkSuite("franka_table");
    const auto free = catalogue::benchmarkSuite("franka_free");
    ASSERT_EQ(a.queries.size(), b.queries.size());
    for (std::size_t i = 0; i < a.queries.size(); ++i)
    {
        EXPECT_EQ(a.queries[i].start, b.queries[i].start);
        EXPECT_EQ(a.queries[i].goal, b.queries[i].goal);
    }
    // The scene rejects configurations the free suite keeps, so the pairs differ somewhere.
    bool differ = false;
    for (std::size_t i = 0; i < a.queries.size(); ++i)
    {
        differ = differ || a.queries[i].start != free.queries[i].start;
    }
    EXPECT_TRUE(differ);
}

TEST(BenchmarkSuites, ObstacleSuitesLengthenTheGeodesic)
{
    // Obstacle-aware fast marching on each planar2 suite: the scenes cross the free geodesic (12.8803), so its
    // length with the mask must grow, and stay finite (the goal is reachable).
    const auto geodesic = [](const std::string &name)
    {
        const auto suite = catalogue::benchmarkSuite(name);
        catalogue::KefSetup ks(suite.robot);
        ks.setStateValidityChecker(
            std::make_shared<collision::CollisionValidityChecker>(ks.getSpaceInformation(), suite.collision));
        ks.getSpaceInformation()->setup();
        planners::FastMarchingHeuristicOptions o;
        o.scale = 1.0;
        o.seedStart = false;
        const auto &q = suite.queries.front();
        return planners::buildFastMarchingHeuristic(ks.getSpaceInformation(), *suite.robot, q.start, q.goal, o)
            ->estimate(q.start, q.goal);
    };
    const double free = geodesic("planar2_free");
    EXPECT_NEAR(free, 12.8803, 0.02 * 12.8803);
    for (const std::string name : {"planar2_obstacles", "planar2_narrow"})
    {
        const double g = geodesic(name);
        EXPECT_TRUE(std::isfinite(g)) << name;
        EXPECT_GT(g, free * 1.005) << name;
    }
}

TEST(BenchmarkSuites, BadInput)
{
    EXPECT_THROW(catalogue::benchmarkSuite("nope"), ompl_kef::util::Exception);
    const auto suite = catalogue::benchmarkSuite("planar2_free");
    std::vector<std::string> skipped;
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"NoSuchPlanner"};
    EXPECT_THROW(catalogue::benchmarkConfigurations(suite, o, skipped), ompl_kef::util::Exception);
    o = {};
    o.heuristics = {"exact"};
    EXPECT_THROW(catalogue::benchmarkConfigurations(suite, o, skipped), ompl_kef::util::Exception);
    o = {};
    o.time = 0.0;
    EXPECT_THROW(catalogue::runBenchmarkSuite(suite, o), ompl_kef::util::Exception);
    o = {};
    o.runs = 0;
    EXPECT_THROW(catalogue::runBenchmarkSuite(suite, o), ompl_kef::util::Exception);
}

TEST(BenchmarkSuites, ConfigurationsAndSkips)
{
    std::vector<std::string> skipped;
    catalogue::BenchmarkSuiteOptions o;
    const auto planar = catalogue::benchmarkConfigurations(catalogue::benchmarkSuite("planar2_free"), o, skipped);
    // Five OMPL planners x (energy/admissible, energy/field, length/admissible) + KEF on its field, less AIT* with
    // the field (refused: OMPL 1.5.2's AIT* aborts on a heuristic above an edge's cost).
    EXPECT_EQ(planar.size(), 15u);
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_NE(skipped[0].find("AITstar with the field heuristic"), std::string::npos) << skipped[0];
    for (const auto &c : planar)
    {
        EXPECT_FALSE(c.planner == "AITstar" && c.heuristic == "field");
    }
    skipped.clear();
    o.neuralModel = "/nonexistent/model.kefnn";
    const auto franka = catalogue::benchmarkConfigurations(catalogue::benchmarkSuite("franka_free"), o, skipped);
    // Without a neural model: no field heuristic and no KEF in 7-D, each said once.
    EXPECT_EQ(franka.size(), 10u);
    EXPECT_EQ(skipped.size(), 2u);
}

namespace
{
    /** One run of \p planner on the energy objective with the admissible heuristic, first query only. */
    catalogue::BenchmarkSuiteOptions oneRunOptions(const std::string &planner, double time)
    {
        catalogue::BenchmarkSuiteOptions o;
        o.planners = {planner};
        o.objectives = {"energy"};
        o.heuristics = {"admissible"};
        o.maxQueries = 1;
        o.time = time;
        return o;
    }

    /** The properties of the one run of \p options on \p suite (empty, and a test failure, when there is not
        exactly one). */
    ompl::tools::Benchmark::RunProperties oneRun(const std::string &suite,
                                                 const catalogue::BenchmarkSuiteOptions &options)
    {
        const auto result = catalogue::runBenchmarkSuite(catalogue::benchmarkSuite(suite), options);
        if (result.experiment.planners.size() != 1u || result.experiment.planners[0].runs.size() != 1u)
        {
            ADD_FAILURE() << suite << ": expected one planner with one run";
            return {};
        }
        return result.experiment.planners[0].runs[0];
    }
}  // namespace

TEST(BenchmarkSuites, FrankaRunsLogTheDiscreteGeodesicReference)
{
    // Above 3 joints the reference is the locally optimal discrete geodesic from the straight line under the
    // suite's checker: a valid straight line is at least as long, and a 7-D geodesic is far from degenerate.
    const auto run = oneRun("franka_free", oneRunOptions("BITstar", 0.05));
    ASSERT_TRUE(run.count("reference metric length REAL"));
    const double reference = std::stod(run.at("reference metric length REAL"));
    const double straight = std::stod(run.at("straight metric length REAL"));
    std::cout << "franka_free query 0: reference " << reference << ", straight " << straight << "\n";
    EXPECT_LE(reference, straight * (1.0 + 1e-9));
    EXPECT_GT(reference, 0.3 * straight);
    // Not the straight line logged again: this query's geodesic is 2.2696 against 3.0830 (0.736).
    EXPECT_LT(reference, 0.8 * straight);
}

TEST(BenchmarkSuites, APlannerWithoutIntermediateSolutionsIsFirstSolvedWhenItReturns)
{
    // KEF reports no intermediate solution: its first solution is its one solution, logged at the end of its
    // solve() ("time REAL"), not when the run's refinement is over.
    catalogue::BenchmarkSuiteOptions o = oneRunOptions("KEF", 5.0);
    o.referenceGrid = 0;
    o.refine = 0.2;
    const auto run = oneRun("planar2_free", o);
    ASSERT_EQ(run.at("exact solution BOOLEAN"), "1");
    ASSERT_TRUE(run.count("refine time REAL"));
    EXPECT_EQ(std::stod(run.at("first solution time REAL")), std::stod(run.at("time REAL")));
    EXPECT_EQ(run.at("first solution metric length REAL"), run.at("metric length REAL"));
}

TEST(BenchmarkSuites, MergedExperimentNamesEveryProgressPropertyOnceAndIsWritten)
{
    // A planner with progress properties (RRT*) and one without (KEF, whose rows come from its trace): every row of
    // the merged experiment has every progress property of its planner, KEF's last row carries its solution's metric
    // length, and the log writer accepts the experiment.
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"KEF", "RRTstar"};
    o.objectives = {"energy"};
    o.heuristics = {"field"};
    o.maxQueries = 1;
    o.time = 0.2;
    o.referenceGrid = 0;
    const auto result = catalogue::runBenchmarkSuite(catalogue::benchmarkSuite("planar2_free"), o);
    ASSERT_EQ(result.experiment.planners.size(), 2u);
    for (const auto &pe : result.experiment.planners)
    {
        ASSERT_EQ(pe.runs.size(), 1u) << pe.name;
        ASSERT_EQ(pe.runsProgressData.size(), 1u) << pe.name;
        ASSERT_FALSE(pe.runsProgressData[0].empty()) << pe.name;
        EXPECT_NE(
            std::find(pe.progressPropertyNames.begin(), pe.progressPropertyNames.end(), "best metric length REAL"),
            pe.progressPropertyNames.end())
            << pe.name;
        for (const auto &row : pe.runsProgressData[0])
        {
            EXPECT_EQ(row.size(), pe.progressPropertyNames.size()) << pe.name;
            for (const std::string &name : pe.progressPropertyNames)
            {
                EXPECT_EQ(row.count(name), 1u) << pe.name << ": " << name;
            }
        }
        EXPECT_GT(std::stod(pe.runs[0].at("field time REAL")), 0.0) << pe.name;
        EXPECT_EQ(pe.runs[0].at("query INTEGER"), "0") << pe.name;
    }
    const auto &kef = result.experiment.planners[0];
    EXPECT_EQ(kef.name, "geometric_KEF_energy_field");
    ASSERT_EQ(kef.runs[0].at("exact solution BOOLEAN"), "1");
    EXPECT_EQ(kef.runsProgressData[0].back().at("best metric length REAL"), kef.runs[0].at("metric length REAL"));

    const std::string log = testing::TempDir() + "benchmark_suites_merged.log";
    catalogue::writeBenchmarkLog(result, log);
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\n2 planners\n"), std::string::npos);
    EXPECT_NE(text.find("geometric_KEF_energy_field"), std::string::npos);
    EXPECT_THROW(catalogue::writeBenchmarkLog(result, "/nonexistent/folder/x.log"), ompl_kef::util::Exception);
}
