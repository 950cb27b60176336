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
#include <ompl_kef/planners/GoalChoice.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>

#include "TestTimeScale.h"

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
        const bool pick = name == "franka_pick";          // pose goals (PickQueriesHaveReachablePoseGoals)
        EXPECT_EQ(suite.queries.size(), tabletop ? 6u
                                        : pick   ? 10u
                                        : franka ? catalogue::FRANKA_QUERY_COUNT
                                                 : 1u)
            << name;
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
            EXPECT_EQ(q.poseGoal.has_value(), pick) << name;
            EXPECT_EQ(q.goal.size(), pick ? 0 : q.start.size()) << name;
            for (const Eigen::VectorXd *c : {&q.start, &q.goal})
            {
                if (c->size() == 0)
                {
                    continue;  // a pose goal
                }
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
            if (!pick)
            {
                EXPECT_GT((q.goal - q.start).norm(), 0.1) << name;
            }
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

TEST(BenchmarkSuites, PickQueriesHaveReachablePoseGoals)
{
    // Every franka_pick query starts collision-free and its hand pose has a collision-free IK solution in the scene,
    // over the table (hand down, above its top) or inside the shelf's lower compartment.
    const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("franka_pick");
    EXPECT_TRUE(catalogue::hasPoseGoals(suite));
    EXPECT_FALSE(catalogue::hasPoseGoals(catalogue::benchmarkSuite("franka_tabletop")));
    auto collisionData = suite.collision->createData();
    const auto validity = [&](const Eigen::VectorXd &q)
    {
        return (q.array() >= suite.robot->lowerBounds().array()).all() &&
               (q.array() <= suite.robot->upperBounds().array()).all() &&
               !suite.collision->isColliding(*collisionData, q);
    };
    auto data = suite.robot->createData();
    for (std::size_t i = 0; i < suite.queries.size(); ++i)
    {
        const catalogue::BenchmarkQuery &q = suite.queries[i];
        ASSERT_TRUE(q.poseGoal.has_value()) << i;
        EXPECT_TRUE(validity(q.start)) << i;
        base::PoseTarget target;
        target.link = robots::linkIndexOrThrow(*suite.robot, q.poseGoal->link);
        target.pose = q.poseGoal->pose;
        target.ik.positionTolerance = q.poseGoal->positionTolerance;
        target.ik.orientationTolerance = q.poseGoal->orientationTolerance;
        base::PoseIkSampler sampler(suite.robot, target, validity, 1 + i);
        Eigen::VectorXd goal;
        ASSERT_TRUE(sampler.sample(goal, 20)) << "query " << i << ": pose unreachable";
        EXPECT_TRUE(base::withinPoseTolerances(base::poseTargetError(*suite.robot, *data, target, goal), target)) << i;
        const Eigen::Vector3d p = q.poseGoal->pose.position;
        const bool inShelf =
            p.x() > 0.61 && p.x() < 0.92 && p.y() > -0.3 && p.y() < 0.3 && p.z() > 0.31 && p.z() < 0.67;
        const bool overTable = p.z() > 0.05 && p.z() < 0.31 && !inShelf;
        EXPECT_TRUE(inShelf || overTable) << i << ": " << p.transpose();
        // The start is not already at the pose.
        EXPECT_GT(base::poseTargetError(*suite.robot, *data, target, q.start).position, 0.05) << i;
    }
}

TEST(BenchmarkSuites, PickConfigurationsAreEveryPlannerPerGoalChoice)
{
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"RRTstar", "KEF"};
    o.objectives = {"energy"};
    o.heuristics = {"field"};
    std::vector<std::string> skipped;
    const auto pick = catalogue::suiteRunConfigurations(catalogue::benchmarkSuite("franka_pick"), o, skipped);
    std::vector<std::string> names;
    for (const auto &c : pick)
    {
        names.push_back(c.name());
    }
    const std::vector<std::string> expected{"RRTstar_energy_field_first",   "KEF_energy_field_first",
                                            "RRTstar_energy_field_nearest", "KEF_energy_field_nearest",
                                            "RRTstar_energy_field_energy",  "KEF_energy_field_energy"};
    EXPECT_EQ(names, expected);
    // A suite with goal configurations keeps its names, whatever the goal choices.
    o.goalChoices = {"first"};
    const auto table = catalogue::suiteRunConfigurations(catalogue::benchmarkSuite("franka_tabletop"), o, skipped);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(table[0].name(), "RRTstar_energy_field");
    EXPECT_EQ(table[1].name(), "KEF_energy_field");
}

TEST(BenchmarkSuites, AnUnknownGoalChoiceIsNamedWithTheKnownOnes)
{
    const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("franka_pick");
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"RRTstar"};
    o.objectives = {"length"};
    o.goalChoices = {"first", "closest"};
    std::vector<std::string> skipped;
    try
    {
        catalogue::runBenchmarkSuite(suite, o);
        ADD_FAILURE() << "an unknown goal choice was accepted";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("goal choice 'closest'"), std::string::npos) << what;
        EXPECT_NE(what.find("first, nearest, energy"), std::string::npos) << what;
    }
    o.goalChoices = {"nearest", "nearest"};
    EXPECT_THROW(catalogue::suiteRunConfigurations(suite, o, skipped), ompl_kef::util::Exception);
    o.goalChoices = {};
    EXPECT_THROW(catalogue::suiteRunConfigurations(suite, o, skipped), ompl_kef::util::Exception);
}

TEST(BenchmarkSuites, APickRunPlansToAChosenGoalWithinThePoseTolerances)
{
    // One query (into the shelf), BIT* on the length objective, goals first and nearest: each run logs its goal choice
    // and a final pose within kef plan's tolerances (1e-4 m, 1e-3 rad), and nearest (among candidates that start with
    // first's solution, the same seed) is never farther from the start in joint space.
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"BITstar"};
    o.objectives = {"length"};
    o.goalChoices = {"first", "nearest"};
    o.maxQueries = 1;
    o.time = kef_test::planTime(1.5);  // BIT* needs the margin into the shelf under the sanitizers' slowdown
    o.referenceGrid = 0;
    o.seed = 7;
    const auto result = catalogue::runBenchmarkSuite(catalogue::benchmarkSuite("franka_pick"), o);
    ASSERT_EQ(result.experiment.planners.size(), 2u);
    EXPECT_EQ(result.experiment.planners[0].name, "geometric_BITstar_length_admissible_first");
    EXPECT_EQ(result.experiment.planners[1].name, "geometric_BITstar_length_admissible_nearest");
    std::vector<double> straight;
    for (std::size_t k = 0; k < 2; ++k)
    {
        const auto &pe = result.experiment.planners[k];
        ASSERT_EQ(pe.runs.size(), 1u) << pe.name;
        const auto &run = pe.runs[0];
        EXPECT_EQ(run.at("goal choice INTEGER"), std::to_string(k)) << pe.name;
        EXPECT_EQ(run.at("goal candidates INTEGER"), k == 0 ? "1" : "8") << pe.name;
        EXPECT_GT(std::stod(run.at("goal choice time REAL")), 0.0) << pe.name;
        ASSERT_EQ(run.at("exact solution BOOLEAN"), "1") << pe.name;
        EXPECT_EQ(run.at("valid BOOLEAN"), "1") << pe.name;
        EXPECT_EQ(run.at("pose reached BOOLEAN"), "1") << pe.name;
        EXPECT_LE(std::stod(run.at("goal pose position error REAL")), 1e-4) << pe.name;
        EXPECT_LE(std::stod(run.at("goal pose orientation error REAL")), 1e-3) << pe.name;
        straight.push_back(std::stod(run.at("straight joint length REAL")));
    }
    EXPECT_LE(straight[1], straight[0] * (1.0 + 1e-12));
}

TEST(BenchmarkSuites, CandidateCountsAndMixedGoalsAreRefusedByName)
{
    // The library's own checks (kef bench checks its options before): a count of 0 and a suite that mixes pose
    // goals with goal configurations are refused with a message naming them.
    const auto expectMessage =
        [](const catalogue::BenchmarkSuite &suite, const catalogue::BenchmarkSuiteOptions &o, const std::string &needle)
    {
        std::vector<std::string> skipped;
        try
        {
            catalogue::suiteRunConfigurations(suite, o, skipped);
            ADD_FAILURE() << "expected an exception naming " << needle;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    catalogue::BenchmarkSuiteOptions o;
    o.planners = {"BITstar"};
    o.objectives = {"energy"};
    o.heuristics = {"admissible"};
    o.refineCandidates = 0;
    expectMessage(catalogue::benchmarkSuite("planar2_free"), o, "refine candidates");
    o.refineCandidates = 1;
    catalogue::BenchmarkSuite pick = catalogue::benchmarkSuite("franka_pick");
    o.goalCandidates = 0;
    expectMessage(pick, o, "goal candidates");
    o.goalCandidates = 8;
    catalogue::BenchmarkQuery plain;
    plain.start = pick.queries.front().start;
    plain.goal = pick.queries.front().start;
    pick.queries.push_back(plain);
    expectMessage(pick, o, "mixes pose goals and goal configurations");
}
