/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/RobotModel.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "KefRunner.h"

namespace
{
    using kef_test::expectUsageError;
    using kef_test::jsonNumber;
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::string tempFile(const std::string &name, const std::string &text)
    {
        return kef_test::writeTempFile("kef_time_" + name, text);
    }

    /** The Franka straight line between two configurations inside the joint bounds. */
    std::string frankaLine()
    {
        return tempFile("franka_line.csv", "0,0,0,-1.5,0,1.5,0.7\n0.5,0.3,-0.2,-1.0,0.2,1.8,0.9\n");
    }

    /** A planar2 straight line. */
    std::string planarLine()
    {
        return tempFile("planar_line.csv", "# line\n-0.5,-0.8\n2.5,2.0\n");
    }

    /** A planar2 path through three points (one parabola of the spline). */
    std::string planarCurve()
    {
        return tempFile("planar_curve.csv", "-0.5,-0.8\n1.0,1.5\n2.5,2.0\n");
    }

    /** Velocity, acceleration and torque limits for planar2. */
    std::string planarLimits()
    {
        return tempFile("planar_limits.yaml",
                        "joint_limits:\n"
                        "  joint1: {max_velocity: 2.0, max_acceleration: 6.0, max_effort: 150.0}\n"
                        "  joint2: {max_velocity: 2.5, max_acceleration: 8.0, max_effort: 60.0}\n");
    }

    /** The metric length of \p path from `kef energy`. */
    double metricLength(const std::string &robot, const std::string &path)
    {
        const KefRun r = kefRun({"energy", "--robot", robot, "--path", path, "--json"});
        EXPECT_EQ(r.status, 0) << r.err;
        return jsonNumber(r.out, "metric_length");
    }

    /** `kef time` with \p args; expects success and returns its JSON. */
    std::string timeJson(std::vector<std::string> args)
    {
        args.insert(args.begin(), "time");
        args.push_back("--json");
        const KefRun r = kefRun(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return r.out;
    }

    double maxPeakRatio(const std::string &json)
    {
        return std::max({jsonNumber(json, "peak_velocity_ratio"), jsonNumber(json, "peak_acceleration_ratio"),
                         jsonNumber(json, "peak_torque_ratio")});
    }

    std::vector<std::string> splitCommas(const std::string &line)
    {
        std::vector<std::string> fields;
        std::stringstream in(line);
        std::string field;
        while (std::getline(in, field, ','))
        {
            fields.push_back(field);
        }
        return fields;
    }
}  // namespace

TEST(KefTime, JsonKeysInOrder)
{
    const std::string json = timeJson({"--robot", "franka", "--path", frankaLine()});
    const std::regex shape(
        R"(^\{"robot": "franka", "mode": "time-optimal", "duration_s": [-0-9.e+]+, "samples": [0-9]+, )"
        R"("action": [-0-9.e+]+, "kinetic_energy_max": [-0-9.e+]+, "kinetic_energy_mean": [-0-9.e+]+, )"
        R"("work_J": [-0-9.e+]+, "work_no_gravity_J": [-0-9.e+]+, "peak_velocity_ratio": [-0-9.e+]+, )"
        R"("peak_acceleration_ratio": [-0-9.e+]+, "peak_torque_ratio": [-0-9.e+]+, "limits_respected": true\}\n$)");
    EXPECT_TRUE(std::regex_match(json, shape)) << json;
}

TEST(KefTime, TimeOptimalFrankaMeetsAndSaturatesItsShippedLimits)
{
    const std::string json = timeJson({"--robot", "franka", "--path", frankaLine(), "--mode", "time-optimal"});
    EXPECT_NE(json.find("\"limits_respected\": true"), std::string::npos) << json;
    EXPECT_LE(maxPeakRatio(json), 1.001) << json;
    EXPECT_GE(maxPeakRatio(json), 0.99) << json;  // the fastest timing saturates a limit
    // Franka's shipped file gives acceleration limits (the URDF has none): a finite acceleration ratio.
    EXPECT_GT(jsonNumber(json, "peak_acceleration_ratio"), 0.0) << json;
    EXPECT_GT(jsonNumber(json, "work_J"), jsonNumber(json, "work_no_gravity_J")) << json;
}

TEST(KefTime, TimeOptimalPlanar2WithALimitsFile)
{
    for (const char *gravity : {"on", "off"})
    {
        const std::string json =
            timeJson({"--robot", "planar2", "--path", planarCurve(), "--limits", planarLimits(), "--gravity", gravity});
        EXPECT_NE(json.find("\"limits_respected\": true"), std::string::npos) << json;
        EXPECT_LE(maxPeakRatio(json), 1.001) << json;
        EXPECT_GE(maxPeakRatio(json), 0.99) << json;
    }
}

TEST(KefTime, ConstantEnergyActionIsLSquaredOverTwoT)
{
    const double lFranka = metricLength("franka", frankaLine());
    const std::string franka =
        timeJson({"--robot", "franka", "--path", frankaLine(), "--mode", "constant-energy", "--duration", "3"});
    EXPECT_NEAR(jsonNumber(franka, "duration_s"), 3.0, 1e-9);
    EXPECT_NEAR(jsonNumber(franka, "action"), lFranka * lFranka / 6.0, 1e-3) << franka;
    EXPECT_NE(franka.find("\"limits_respected\": true"), std::string::npos) << franka;

    const double lPlanar = metricLength("planar2", planarLine());
    const std::string planar = timeJson({"--robot", "planar2", "--path", planarLine(), "--mode", "constant-energy",
                                         "--duration", "2", "--gravity", "off"});
    EXPECT_NEAR(jsonNumber(planar, "action"), lPlanar * lPlanar / 4.0, 1e-3) << planar;
    EXPECT_NEAR(jsonNumber(planar, "kinetic_energy_max"), jsonNumber(planar, "kinetic_energy_mean"), 1e-2) << planar;
}

TEST(KefTime, ConstantEnergyDefaultsToTheShortestDurationThatMeetsTheLimits)
{
    const std::string json = timeJson({"--robot", "franka", "--path", frankaLine(), "--mode", "constant-energy"});
    const double shortest = jsonNumber(json, "duration_s");
    EXPECT_GT(shortest, 0.0);
    EXPECT_LE(maxPeakRatio(json), 1.001) << json;
    EXPECT_GE(maxPeakRatio(json), 0.99) << json;
    std::ostringstream longer, shorter;
    longer.precision(17);
    shorter.precision(17);
    longer << shortest * 1.05;
    shorter << shortest * 0.95;
    const std::string slower = timeJson(
        {"--robot", "franka", "--path", frankaLine(), "--mode", "constant-energy", "--duration", longer.str()});
    EXPECT_LT(maxPeakRatio(slower), maxPeakRatio(json)) << slower;
    expectUsageError(
        {"time", "--robot", "franka", "--path", frankaLine(), "--mode", "constant-energy", "--duration", shorter.str()},
        "the shortest constant-energy duration that meets them is");
}

TEST(KefTime, OutWritesCommentsOneHeaderAndRowsOfOnePlusFourNNumbers)
{
    const std::string out = testing::TempDir() + "kef_time_franka_traj.csv";
    const std::string json = timeJson({"--robot", "franka", "--path", frankaLine(), "--rate", "200", "--out", out});
    std::ifstream in(out);
    ASSERT_TRUE(in.good()) << out;
    std::string line;
    std::size_t comments = 0;
    while (std::getline(in, line) && line.rfind("#", 0) == 0)
    {
        ++comments;
    }
    EXPECT_GE(comments, 1u);
    const std::vector<std::string> header = splitCommas(line);
    ASSERT_EQ(header.size(), 1u + 4u * 7u) << line;
    EXPECT_EQ(header.front(), "t");
    EXPECT_EQ(header[1], "q_panda_joint1");
    EXPECT_EQ(header[8], "qd_panda_joint1");
    EXPECT_EQ(header[15], "qdd_panda_joint1");
    EXPECT_EQ(header.back(), "tau_panda_joint7");
    std::vector<double> times;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line))
    {
        const std::vector<std::string> row = splitCommas(line);
        ASSERT_EQ(row.size(), header.size()) << line;
        rows.emplace_back();
        for (const std::string &field : row)
        {
            rows.back().push_back(std::stod(field));
            EXPECT_TRUE(std::isfinite(rows.back().back())) << line;
        }
        times.push_back(rows.back().front());
    }
    // Rest to rest from the first configuration of the path to the last one.
    const std::vector<double> start{0, 0, 0, -1.5, 0, 1.5, 0.7}, goal{0.5, 0.3, -0.2, -1.0, 0.2, 1.8, 0.9};
    ASSERT_GE(rows.size(), 2u);
    for (std::size_t j = 0; j < 7; ++j)
    {
        EXPECT_NEAR(rows.front()[1 + j], start[j], 1e-12);
        EXPECT_NEAR(rows.back()[1 + j], goal[j], 1e-12);
        EXPECT_NEAR(rows.front()[8 + j], 0.0, 1e-9);
        EXPECT_NEAR(rows.back()[8 + j], 0.0, 1e-9);
    }
    ASSERT_EQ(static_cast<double>(times.size()), jsonNumber(json, "samples"));
    ASSERT_GE(times.size(), 3u);
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_NEAR(times[1], 1.0 / 200.0, 1e-15);
    EXPECT_DOUBLE_EQ(times.back(), jsonNumber(json, "duration_s"));
}

TEST(KefTime, TablePrintsTheSameFigures)
{
    const KefRun r =
        kefRun({"time", "--robot", "planar2", "--path", planarLine(), "--mode", "constant-energy", "--duration", "2"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char *label : {"robot", "mode", "duration (s)", "samples", "action (J s)", "kinetic energy max (J)",
                              "kinetic energy mean (J)", "work (J)", "work without gravity (J)", "peak velocity ratio",
                              "peak acceleration ratio", "peak torque ratio", "limits respected"})
    {
        EXPECT_NE(r.out.find(label), std::string::npos) << label << " not in " << r.out;
    }
    EXPECT_NE(r.out.find("constant-energy"), std::string::npos) << r.out;
}

TEST(KefTime, BadPathsAreRefused)
{
    const std::vector<std::string> cmd{"time", "--robot", "planar2", "--limits", planarLimits(), "--path"};
    auto with = [&](const std::string &path)
    {
        std::vector<std::string> args = cmd;
        args.push_back(path);
        return args;
    };
    expectUsageError(with(tempFile("one.csv", "-0.5,-0.8\n")), "expected at least 2 configurations");
    expectUsageError(with(tempFile("three_columns.csv", "-0.5,-0.8,1\n2,2,2\n")), "expected 2 comma-separated");
    expectUsageError(with(tempFile("outside.csv", "-0.5,-0.8\n9,2\n")), "is outside its bounds");
    expectUsageError(with(testing::TempDir() + "kef_time_missing.csv"), "kef_time_missing.csv");
}

TEST(KefTime, BadOptionsAreRefused)
{
    const std::vector<std::string> base{"time", "--robot", "planar2", "--path", planarLine()};
    auto with = [&](std::vector<std::string> extra)
    {
        extra.insert(extra.begin(), base.begin(), base.end());
        return extra;
    };
    expectUsageError(with({"--limits", planarLimits(), "--rate", "0"}), "--rate 0: expected a positive rate in Hz");
    expectUsageError(with({"--limits", planarLimits(), "--rate", "-5"}), "--rate -5: expected a positive rate");
    expectUsageError(with({"--limits", planarLimits(), "--rate", "1e9"}),
                     "--rate 1e9: expected a positive rate in Hz, at most 100000");
    expectUsageError(with({"--mode", "fastest"}),
                     "--mode 'fastest': unknown; expected time-optimal or constant-energy");
    expectUsageError(with({"--limits", planarLimits(), "--duration", "2"}),
                     "--duration applies to --mode constant-energy only");
    expectUsageError(with({"--gravity", "maybe"}), "--gravity 'maybe': expected on or off");
    expectUsageError(with({"--mode", "constant-energy", "--duration", "0"}), "--duration 0: expected a duration");
}

TEST(KefTime, MissingOrBadLimitsAreRefused)
{
    const std::vector<std::string> base{"time", "--robot", "planar2", "--path", planarLine()};
    auto with = [&](std::vector<std::string> extra)
    {
        extra.insert(extra.begin(), base.begin(), base.end());
        return extra;
    };
    // planar2 has no limits of its own: time-optimal names the joints without a velocity limit.
    expectUsageError(with({}), "needs a finite velocity limit on every joint of 'planar2'; none for joint1, joint2");
    expectUsageError(with({"--mode", "constant-energy"}),
                     "robot 'planar2' has no velocity, acceleration or effort limit to bound the duration");
    const std::string unknown = tempFile("unknown.yaml", "joint_limits:\n  elbow: {max_velocity: 1.0}\n");
    expectUsageError(with({"--limits", unknown}), "elbow: unknown joint of robot 'planar2'");
    const std::string negative = tempFile("negative.yaml", "joint_limits:\n  joint1: {max_velocity: -1.0}\n");
    expectUsageError(with({"--limits", negative}), "joint1.max_velocity: negative");
}

TEST(KefTime, GravityBeyondAnEffortLimitIsRefusedAtEveryDuration)
{
    const std::string weak = tempFile("weak_shoulder.yaml", "joint_limits:\n  panda_joint2: {max_effort: 1.0}\n");
    const std::vector<std::string> base{"time", "--robot", "franka", "--path", frankaLine(), "--limits", weak};
    auto with = [&](std::vector<std::string> extra)
    {
        extra.insert(extra.begin(), base.begin(), base.end());
        return extra;
    };
    const std::string needle = "the gravity torque of joint 'panda_joint2' exceeds its effort limit";
    expectUsageError(with({"--mode", "constant-energy"}), needle);
    expectUsageError(with({"--mode", "constant-energy", "--duration", "3"}), needle);
    expectUsageError(with({}), "meets the joint limits");
    // Without gravity the same limits are met.
    const std::string json =
        timeJson({"--robot", "franka", "--path", frankaLine(), "--limits", weak, "--gravity", "off"});
    EXPECT_NE(json.find("\"limits_respected\": true"), std::string::npos) << json;
}

TEST(KefTime, UnwritableOutIsRefused)
{
    expectUsageError({"time", "--robot", "franka", "--path", frankaLine(), "--out",
                      testing::TempDir() + "kef_time_no_such_dir/traj.csv"},
                     "--out '");
}

TEST(KefTime, RobotWithoutInertiaIsRefused)
{
    const std::string urdf = tempFile("no_inertia.urdf",
                                      "<robot name=\"massless\">\n  <link name=\"base\"/>\n  <link name=\"arm\"/>\n"
                                      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/>"
                                      "<child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
                                      "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"10\"/></joint>\n"
                                      "</robot>\n");
    const std::string path = tempFile("no_inertia.csv", "0\n0.5\n");
    expectUsageError({"time", "--robot", urdf, "--path", path}, "expected a positive definite metric");
}

TEST(KefTime, PosesOutHasTheKineticEnergyAndTheLinkOrigins)
{
    const std::string poses = testing::TempDir() + "kef_time_poses.csv";
    const std::string json = timeJson({"--robot", "franka", "--path", frankaLine(), "--mode", "constant-energy",
                                       "--duration", "2", "--poses-out", poses});
    const double kinetic = jsonNumber(json, "kinetic_energy_max");
    std::ifstream in(poses);
    std::string line, parents, header;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line))
    {
        if (line.rfind("# parents:", 0) == 0)
            parents = line;
        else if (line.rfind("t,", 0) == 0)
            header = line;
        else if (!line.empty() && line[0] != '#')
            rows.push_back(splitCommas(line));
    }
    const auto robot = ompl_kef::catalogue::loadRobot("franka");
    const std::size_t links = robot->linkNames().size();
    ASSERT_EQ(splitCommas(header).size(), 2 + 3 * links) << header;
    EXPECT_NE(parents.find(" panda_link1=panda_link0"), std::string::npos) << parents;
    EXPECT_NE(parents.find(" panda_link0=-"), std::string::npos) << parents;
    ASSERT_EQ(static_cast<double>(rows.size()), jsonNumber(json, "samples"));
    // Constant energy: every sample at the figures' kinetic energy; the tool at the end where the goal puts it.
    for (const auto &row : rows)
    {
        ASSERT_EQ(row.size(), 2 + 3 * links);
        EXPECT_NEAR(std::stod(row[1]), kinetic, 1e-3 * kinetic);
    }
    Eigen::VectorXd goal(7);
    goal << 0.5, 0.3, -0.2, -1.0, 0.2, 1.8, 0.9;
    const auto data = robot->createData();
    const auto &frames = ompl_kef::robots::computeLinkFrames(*robot, *data, goal);
    const int tcp = robot->findLink("panda_hand_tcp");
    ASSERT_GE(tcp, 0);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(std::stod(rows.back()[2 + 3 * tcp + i]), frames[tcp].translation()[i], 1e-9);
}

TEST(KefTime, AContinuousJointIsTimedTheShortWayAcrossItsSeam)
{
    // One continuous joint with a mass off its axis; a path from 3.0 rad to -3.0 rad, as kef plan --out writes a
    // motion across the seam (wrapped into the joint's period): 0.28 rad the short way, 6 rad the long way.
    const std::string urdf = tempFile("continuous.urdf",
                                      "<robot name=\"turntable\">\n  <link name=\"base\"/>\n  <link name=\"arm\">"
                                      "<inertial><origin xyz=\"0.5 0 0\"/><mass value=\"1\"/>"
                                      "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
                                      "</inertial></link>\n"
                                      "  <joint name=\"spin\" type=\"continuous\"><parent link=\"base\"/>"
                                      "<child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
                                      "<limit velocity=\"1\" effort=\"100\"/></joint>\n</robot>\n");
    const std::string path = tempFile("seam.csv", "3.0\n-3.0\n");
    const std::string out = testing::TempDir() + "kef_time_seam.csv";
    const std::string json = timeJson({"--robot", urdf, "--path", path, "--out", out});
    // At most 1 rad/s: the short way takes at least 0.283 s and, rest to rest, well under 1 s; the long way 6 s.
    EXPECT_GT(jsonNumber(json, "duration_s"), 2 * M_PI - 6.0);
    EXPECT_LT(jsonNumber(json, "duration_s"), 1.0);
    std::ifstream in(out);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#' && line[0] != 't')
            last = line;
    // The trajectory stays continuous: it ends at -3.0 + 2 pi, the goal's angle one turn on.
    EXPECT_NEAR(std::stod(splitCommas(last)[1]), 2 * M_PI - 3.0, 1e-9) << last;
}
