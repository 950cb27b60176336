/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The trajectory figures of the benchmark suites: every valid run's path (and its refinement) timed at constant
// kinetic energy over one duration per query, the time-optimal duration of the straight segment start -> goal under
// the robot's shipped limits (1 rad/s on a joint without a velocity limit), sampled 1,000 times over the duration.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/trajectory/ConstantEnergy.h>
#include <ompl_kef/trajectory/SmoothPath.h>
#include <ompl_kef/trajectory/TimeOptimal.h>
#include <ompl_kef/trajectory/Trajectory.h>
#include <ompl_kef/trajectory/TrajectoryFigures.h>

#include <cmath>
#include <string>
#include <vector>

#include "TestTimeScale.h"

using namespace ompl_kef;
using RunProperties = ompl::tools::Benchmark::RunProperties;

namespace
{
    /** The figures every timed path logs (with the prefix "refined " for the refined path). */
    const std::vector<std::string> FIGURES = {"action REAL", "work J REAL", "work no gravity J REAL", "torque rms REAL",
                                              "torque rms no gravity REAL"};

    /** BIT* on the length objective and on the energy objective (admissible heuristic), first query, \p runs
        runs, refined for a short time. */
    catalogue::BenchmarkSuiteOptions bitStarOptions(unsigned int runs)
    {
        catalogue::BenchmarkSuiteOptions o;
        o.planners = {"BITstar"};
        o.objectives = {"length", "energy"};
        o.heuristics = {"admissible"};
        o.maxQueries = 1;
        o.runs = runs;
        o.time = kef_test::planTime(0.05);
        o.refine = kef_test::planTime(0.05);
        o.referenceGrid = 0;
        return o;
    }

    /** Every run of \p result that found a valid exact solution. */
    std::vector<RunProperties> validRuns(const catalogue::BenchmarkSuiteResult &result)
    {
        std::vector<RunProperties> runs;
        for (const auto &planner : result.experiment.planners)
        {
            for (const RunProperties &run : planner.runs)
            {
                if (run.at("valid BOOLEAN") == "1" && run.at("exact solution BOOLEAN") == "1")
                {
                    runs.push_back(run);
                }
            }
        }
        return runs;
    }

    double number(const RunProperties &run, const std::string &key)
    {
        return std::stod(run.at(key));
    }

    /** The time-optimal duration of the straight segment of \p query under \p limits. */
    double straightLineDuration(const robots::RobotModel &robot, const catalogue::BenchmarkQuery &query,
                                const robots::JointLimits &limits)
    {
        const trajectory::SmoothPath line(robots::JointPath{query.start, query.goal});
        return trajectory::timeOptimal(line, robot, limits).duration();
    }

    /** The figures of the straight segment of \p query timed at constant energy over \p duration and sampled 1,000
        times over it, under \p gravity. */
    trajectory::TrajectoryFigures straightLineFigures(const robots::RobotModel &robot,
                                                      const catalogue::BenchmarkQuery &query, double duration,
                                                      const robots::JointLimits &limits,
                                                      const Eigen::Vector3d &gravity = robots::standardGravity())
    {
        const trajectory::SmoothPath line(robots::JointPath{query.start, query.goal});
        const trajectory::SpeedProfile profile = trajectory::constantEnergy(line, robot, duration);
        return trajectory::computeTrajectoryFigures(
            trajectory::sampleTrajectory(line, profile, robot, 1000.0 / duration, gravity), robot, limits);
    }

    /** Every figure of \p prefix in \p run is there, finite and not negative. */
    void expectFigures(const RunProperties &run, const std::string &prefix)
    {
        for (const std::string &key : FIGURES)
        {
            ASSERT_TRUE(run.count(prefix + key)) << prefix + key;
            const double value = number(run, prefix + key);
            EXPECT_TRUE(std::isfinite(value) && value >= 0.0) << prefix + key << " = " << value;
        }
    }

    /** Whether the run's path is the straight segment of the query (its Euclidean length is the straight line's). */
    bool straightPath(const RunProperties &run)
    {
        return std::abs(number(run, "joint length REAL") - number(run, "straight joint length REAL")) <
               1e-9 * number(run, "straight joint length REAL");
    }
}  // namespace

TEST(SuiteTrajectoryFigures, EveryValidRunIsTimedOverItsQuerysDuration)
{
    // planar2 has no velocity, acceleration or effort limit: the duration is the straight line's at 1 rad/s per
    // joint (TOPP-RA, rest to rest), the same for both objectives and every run; no peak torque ratio is logged.
    const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("planar2_free");
    const auto result = catalogue::runBenchmarkSuite(suite, bitStarOptions(2));
    const std::vector<RunProperties> runs = validRuns(result);
    ASSERT_EQ(runs.size(), 4u);
    robots::JointLimits unitSpeed = robots::jointLimits(*suite.robot);
    unitSpeed.velocity.setOnes();
    const double duration = straightLineDuration(*suite.robot, suite.queries[0], unitSpeed);
    for (const RunProperties &run : runs)
    {
        ASSERT_TRUE(run.count("trajectory duration REAL"));
        EXPECT_EQ(number(run, "trajectory duration REAL"), duration);
        expectFigures(run, "");
        EXPECT_EQ(run.count("peak torque ratio REAL"), 0u);
        if (run.count("refined metric length REAL"))
        {
            expectFigures(run, "refined ");
        }
    }
}

TEST(SuiteTrajectoryFigures, TheStraightPathLogsTheFiguresOfItsTrajectory)
{
    // BIT* on the length objective in planar2's free space returns the straight segment (its first edge is
    // optimal): the logged figures are those of that segment timed independently here, and its action is
    // L^2 / (2 T) with L the straight line's metric length (constant kinetic energy).
    const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("planar2_free");
    catalogue::BenchmarkSuiteOptions o = bitStarOptions(1);
    o.objectives = {"length"};
    o.refine = 0.0;
    const auto result = catalogue::runBenchmarkSuite(suite, o);
    const std::vector<RunProperties> runs = validRuns(result);
    ASSERT_EQ(runs.size(), 1u);
    const RunProperties &run = runs[0];
    ASSERT_TRUE(straightPath(run)) << run.at("joint length REAL") << " vs " << run.at("straight joint length REAL");
    const double duration = number(run, "trajectory duration REAL");
    const robots::JointLimits limits = robots::jointLimits(*suite.robot);
    const trajectory::TrajectoryFigures figures = straightLineFigures(*suite.robot, suite.queries[0], duration, limits);
    EXPECT_NEAR(number(run, "work J REAL"), figures.work, 1e-9 * figures.work);
    EXPECT_NEAR(number(run, "torque rms REAL"), figures.torqueRms, 1e-9 * figures.torqueRms);
    EXPECT_NEAR(number(run, "action REAL"), figures.action, 1e-9 * figures.action);
    const double straight = number(run, "straight metric length REAL");
    EXPECT_NEAR(number(run, "action REAL"), straight * straight / (2.0 * duration), 1e-3 * figures.action);
    EXPECT_GT(figures.work, 0.0);  // a straight joint-space line is no geodesic: it takes torque
}

TEST(SuiteTrajectoryFigures, FrankaRunsAreTimedUnderItsShippedLimits)
{
    // The Franka's duration comes from its published velocity, acceleration and torque limits; the torque ratio to
    // the effort limits is logged, and with gravity the arm is held up: the work exceeds the work without it.
    const catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("franka_free");
    catalogue::BenchmarkSuiteOptions o = bitStarOptions(1);
    o.objectives = {"length"};
    o.refine = 0.0;
    const auto result = catalogue::runBenchmarkSuite(suite, o);
    const std::vector<RunProperties> runs = validRuns(result);
    ASSERT_EQ(runs.size(), 1u);
    const RunProperties &run = runs[0];
    const robots::JointLimits limits = catalogue::loadShippedJointLimits(*suite.robot, suite.robotName);
    const double duration = straightLineDuration(*suite.robot, suite.queries[0], limits);
    EXPECT_EQ(number(run, "trajectory duration REAL"), duration);
    expectFigures(run, "");
    ASSERT_TRUE(run.count("peak torque ratio REAL"));
    EXPECT_GT(number(run, "peak torque ratio REAL"), 0.0);
    EXPECT_GT(number(run, "work J REAL"), number(run, "work no gravity J REAL"));
    // As on planar2, BIT*'s first edge, start -> goal, is valid and length-optimal in free space.
    ASSERT_TRUE(straightPath(run)) << run.at("joint length REAL") << " vs " << run.at("straight joint length REAL");
    const auto figures = straightLineFigures(*suite.robot, suite.queries[0], duration, limits);
    EXPECT_NEAR(number(run, "work J REAL"), figures.work, 1e-9 * figures.work);
    EXPECT_NEAR(number(run, "work no gravity J REAL"), figures.workNoGravity, 1e-9 * figures.workNoGravity);
    EXPECT_NEAR(number(run, "peak torque ratio REAL"), figures.peakTorqueRatio, 1e-9);
    const auto noGravity =
        straightLineFigures(*suite.robot, suite.queries[0], duration, limits, Eigen::Vector3d::Zero());
    EXPECT_NEAR(number(run, "torque rms no gravity REAL"), noGravity.torqueRms, 1e-9 * noGravity.torqueRms);
    EXPECT_NEAR(noGravity.work, figures.workNoGravity, 1e-6 * figures.workNoGravity);
}

TEST(SuiteTrajectoryFigures, AQueryWithoutADurationLogsNoneAndSaysSo)
{
    // Start = goal: no straight segment to time, so the query has no duration; its runs log no figure, and the
    // suite says why and carries on.
    catalogue::BenchmarkSuite suite = catalogue::benchmarkSuite("planar2_free");
    suite.queries[0].goal = suite.queries[0].start;
    catalogue::BenchmarkSuiteOptions o = bitStarOptions(1);
    o.objectives = {"length"};
    o.refine = 0.0;
    std::vector<std::string> notes;
    o.progress = [&notes](const std::string &line) { notes.push_back(line); };
    const auto result = catalogue::runBenchmarkSuite(suite, o);
    ASSERT_EQ(result.experiment.planners.size(), 1u);
    for (const RunProperties &run : result.experiment.planners[0].runs)
    {
        EXPECT_EQ(run.count("trajectory duration REAL"), 0u);
        EXPECT_EQ(run.count("work J REAL"), 0u);
    }
    bool said = false;
    for (const std::string &line : notes)
    {
        said = said || line.find("query 0: no trajectory figures") != std::string::npos;
    }
    EXPECT_TRUE(said);
}
