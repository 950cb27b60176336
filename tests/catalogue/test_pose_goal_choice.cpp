/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// planners::choosePoseGoal(), the goal choice of `kef plan --goal-pose` and of the pose-goal suites, on the shipped
// Franka: the names of its modes, and what each mode chooses among the collision-free IK solutions of a pose.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/planners/GoalChoice.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <limits>
#include <regex>
#include <string>

using namespace ompl_kef;

namespace
{
    /** The Franka's ready configuration. */
    Eigen::VectorXd goalChoiceReady()
    {
        return (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
    }

    /** The tool frame of \p robot at the pose it has at a configuration away from the ready one. */
    base::PoseTarget goalChoiceTarget(const robots::RobotModel &robot)
    {
        const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.661, 0.317, 0, -2.146, 0, 2.463, 0.785).finished();
        base::PoseTarget target;
        target.link = robots::linkIndexOrThrow(robot, "panda_hand_tcp");
        const auto data = robot.createData();
        target.pose = robots::computeLinkPose(robot, *data, target.link, q);
        return target;
    }

    /** Joint-space distance of two Franka configurations (no continuous joint). */
    double goalChoiceDistance(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        return (a - b).norm();
    }
}  // namespace

TEST(PoseGoalChoice, NamesRoundTripAndAnUnknownOneIsNamedWithTheKnownOnes)
{
    ASSERT_EQ(planners::goalChoiceNames(), (std::vector<std::string>{"first", "nearest", "energy"}));
    for (const std::string &name : planners::goalChoiceNames())
    {
        EXPECT_EQ(planners::goalChoiceName(planners::parseGoalChoice(name)), name);
    }
    try
    {
        planners::parseGoalChoice("closest");
        ADD_FAILURE() << "'closest' was accepted";
    }
    catch (const util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("goal choice 'closest': is unknown; expected one of: first, nearest, "
                                             "energy"),
                  std::string::npos)
            << e.what();
    }
}

TEST(PoseGoalChoice, EachModeReachesThePoseAndNearestIsNoFartherThanFirst)
{
    const robots::RobotModelConstPtr robot = catalogue::loadRobot("franka");
    const base::PoseTarget target = goalChoiceTarget(*robot);
    const Eigen::VectorXd start = goalChoiceReady();
    const auto data = robot->createData();
    planners::PoseGoalChoiceOptions options;
    options.seed = 5;
    options.candidates = 4;
    std::vector<planners::PoseGoalChoice> chosen;
    for (const std::string &name : planners::goalChoiceNames())
    {
        options.mode = planners::parseGoalChoice(name);
        chosen.push_back(planners::choosePoseGoal(robot, target, {}, start, nullptr, options));
        const planners::PoseGoalChoice &c = chosen.back();
        ASSERT_EQ(c.configuration.size(), 7) << name;
        // The error reported is the configuration's, and it is within the target's tolerances.
        const robots::PoseError error = base::poseTargetError(*robot, *data, target, c.configuration);
        EXPECT_NEAR(c.error.position, error.position, 1e-12) << name;
        EXPECT_NEAR(c.error.orientation, error.orientation, 1e-12) << name;
        EXPECT_TRUE(base::withinPoseTolerances(error, target)) << name;
        EXPECT_GE(c.time, 0.0) << name;
    }
    EXPECT_EQ(chosen[0].candidates, 1u);  // first gathers one solution
    EXPECT_EQ(chosen[1].candidates, 4u);
    EXPECT_EQ(chosen[2].candidates, 4u);
    // The same seed: nearest's candidates start with first's solution.
    EXPECT_LE(goalChoiceDistance(start, chosen[1].configuration),
              goalChoiceDistance(start, chosen[0].configuration) + 1e-12);
    // Only energy computes geodesics: one per candidate, the chosen one's finite and positive.
    EXPECT_EQ(chosen[0].geodesicLength, 0.0);
    EXPECT_TRUE(chosen[1].candidateGeodesicLengths.empty());
    EXPECT_EQ(chosen[2].candidateGeodesicLengths.size(), 4u);
    EXPECT_GT(chosen[2].geodesicLength, 0.0);
    EXPECT_TRUE(std::isfinite(chosen[2].geodesicLength));
    // Determinism: the seed repeats the choice.
    options.mode = planners::GoalChoiceMode::NEAREST;
    EXPECT_EQ(planners::choosePoseGoal(robot, target, {}, start, nullptr, options).configuration,
              chosen[1].configuration);
}

TEST(PoseGoalChoice, AnUnreachablePoseNamesTheLabelAndTheBestError)
{
    const robots::RobotModelConstPtr robot = catalogue::loadRobot("franka");
    base::PoseTarget target = goalChoiceTarget(*robot);
    target.pose.position = Eigen::Vector3d(3.0, 0.0, 0.5);  // beyond the arm's reach
    planners::PoseGoalChoiceOptions options;
    options.label = "test pose";
    options.minSolves = 2;
    options.solvesPerCandidate = 1;
    options.candidates = 1000;  // gathered within 1000 solves, but refused after the first 2 give none
    try
    {
        planners::choosePoseGoal(robot, target, {}, goalChoiceReady(), nullptr, options);
        ADD_FAILURE() << "an unreachable pose was accepted";
    }
    catch (const util::Exception &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("test pose"), std::string::npos) << what;
        EXPECT_NE(what.find("not reached within the tolerances in 2 solves"), std::string::npos) << what;
        EXPECT_NE(what.find("best position error"), std::string::npos) << what;
        // The closest solve's error: the target is 3 m out, the arm reaches about 1.2 m from its base.
        std::smatch m;
        ASSERT_TRUE(std::regex_search(what, m, std::regex("best position error ([0-9.e+-]+) m"))) << what;
        EXPECT_GT(std::stod(m[1]), 1.5) << what;
        EXPECT_LT(std::stod(m[1]), 3.1) << what;
    }
    // A validity that refuses every solution says so.
    target = goalChoiceTarget(*robot);
    try
    {
        planners::choosePoseGoal(
            robot, target, [](const Eigen::VectorXd &) { return false; }, goalChoiceReady(), nullptr, options);
        ADD_FAILURE() << "a pose without a valid solution was accepted";
    }
    catch (const util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("solutions found are in collision or outside the bounds"),
                  std::string::npos)
            << e.what();
    }
}
