/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/robots/PathCsv.h>

#include <cmath>
#include <limits>
#include <regex>
#include <sstream>

#include "../TestTimeScale.h"
#include "KefRunner.h"

namespace
{
    namespace rb = ompl_kef::robots;
    using kef_test::expectUsageError;
    using kef_test::jsonNumber;
    using kef_test::KefRun;
    using kef_test::kefRun;

    const std::string START = "0,-0.785,0,-2.356,0,1.571,0.785";
    /** The hand 0.5 m above the floor, pointing down. */
    const std::string POSE = "0.4,0.1,0.5,0,1,0,0";

    std::vector<std::string> poseArgs(std::vector<std::string> extra)
    {
        std::vector<std::string> a = {
            "plan", "--robot", "franka", "--start", START, "--time", kef_test::planTimeArgument(0.3)};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }

    using kef_test::jsonVector;

    /** The shipped table scene of the franka_table suite. */
    const std::string TABLE = std::string(OMPL_KEF_SOURCE_DIR) + "/benchmarks/scenes/franka_table.yaml";

    const rb::RobotModelConstPtr &franka()
    {
        static const rb::RobotModelConstPtr robot = ompl_kef::catalogue::loadRobot("franka");
        return robot;
    }

    rb::LinkPose toolPoseAt(const Eigen::VectorXd &q)
    {
        auto data = franka()->createData();
        return rb::computeLinkPose(*franka(), *data, "panda_hand_tcp", q);
    }

    Eigen::VectorXd startVector()
    {
        return (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
    }

    /** The pose error of \p goal to POSE, expected within the default tolerances (1e-4 m, 1e-3 rad); NaN errors
        for a goal that is not a Franka configuration. */
    rb::PoseError expectGoalAtThePose(const Eigen::VectorXd &goal)
    {
        EXPECT_EQ(goal.size(), 7);
        if (goal.size() != 7)
        {
            return {std::nan(""), std::nan("")};
        }
        const rb::PoseError e = rb::computePoseError(
            toolPoseAt(goal), rb::makeLinkPose(Eigen::Vector3d(0.4, 0.1, 0.5), Eigen::Quaterniond(0, 1, 0, 0)));
        EXPECT_LE(e.position, 1e-4);
        EXPECT_LE(e.orientation, 1e-3);
        return e;
    }

    /** A solved, valid plan of \p r to POSE with goal choice \p choice among 1 to \p maxCandidates candidates:
        its goal configuration reaches the pose within the default tolerances, the reported errors are its own, and
        the path in \p file runs from START to it. */
    void expectPlanToThePose(const KefRun &r, const std::string &file, const std::string &choice, double maxCandidates)
    {
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("\"solved\": true"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("\"goal_choice\": \"" + choice + "\""), std::string::npos) << r.out;
        const double candidates = jsonNumber(r.out, "goal_candidates");
        EXPECT_GE(candidates, 1.0);
        EXPECT_LE(candidates, maxCandidates);
        const Eigen::VectorXd goal = jsonVector(r.out, "goal_configuration");
        const rb::PoseError e = expectGoalAtThePose(goal);
        EXPECT_NEAR(jsonNumber(r.out, "position"), e.position, 1e-12);
        EXPECT_NEAR(jsonNumber(r.out, "orientation"), e.orientation, 1e-12);
        const auto path = rb::readPathCsv(file, 7);
        ASSERT_GE(path.points.size(), 2u);
        EXPECT_LE((path.points.front() - startVector()).norm(), 1e-12);
        EXPECT_LE((path.points.back() - goal).norm(), 1e-12);
    }
}  // namespace

TEST(KefPlanGoalPose, PlansToTheNearestCollisionFreeSolutionOfThePose)
{
    const std::string file = testing::TempDir() + "kef_plan_goal_pose.csv";
    const KefRun r = kefRun(poseArgs({"--goal-pose", POSE, "--scene", TABLE, "--out", file, "--json"}));
    expectPlanToThePose(r, file, "nearest", 8.0);
}

TEST(KefPlanGoalPose, RegionPlansToThePoseItselfAndReportsTheReachedConfiguration)
{
    // The planner's goal is the pose's region of IK samples (base::PoseGoal); the goal configuration reported is
    // where the path ends, within the tolerances, and the candidates are the samples drawn.
    const std::string file = testing::TempDir() + "kef_plan_goal_region.csv";
    // Free space, so that the straight edge to a first sample is valid: BIT* takes the samples in at the start of a
    // batch, and instrumented 7-D batches are slow.
    const KefRun r =
        kefRun({"plan", "--robot", "franka", "--start", START, "--time", kef_test::planTimeArgument(1.0), "--goal-pose",
                POSE, "--goal-choice", "region", "--goal-candidates", "4", "--seed", "2", "--out", file, "--json"});
    EXPECT_NE(r.out.find("\"exact\": true"), std::string::npos) << r.out;
    expectPlanToThePose(r, file, "region", 4.0);
    // What plans to one goal configuration is refused with it.
    expectUsageError(poseArgs({"--goal-pose", POSE, "--goal-choice", "region", "--planner", "KEF"}),
                     "--goal-choice region: --planner KEF follows a field to one goal configuration");
    expectUsageError(
        poseArgs({"--goal-pose", POSE, "--goal-choice", "region", "--heuristic", "neural", "--model", "franka"}),
        "--goal-choice region: --heuristic neural is a field of the distance to one goal configuration");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--goal-choice", "region", "--refine", "--refine-candidates", "2"}),
                     "--refine-candidates: its candidates include the straight line to one goal configuration");
    // A pose out of reach has no sample to plan to: refused once --time has passed.
    expectUsageError(poseArgs({"--goal-pose", "3,0,0.4,0,1,0,0", "--goal-choice", "region"}),
                     "--goal-pose: no collision-free inverse-kinematics solution");
}

TEST(KefPlanGoalPose, NearestIsNoFartherThanTheFirstSolutionOfTheSameSeed)
{
    // With one seed both choices see the same solutions in the same order; first takes the first of them.
    const KefRun first = kefRun(poseArgs({"--goal-pose", POSE, "--goal-choice", "first", "--seed", "3", "--json"}));
    const KefRun nearest = kefRun(poseArgs({"--goal-pose", POSE, "--goal-choice", "nearest", "--seed", "3", "--json"}));
    ASSERT_EQ(first.status, 0) << first.err;
    ASSERT_EQ(nearest.status, 0) << nearest.err;
    EXPECT_EQ(jsonNumber(first.out, "goal_candidates"), 1.0);
    EXPECT_NE(first.out.find("\"goal_choice\": \"first\""), std::string::npos) << first.out;
    const Eigen::VectorXd s = startVector();
    EXPECT_LE((jsonVector(nearest.out, "goal_configuration") - s).norm(),
              (jsonVector(first.out, "goal_configuration") - s).norm());
}

TEST(KefPlanGoalPose, EnergyChoosesTheLeastGeodesicOfItsFlowedCandidates)
{
    // Three candidates keep the flows and discrete geodesics short.
    const KefRun r =
        kefRun(poseArgs({"--goal-pose", POSE, "--goal-choice", "energy", "--goal-candidates", "3", "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"goal_choice\": \"energy\""), std::string::npos) << r.out;
    const Eigen::VectorXd goal = jsonVector(r.out, "goal_configuration");
    expectGoalAtThePose(goal);
    const double geodesic = jsonNumber(r.out, "goal_geodesic_length");
    const Eigen::VectorXd lengths = jsonVector(r.out, "goal_candidate_geodesic_lengths");
    EXPECT_EQ(static_cast<double>(lengths.size()), jsonNumber(r.out, "goal_candidates"));
    ASSERT_TRUE(std::isfinite(geodesic));
    EXPECT_GT(geodesic, 0.0);
    for (Eigen::Index k = 0; k < lengths.size(); ++k)
    {
        EXPECT_LE(geodesic, lengths[k] * (1.0 + 1e-12)) << k;
    }
}

TEST(KefPlanGoalPose, ThreeNumbersAskForThePositionOnly)
{
    const KefRun r = kefRun(poseArgs({"--goal-pose", "0.3,-0.2,0.6", "--position-tolerance", "0.001", "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const Eigen::VectorXd goal = jsonVector(r.out, "goal_configuration");
    ASSERT_EQ(goal.size(), 7);
    const double error = (toolPoseAt(goal).position - Eigen::Vector3d(0.3, -0.2, 0.6)).norm();
    EXPECT_LE(error, 1e-3);
    EXPECT_NEAR(jsonNumber(r.out, "position"), error, 1e-12);
    EXPECT_EQ(jsonNumber(r.out, "orientation"), 0.0);
}

TEST(KefPlanGoalPose, TheTableNamesTheChoiceAndTheLink)
{
    const KefRun r = kefRun(poseArgs({"--goal-pose", POSE, "--goal-choice", "first"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("first (link panda_hand_tcp)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("goal pose error"), std::string::npos) << r.out;
}

TEST(KefPlanGoalPose, AnUnreachablePoseIsRefusedWithItsBestError)
{
    expectUsageError(poseArgs({"--goal-pose", "3,0,0.5,0,1,0,0"}), "--goal-pose: not reached within the tolerances");
    expectUsageError(poseArgs({"--goal-pose", "3,0,0.5,0,1,0,0"}), "best position error");
    // Reachable, but only through the table: every solution is in collision.
    expectUsageError(poseArgs({"--goal-pose", "0.5,0,0.05", "--scene", TABLE}), "in collision");
}

TEST(KefPlanGoalPose, BadGoalOptionsAreRefusedNamingTheOption)
{
    expectUsageError(poseArgs({}), "--goal or --goal-pose: expected one of them");
    expectUsageError(poseArgs({"--goal", START, "--goal-pose", POSE}), "expected one of them, not both");
    expectUsageError(poseArgs({"--goal-pose", "0.4,0.1,0.5,1"}), "expected 3 numbers x,y,z or 7");
    expectUsageError(poseArgs({"--goal-pose", "0.4,0.1,0.5,0,0,0,0"}), "--goal-pose");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--goal-link", "panda_nose"}), "--goal-link 'panda_nose'");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--position-tolerance", "0"}), "--position-tolerance");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--orientation-tolerance", "-1"}), "--orientation-tolerance");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--free-axis", "w"}), "--free-axis 'w'");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--goal-choice", "best"}), "--goal-choice 'best'");
    expectUsageError(poseArgs({"--goal-pose", POSE, "--goal-choice", "first", "--goal-candidates", "3"}),
                     "--goal-candidates");
    expectUsageError(poseArgs({"--goal-pose", "0.4,0.1,0.5", "--free-axis", "z"}), "--free-axis");
    expectUsageError(poseArgs({"--goal-pose", "0.4,0.1,0.5", "--goal-choice", "energy"}),
                     "--goal-choice energy: needs an orientation");
    expectUsageError(poseArgs({"--goal", START, "--goal-link", "panda_link8"}), "--goal-link");
}
