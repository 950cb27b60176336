/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "KefRunner.h"

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::string writeRobotOptionsFile(const std::string &name, const std::string &text)
    {
        return kef_test::writeTempFile("kef_robot_options_" + name, text);
    }

    const std::string START = "0.1,-0.5,0.3,-2.0,0.4,1.5,-0.6";
    const std::string END = "0.1,-0.5,0.3,-2.0,0.4,1.5,1.4";  // joint 7 turns by 2 rad
}  // namespace

TEST(KefRobotOptions, FrankaPathIsScoredAgainstTheClosedFormOfAWristTurn)
{
    // Turning joint 7 alone leaves M77 constant (link 7 and the hand spin about their own axis), so the metric
    // length of the straight segment is sqrt(M77) * 2 rad.
    const std::string file = writeRobotOptionsFile("wrist.csv", START + "\n" + END + "\n");
    for (const std::string robot : {"franka", "franka_nohand"})
    {
        const auto model = ompl_kef::catalogue::loadRobot(robot);
        auto data = model->createData();
        Eigen::VectorXd q(7);
        q << 0.1, -0.5, 0.3, -2.0, 0.4, 1.5, -0.6;
        const double m77 = ompl_kef::robots::computeMassMatrix(*model, *data, q)(6, 6);
        const KefRun r = kefRun({"energy", "--robot", robot, "--path", file, "--json"});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NEAR(kef_test::jsonNumber(r.out, "metric_length"), 2.0 * std::sqrt(m77), 1e-9) << robot;
        const KefRun a = kefRun({"energy", "--robot", robot, "--path", file, "--json", "--armature", "0.1"});
        ASSERT_EQ(a.status, 0) << a.err;
        EXPECT_NEAR(kef_test::jsonNumber(a.out, "metric_length"), 2.0 * std::sqrt(m77 + 0.1), 1e-9) << robot;
    }
}

TEST(KefRobotOptions, UrdfPathLoadsAnyArm)
{
    const std::string urdf = std::string(OMPL_KEF_TEST_DATA_DIR) + "/urdf/planar2.urdf";
    const std::string file = writeRobotOptionsFile("planar.csv", "-0.5,-0.8\n2.5,2.0\n");
    const KefRun builtin = kefRun({"energy", "--robot", "planar2", "--path", file, "--json"});
    const KefRun fromUrdf = kefRun({"energy", "--robot", urdf, "--path", file, "--json"});
    ASSERT_EQ(fromUrdf.status, 0) << fromUrdf.err;
    EXPECT_NEAR(kef_test::jsonNumber(fromUrdf.out, "metric_length"), kef_test::jsonNumber(builtin.out, "metric_length"),
                1e-9);
    const KefRun tip = kefRun({"energy", "--robot", urdf, "--tip", "tip", "--path", file});
    EXPECT_EQ(tip.status, 0) << tip.err;
    // Both choose the planned joints (--tip was ignored beside --joints).
    kef_test::expectUsageError({"energy", "--robot", urdf, "--tip", "tip", "--joints", "joint1,joint2", "--path", file},
                               "--tip: chooses the planned joints as --joints does; expected one of the two");
    // One planned joint: a one-column path.
    const std::string one = writeRobotOptionsFile("one.csv", "0\n1\n");
    const KefRun joint2 =
        kefRun({"energy", "--robot", urdf, "--joints", "joint2", "--lock", "joint1=0.5", "--path", one, "--json"});
    ASSERT_EQ(joint2.status, 0) << joint2.err;
    EXPECT_NEAR(kef_test::jsonNumber(joint2.out, "metric_length"), 2.0, 1e-9);  // M22 = 4: a point mass at 2 m
}

TEST(KefRobotOptions, BadRobotOptionsAreOneLineErrors)
{
    const std::string urdf = std::string(OMPL_KEF_TEST_DATA_DIR) + "/urdf/planar2.urdf";
    const std::string path7 = writeRobotOptionsFile("seven.csv", START + "\n" + END + "\n");
    kef_test::expectUsageError(
        {"energy", "--robot", "franka", "--joints", "panda_joint1,panda_joint99", "--path", path7},
        "planned joint 'panda_joint99' not found");
    kef_test::expectUsageError(
        {"energy", "--robot", "franka", "--joints", "panda_joint1,,panda_joint2", "--path", path7},
        "--joints: empty entry");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--tip", "panda_nowhere", "--path", path7},
                               "tip link 'panda_nowhere' not found");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--armature", "0.1,0.2", "--path", path7},
                               "armature has 2 values");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--armature", "-1", "--path", path7}, ">= 0");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--armature", "x", "--path", path7}, "--armature");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--lock", "panda_finger_joint1", "--path", path7},
                               "not JOINT=VALUE");
    kef_test::expectUsageError({"energy", "--robot", "franka", "--lock", "panda_finger_joint1=0.5", "--path", path7},
                               "outside its limits");
    kef_test::expectUsageError({"energy", "--robot", "planar2", "--joints", "joint1", "--path", path7}, "planar2");
    kef_test::expectUsageError({"energy", "--robot", "/nonexistent/arm.urdf", "--path", path7},
                               "/nonexistent/arm.urdf");
    kef_test::expectUsageError({"energy", "--robot", urdf, "--path", path7}, "expected 2 comma-separated numbers");
    // A joint that moves no mass: M is singular, and kef energy printed a metric length of 0 (refine, NaN ratios).
    const std::string massless =
        writeRobotOptionsFile("massless.urdf",
                              "<robot name=\"massless\"><link name=\"base\"/><link name=\"l1\"/><joint name=\"j1\" "
                              "type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 0 1\"/>"
                              "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>\n");
    const std::string path1 = writeRobotOptionsFile("one.csv", "0\n0.5\n");
    for (const std::vector<std::string> &run : {std::vector<std::string>{"energy", "--path", path1},
                                                std::vector<std::string>{"refine", "--random-pairs", "1"}})
    {
        std::vector<std::string> args = run;
        args.insert(args.begin() + 1, {"--robot", massless});
        kef_test::expectUsageError(args,
                                   "robot 'massless': its mass matrix at the centre of the joint box has "
                                   "eigenvalues 0 to 0; expected a positive definite metric");
    }
}

TEST(KefRobotOptions, HelpListsTheRobotOptions)
{
    const KefRun r = kefRun({"energy", "--help"});
    EXPECT_EQ(r.status, 0);
    for (const std::string option : {"--robot", "--joints", "--tip", "--armature", "--lock", "franka_nohand"})
    {
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    }
}
