/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// `kef ik`: round trips from the poses of chosen configurations (the solution's pose is recomputed from the printed
// configuration), the JSON keys and their order, the default links, an unreachable pose, and bad options.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/InverseKinematics.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "KefRunner.h"

namespace
{
    namespace rb = ompl_kef::robots;
    using kef_test::expectUsageError;
    using kef_test::jsonNumber;
    using kef_test::KefRun;
    using kef_test::kefRun;

    /** \p pose as --pose text x,y,z,qw,qx,qy,qz, every digit kept. */
    std::string poseText(const rb::LinkPose &pose)
    {
        std::ostringstream s;
        s.precision(17);
        s << pose.position.x() << "," << pose.position.y() << "," << pose.position.z() << "," << pose.orientation.w()
          << "," << pose.orientation.x() << "," << pose.orientation.y() << "," << pose.orientation.z();
        return s.str();
    }

    using kef_test::jsonVector;

    /** The pose of \p link at \p q. */
    rb::LinkPose poseAt(const rb::RobotModel &robot, const std::string &link, const Eigen::VectorXd &q)
    {
        auto data = robot.createData();
        return rb::computeLinkPose(robot, *data, link, q);
    }
}  // namespace

TEST(KefIk, FindsAFrankaConfigurationThatReachesThePoseOfAChosenOne)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    Eigen::VectorXd chosen(7);
    chosen << 0.3, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6;
    const rb::LinkPose target = poseAt(*franka, "panda_hand_tcp", chosen);
    const KefRun r = kefRun({"ik", "--robot", "franka", "--pose", poseText(target), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"solved\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"link\": \"panda_hand_tcp\""), std::string::npos) << r.out;
    const Eigen::VectorXd q = jsonVector(r.out, "configuration");
    ASSERT_EQ(q.size(), 7);
    EXPECT_TRUE(franka->isWithinBounds(q));
    const rb::PoseError e = rb::computePoseError(poseAt(*franka, "panda_hand_tcp", q), target);
    EXPECT_LE(e.position, 1e-4);
    EXPECT_LE(e.orientation, 1e-3);
    EXPECT_NEAR(jsonNumber(r.out, "position_error"), e.position, 1e-12);
    EXPECT_LT(
        (jsonVector(r.out, "pose") -
         Eigen::Map<const Eigen::VectorXd>(
             std::vector<double>{target.position.x(), target.position.y(), target.position.z(), target.orientation.w(),
                                 target.orientation.x(), target.orientation.y(), target.orientation.z()}
                 .data(),
             7))
            .norm(),
        1e-12);
}

TEST(KefIk, TheJsonHasItsKeysInOrder)
{
    const KefRun r = kefRun({"ik", "--robot", "franka", "--pose", "0.4,0.1,0.5,0,1,0,0", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex shape(
        "\\{\"robot\": \"franka\", \"link\": \"panda_hand_tcp\", \"pose\": \\[[^\\]]*\\], \"configuration\": "
        "\\[[^\\]]*\\], \"position_error\": [^,]+, \"orientation_error\": [^,]+, \"iterations\": [0-9]+, "
        "\"time_s\": [^,]+, \"solved\": true\\}\n");
    EXPECT_TRUE(std::regex_match(r.out, shape)) << r.out;
}

TEST(KefIk, ALinkAndAFreeAxisAreHonoured)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    Eigen::VectorXd chosen(7);
    chosen << -0.5, 0.2, 0.4, -1.5, -0.3, 2.0, -0.4;
    rb::LinkPose target = poseAt(*franka, "panda_link8", chosen);
    target.orientation = target.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()));
    const KefRun r = kefRun({"ik", "--robot", "franka", "--link", "panda_link8", "--free-axis", "z", "--pose",
                             poseText(target), "--seed", "7", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Eigen::VectorXd q = jsonVector(r.out, "configuration");
    ASSERT_EQ(q.size(), 7);
    const rb::LinkPose reached = poseAt(*franka, "panda_link8", q);
    EXPECT_LE(rb::computePoseError(reached, target, rb::FreeAxis::Z).orientation, 1e-3);
    EXPECT_LE(rb::computePoseError(reached, target).position, 1e-4);
}

TEST(KefIk, Planar2PlacesItsLastLink)
{
    const auto arm = ompl_kef::catalogue::loadRobot("planar2");
    const rb::LinkPose target = poseAt(*arm, "link2", Eigen::Vector2d(0.7, -1.1));
    const KefRun r = kefRun({"ik", "--robot", "planar2", "--pose", poseText(target), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"link\": \"link2\""), std::string::npos) << r.out;
    const Eigen::VectorXd q = jsonVector(r.out, "configuration");
    ASSERT_EQ(q.size(), 2);
    EXPECT_NEAR(q[0], 0.7, 1e-4);  // link2's frame fixes q1 (its origin) and q1 + q2 (its direction)
    EXPECT_NEAR(q[1], -1.1, 2e-3);
}

TEST(KefIk, AStartAtASolutionIsKeptAndASeedRepeatsItsResult)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    const std::string start = "0.3,-0.4,0.2,-2,0.1,1.7,0.6";
    Eigen::VectorXd q(7);
    q << 0.3, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6;
    const rb::LinkPose target = poseAt(*franka, "panda_hand_tcp", q);
    const KefRun kept = kefRun({"ik", "--robot", "franka", "--pose", poseText(target), "--start", start, "--json"});
    ASSERT_EQ(kept.status, 0) << kept.err;
    EXPECT_EQ(jsonNumber(kept.out, "iterations"), 1.0);
    EXPECT_EQ(jsonVector(kept.out, "configuration"), q);  // printed with every digit

    const std::vector<std::string> seeded = {"ik",     "--robot", "franka", "--pose", poseText(target),
                                             "--seed", "5",       "--json"};
    const KefRun first = kefRun(seeded), second = kefRun(seeded);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(jsonVector(first.out, "configuration"), jsonVector(second.out, "configuration"));
}

TEST(KefIk, AnUnreachablePoseIsReportedWithItsBestErrorAndExitStatus2)
{
    const KefRun r = kefRun({"ik", "--robot", "franka", "--pose", "3,0,0.5,1,0,0,0", "--json"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("\"solved\": false"), std::string::npos) << r.out;
    EXPECT_GT(jsonNumber(r.out, "position_error"), 1.5);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("best position error"), std::string::npos) << r.err;
}

TEST(KefIk, BadOptionsAreRefusedNamingTheOption)
{
    const std::vector<std::string> base = {"ik", "--robot", "franka"};
    const auto with = [&](std::vector<std::string> extra)
    {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    };
    expectUsageError(with({"--pose", "0.4,0.1,0.5,0,1,0"}), "--pose");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,0,0,0,0"}), "--pose");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,2,0,0,0"}), "norm 2");
    expectUsageError(with({"--pose", "0.4,0.1,nan,1,0,0,0"}), "--pose");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--link", "panda_nose"}), "--link 'panda_nose'");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--start", "9,0,0,-1.5,0,1.5,0.7"}),
                     "--start: a joint is outside its bounds");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--free-axis", "w"}),
                     "--free-axis 'w': expected none, x, y or z");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--free-axis", "w"}), "--free-axis 'w'");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--position-tolerance", "-1"}), "--position-tolerance");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--orientation-tolerance", "0"}),
                     "--orientation-tolerance");
    expectUsageError(with({"--pose", "0.4,0.1,0.5,1,0,0,0", "--start", "0,0"}), "--start");
    expectUsageError({"ik", "--robot", "franka"}, "--pose");
}
