/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PathCsv.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "../TestTimeScale.h"
#include "KefRunner.h"

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::vector<std::string> planArgs(std::vector<std::string> extra)
    {
        std::vector<std::string> a = {"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "2.5,2.0"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }

    void expectBadPlan(const std::vector<std::string> &extra, const std::string &needle)
    {
        kef_test::expectUsageError(planArgs(extra), needle);
    }
}  // namespace

TEST(KefPlan, JsonHasTheIssueKeysAndAValidSavedPath)
{
    const std::string file = testing::TempDir() + "kef_plan_path.csv";
    const KefRun r =
        kefRun(planArgs({"--planner", "RRTstar", "--time", "0.3", "--seed", "5", "--out", file, "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    const std::regex shape(
        R"(^\{"solved": true, "exact": true, "planner": "RRTstar", "objective": "energy", "heuristic": "admissible", )"
        R"("metric_length": ([0-9.e+-]+), "euclidean_length": ([0-9.e+-]+), "time_s": [0-9.e+-]+, )"
        R"("first_solution_time_s": [0-9.e+-]+, "first_solution_metric_length": ([0-9.e+-]+), "valid": true, )"
        R"("states": ([0-9]+), "field_time_s": 0, "trace": \[\[.*\]\]\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, shape)) << r.out;
    const double metric = std::stod(m[1]);
    EXPECT_LT(metric, 16.8497);
    EXPECT_GE(std::stod(m[3]), metric - 1e-9);  // the first solution is never better than the last
    // The saved path: the same metric length, and dense (interpolated at the validity-checking resolution).
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    const auto path = ompl_kef::robots::readPathCsv(file, 2);
    EXPECT_EQ(path.points.size(), std::stoul(m[4]));
    EXPECT_GT(path.points.size(), 20u);
    auto data = robot->createData();
    EXPECT_NEAR(ompl_kef::robots::pathMetricLength(*robot, *data, path.points), metric, 1e-9 * metric);
    EXPECT_NEAR((path.points.front() - Eigen::Vector2d(-0.5, -0.8)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((path.points.back() - Eigen::Vector2d(2.5, 2.0)).norm(), 0.0, 1e-12);
}

TEST(KefPlan, FieldHeuristicAroundCSpaceDiscs)
{
    const std::string scene = testing::TempDir() + "kef_plan_discs.yaml";
    std::ofstream(scene) << "cspace_obstacles:\n"
                            "  - {type: ball, center: [1.0, 0.5], radius: 0.6}\n"
                            "  - {type: ball, center: [-1.5, 1.5], radius: 0.5}\n";
    const KefRun r = kefRun(planArgs({"--scene", scene, "--heuristic", "field", "--field-grid", "101", "--planner",
                                      "InformedRRTstar", "--time", "0.3", "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"heuristic\": \"field\""), std::string::npos);
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"exact\": true"), std::string::npos) << r.out;
}

TEST(KefPlan, BadInputIsOneLineAndStatusTwo)
{
    // Named with the option, before the robot is loaded.
    expectBadPlan({"--planner", "RRTsharp"}, "--planner 'RRTsharp': unknown; expected one of: RRTstar,");
    expectBadPlan({"--objective", "time"}, "--objective 'time': unknown; expected one of: energy, length,");
    expectBadPlan({"--heuristic", "fast"}, "fast");
    expectBadPlan({"--time", "-1"}, "--time");
    expectBadPlan({"--time", "nan"}, "time");
    expectBadPlan({"--field-scale", "0"}, "field-scale");
    // A resolution of 1e-8 ran for 30 s past --time 0.1 and grew to 3.9 GB; 1e-16 reached OMPL's own check.
    expectBadPlan({"--resolution", "1e-8"},
                  "--resolution 1e-8: expected a fraction of the joint-space extent in [1e-05, 1)");
    expectBadPlan({"--resolution", "1e-16"}, "--resolution 1e-16: expected a fraction");
    expectBadPlan({"--resolution", "1"}, "--resolution 1: expected a fraction");
    expectBadPlan({"--heuristic", "field", "--field-scale", "1.5"}, "--field-scale 1.5: expected a scale in (0, 1]");
    expectBadPlan({"--scene", "/nonexistent/scene.yaml"}, "/nonexistent/scene.yaml");
    // A write that fails is an error naming the file and the reason, never status 0 with an empty file.
    expectBadPlan({"--time", "0.1", "--out", testing::TempDir()}, "cannot be written (Is a directory)");
    if (std::ifstream("/dev/full"))
    {
        expectBadPlan({"--time", "0.1", "--out", "/dev/full"},
                      "--out '/dev/full': cannot be written (No space left on device)");
    }
    const KefRun dim = kefRun({"plan", "--robot", "planar2", "--start", "0,0,0", "--goal", "1,1"});
    EXPECT_EQ(dim.status, 2);
    EXPECT_NE(dim.err.find("start"), std::string::npos) << dim.err;
    const KefRun out = kefRun({"plan", "--robot", "planar2", "--start", "0,0", "--goal", "4,1"});
    EXPECT_EQ(out.status, 2);
    EXPECT_NE(out.err.find("outside its bounds"), std::string::npos) << out.err;
    const KefRun nan = kefRun({"plan", "--robot", "planar2", "--start", "nan,0", "--goal", "1,1"});
    EXPECT_EQ(nan.status, 2);
    const std::string scene = testing::TempDir() + "kef_plan_blocked.yaml";
    std::ofstream(scene) << "cspace_obstacles:\n  - {type: ball, center: [-0.5, -0.8], radius: 0.2}\n";
    const KefRun blocked = kefRun(planArgs({"--scene", scene}));
    EXPECT_EQ(blocked.status, 2);
    EXPECT_NE(blocked.err.find("start"), std::string::npos) << blocked.err;
    EXPECT_NE(blocked.err.find("collision"), std::string::npos) << blocked.err;
    // A goal in collision with a workspace obstacle names the link and the obstacle.
    const std::string sphere = testing::TempDir() + "kef_plan_sphere.yaml";
    std::ofstream(sphere) << "obstacles:\n  - {type: sphere, radius: 0.3, position: [0, 4, 0]}\n";
    const KefRun touching =
        kefRun({"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "1.5707963,0", "--scene", sphere});
    EXPECT_EQ(touching.status, 2);
    EXPECT_NE(touching.err.find("--goal (1.5707963,0): is in collision: link 'link2' touches obstacle 0 (sphere)"),
              std::string::npos)
        << touching.err;
    const KefRun help = kefRun({"plan", "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--heuristic"), std::string::npos);
}

TEST(KefPlan, OptionsAreCheckedBeforePlanning)
{
    // kef plan's own heuristic list, neural included.
    expectBadPlan({"--heuristic", "bogus"}, "--heuristic 'bogus': unknown; expected none, admissible, field or neural");
    // Time budgets above 10^6 s (OMPL's nanosecond count overflows above about 9.2e9 s).
    expectBadPlan({"--time", "1e10"}, "--time 1e10: expected a positive number of seconds, at most 1000000");
    // Checked whatever the heuristic and whether or not --refine is given, and before the start and goal are (a
    // goal outside the joint bounds would be reported first otherwise).
    const auto outsideGoal = [](std::vector<std::string> extra)
    {
        std::vector<std::string> a = {"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "4,1"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    kef_test::expectUsageError(outsideGoal({"--time", "1000000"}), "outside its bounds");  // the cap is accepted
    kef_test::expectUsageError(outsideGoal({"--refine", "--refine-time", "0"}),
                               "--refine-time 0: expected a positive number of seconds, at most 1000000");
    kef_test::expectUsageError(outsideGoal({"--refine", "--refine-time", "2e6"}), "--refine-time 2e6");
    kef_test::expectUsageError(outsideGoal({"--heuristic", "field", "--field-seeds", "start"}),
                               "--field-seeds start: expected goal or goal,start");
    // Options that would do nothing (they were ignored).
    kef_test::expectUsageError(outsideGoal({"--refine-time", "2"}), "--refine-time: applies with --refine");
    kef_test::expectUsageError(outsideGoal({"--field-grid", "101"}),
                               "--field-grid: applies with --heuristic field only");
    kef_test::expectUsageError(outsideGoal({"--field-seeds", "goal"}), "--field-seeds: applies with --heuristic field");
    kef_test::expectUsageError(outsideGoal({"--field-scale", "0.5"}),
                               "--field-scale: applies with --heuristic field or neural only");
    kef_test::expectUsageError(outsideGoal({"--heuristic", "field", "--field-scale", "5"}),
                               "--field-scale 5: expected a scale in (0, 1]");
    kef_test::expectUsageError(outsideGoal({"--heuristic", "neural", "--model", "planar2", "--field-scale", "2"}),
                               "--field-scale 2: expected a scale in (0, 1]");
}

TEST(KefPlan, NeuralHeuristicAndKefOnTheShippedModel)
{
    const KefRun bit = kefRun(planArgs({"--heuristic", "neural", "--model", "planar2", "--time",
                                        kef_test::planTimeArgument(0.3), "--seed", "5", "--json"}));
    ASSERT_EQ(bit.status, 0) << bit.err;
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(bit.out, m,
                          std::regex(R"(^\{"solved": true, "exact": true, "planner": "BITstar", )"
                                     R"("objective": "energy", "heuristic": "neural", "metric_length": ([0-9.e+-]+))")))
        << bit.out;
    EXPECT_GT(std::stod(m[1]), 12.8803 * 0.999);  // never below the geodesic
    EXPECT_LT(std::stod(m[1]), 16.8497);          // better than the straight line

    const KefRun kef = kefRun(planArgs({"--planner", "KEF", "--model", "planar2", "--json"}));
    ASSERT_EQ(kef.status, 0) << kef.err;
    ASSERT_TRUE(std::regex_search(
        kef.out, m,
        std::regex(R"(^\{"solved": true, "exact": true, "planner": "KEF", .*"metric_length": ([0-9.e+-]+))")))
        << kef.out;
    EXPECT_NEAR(std::stod(m[1]), 12.8803, 0.01 * 12.8803);  // the gradient flow, within 1% of the geodesic
}

TEST(KefPlan, NeuralHeuristicBadInput)
{
    expectBadPlan({"--heuristic", "neural"}, "--heuristic neural needs --model");
    expectBadPlan({"--heuristic", "neural", "--model", "no_such_model"}, "model 'no_such_model'");
    expectBadPlan({"--model", "planar2"}, "--model: used by --heuristic neural or --planner KEF only");
    expectBadPlan({"--heuristic", "neural", "--model", "planar2", "--objective", "length"},
                  "--heuristic neural needs --objective energy");
    // Fast marching is a grid field of at most 4 joints: the 7-joint Franka is told so by the option's name.
    kef_test::expectUsageError({"plan", "--robot", "franka", "--start", "0,-0.785,0,-2.356,0,1.571,0.785", "--goal",
                                "0.5,-0.785,0,-2.356,0,1.571,0.785", "--heuristic", "field"},
                               "--heuristic field: fast marching covers 1 to 4 joints; robot 'franka' plans 7");
}

namespace
{
    /** Velocity and acceleration limits of planar2 (which has none of its own). */
    std::string planarLimitsFile()
    {
        return kef_test::writeTempFile("kef_plan_planar2_limits.yaml",
                                       "joint_limits:\n  joint1: {max_velocity: 2.0, max_acceleration: 8.0}\n"
                                       "  joint2: {max_velocity: 2.0, max_acceleration: 8.0}\n");
    }
}  // namespace

TEST(KefPlan, TrajectoryTimesThePlannedPath)
{
    const std::string file = testing::TempDir() + "kef_plan_trajectory.csv";
    const KefRun r =
        kefRun(planArgs({"--time", "0.2", "--refine", "--refine-time", "0.2", "--trajectory", "time-optimal",
                         "--limits", planarLimitsFile(), "--trajectory-out", file, "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char *key : {"\"mode\": \"time-optimal\"",
                            "\"duration_s\": ", "\"samples\": ", "\"work_J\": ", "\"limits_respected\": true"})
    {
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " not in " << r.out;
    }
    // The planner's path is random: a spline through it, densified where it left the checked corridor.
    EXPECT_TRUE(r.out.find("\"smoothing\": \"spline\"") != std::string::npos ||
                r.out.find("\"smoothing\": \"densified spline\"") != std::string::npos)
        << r.out;
    const double duration = kef_test::jsonNumber(r.out, "duration_s");
    const double samples = kef_test::jsonNumber(r.out, "samples");
    EXPECT_GT(duration, 3.0 / 2.0);  // (-0.5, -0.8) -> (2.5, 2.0) at 2 rad/s at most: at least 1.5 s
    // The file: comment lines, the header, then one row of 1 + 4 * 2 numbers per sample, the last at the duration.
    std::ifstream in(file);
    std::string line;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == 't')
            continue;
        std::vector<double> row;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');)
            row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    ASSERT_EQ(static_cast<double>(rows.size()), samples);
    EXPECT_EQ(rows.front().size(), 9u);
    EXPECT_NEAR(rows.back()[0], duration, 1e-9);
    EXPECT_NEAR(rows.front()[1], -0.5, 1e-12);  // q at t = 0 is the start
    EXPECT_NEAR(rows.back()[2], 2.0, 1e-12);    // and at the end the goal
    EXPECT_NEAR(rows.front()[3], 0.0, 1e-9);    // time-optimal: rest to rest
    EXPECT_NEAR(rows.back()[4], 0.0, 1e-9);
}

TEST(KefPlan, TrajectoryOptionsAreCheckedBeforePlanning)
{
    // The goal is outside the bounds, so an error about it means the option was accepted.
    const auto outsideGoal = [](std::vector<std::string> extra)
    {
        std::vector<std::string> a = {"plan", "--robot", "planar2", "--start=-0.5,-0.8", "--goal", "4,1"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    kef_test::expectUsageError(outsideGoal({"--trajectory", "constant-energy", "--limits", planarLimitsFile()}),
                               "outside its bounds");
    kef_test::expectUsageError(outsideGoal({"--trajectory", "fastest"}),
                               "--trajectory 'fastest': unknown; expected time-optimal or constant-energy");
    kef_test::expectUsageError(outsideGoal({"--duration", "2"}), "--duration: applies with --trajectory MODE");
    kef_test::expectUsageError(outsideGoal({"--trajectory-out", "x.csv"}), "--trajectory-out: applies with");
    kef_test::expectUsageError(outsideGoal({"--trajectory", "time-optimal", "--duration", "2"}),
                               "--duration applies to --trajectory constant-energy only");
    kef_test::expectUsageError(outsideGoal({"--trajectory", "time-optimal"}),
                               "needs a finite velocity limit on every joint of 'planar2'; none for joint1, joint2");
    kef_test::expectUsageError(outsideGoal({"--trajectory", "constant-energy"}),
                               "has no velocity, acceleration or effort limit to bound the duration");
    kef_test::expectUsageError(outsideGoal({"--trajectory", "time-optimal", "--gravity", "sideways"}),
                               "--gravity 'sideways': expected on or off");
}

TEST(KefPlan, ATrajectoryDurationTooShortForTheLimitsIsRefusedAfterThePlanIsPrinted)
{
    // Known only once there is a path: the plan is printed (with trajectory_error), then the one-line error, exit 2.
    const KefRun r = kefRun(planArgs({"--time", "0.1", "--trajectory", "constant-energy", "--duration", "0.01",
                                      "--limits", planarLimitsFile(), "--json"}));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.out.find("\"solved\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"trajectory_error\": \"--trajectory constant-energy --duration 0.01"), std::string::npos)
        << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("too short for the joint limits"), std::string::npos) << r.err;
}

TEST(KefPlan, StockObjectivesPlanWithOmplsDefaultHeuristics)
{
    // The stock baselines take no heuristic of ours: the plan reports none, and one asked for is refused.
    const KefRun r = kefRun(planArgs({"--objective", "stock-energy", "--time", "0.2", "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(R"("objective": "stock-energy", "heuristic": "none", )"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(R"("solved": true)"), std::string::npos) << r.out;
    expectBadPlan({"--objective", "stock-length", "--heuristic", "admissible"},
                  "--heuristic admissible: does not apply to --objective stock-length");
    expectBadPlan({"--objective", "stock-energy", "--heuristic", "field"},
                  "--heuristic field: does not apply to --objective stock-energy");
}
