/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/robots/PathCsv.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "KefRunner.h"

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::string temp(const std::string &name)
    {
        return testing::TempDir() + "kef_neural_" + name;
    }

    const std::string SHIPPED_PLANAR2 = std::string(OMPL_KEF_SOURCE_DIR) + "/models/planar2.kefnn";
}  // namespace

TEST(KefTrain, TrainsAndWritesALoadableModelWithItsCommand)
{
    const std::string out = temp("tiny.kefnn");
    const KefRun r = kefRun({"train", "--robot", "planar2", "--steps", "20", "--batch", "16", "--hidden", "8", "--seed",
                             "3", "--threads", "1", "--quiet", "--out", out, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const std::regex shape(
        R"(^\{"robot": "planar2", "out": "[^"]+", "steps": 20, "seed": 3, "batch": 16, "parameters": 113, "loss": [-0-9.e]+, "seconds": [-0-9.e]+, "pairs_per_second": [-0-9.e]+, "mala_fraction": 0.5, "mala_acceptance": [-0-9.e]+, "anchor_geodesics": 0, "anchor_loss": 0, "anchor_gradient_loss": 0\}\n$)");
    EXPECT_TRUE(std::regex_match(r.out, shape)) << r.out;
    const auto model = ompl_kef::catalogue::loadNeuralModel(out, "planar2");
    EXPECT_EQ(model.field->network().architecture().hidden, std::vector<unsigned int>{8});
    EXPECT_NE(model.meta.at("command").find("kef train --robot planar2 --steps 20 --seed 3 --batch 16"),
              std::string::npos);
    // A URDF robot is recorded by its file, which chooses it again (not by the robot's name).
    const std::string urdf = std::string(OMPL_KEF_TEST_DATA_DIR) + "/urdf/planar2.urdf";
    const std::string fromUrdf = temp("tiny_urdf.kefnn");
    const KefRun u = kefRun(
        {"train", "--robot", urdf, "--steps", "2", "--batch", "8", "--hidden", "4", "--quiet", "--out", fromUrdf});
    ASSERT_EQ(u.status, 0) << u.err;
    const auto urdfModel = ompl_kef::catalogue::loadNeuralModel(fromUrdf);
    EXPECT_EQ(
        urdfModel.meta.at("command").rfind("kef train --robot " + kef::shellQuoted(urdf) + " --steps 2 --seed ", 0), 0u)
        << urdfModel.meta.at("command");
    // Its robot is not shipped: kef plan takes it with that URDF (it passes its robot to the model), the
    // commands without --robot say what to do (they answered "robot 'planar2_urdf': unknown").
    const KefRun planned = kefRun({"plan", "--robot", urdf, "--start=-0.5,-0.8", "--goal", "2.5,2.0", "--heuristic",
                                   "neural", "--model", fromUrdf, "--time", "0.1", "--json"});
    EXPECT_EQ(planned.status, 0) << planned.err;
    kef_test::expectUsageError({"neural-field", "--model", fromUrdf, "--start=-0.5,-0.8", "--goal", "2.5,2.0"},
                               "was trained for robot 'planar2_urdf', which is not shipped with ompl_kef; expected "
                               "a model of a shipped robot here, or kef plan --robot FILE.urdf --model");
    // Distance anchors: their losses are reported and the command that reproduces the file names them.
    const KefRun anchored =
        kefRun({"train", "--robot", "planar2", "--steps", "5", "--batch", "16", "--hidden", "8", "--anchors", "2",
                "--anchor-gradient-weight", "0.5", "--quiet", "--out", temp("tiny_anchored.kefnn"), "--json"});
    ASSERT_EQ(anchored.status, 0) << anchored.err;
    const std::regex anchorShape(
        R"re("anchor_geodesics": 2, "anchor_loss": ([0-9.e+-]+), "anchor_gradient_loss": ([0-9.e+-]+)\}\n$)re");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(anchored.out, m, anchorShape)) << anchored.out;
    EXPECT_GT(std::stod(m[1]), 0.0);
    EXPECT_GT(std::stod(m[2]), 0.0);
    EXPECT_NE(ompl_kef::catalogue::loadNeuralModel(temp("tiny_anchored.kefnn"), "planar2")
                  .meta.at("command")
                  .find("--anchors 2 --anchor-weight 1 --anchor-gradient-weight 0.5 --anchor-batch 64"),
              std::string::npos);
    // Plain progress lines (stderr is not a terminal here) when not quiet.
    std::ostringstream sout, serr;
    testing::internal::CaptureStderr();
    const int status = kef::runKef(
        {"train", "--robot", "planar2", "--steps", "4", "--batch", "8", "--hidden", "4", "--out", temp("tiny2.kefnn")},
        sout, serr);
    const std::string progress = testing::internal::GetCapturedStderr();
    EXPECT_EQ(status, 0);
    EXPECT_NE(progress.find("step 4/4 loss "), std::string::npos) << progress;
    EXPECT_NE(progress.find("pairs/s"), std::string::npos) << progress;
    // The anchor geodesics, computed before the first step, report their own progress.
    testing::internal::CaptureStderr();
    const int anchoredStatus = kef::runKef({"train", "--robot", "planar2", "--steps", "2", "--batch", "8", "--hidden",
                                            "4", "--anchors", "3", "--out", temp("tiny3.kefnn")},
                                           sout, serr);
    const std::string anchorProgress = testing::internal::GetCapturedStderr();
    EXPECT_EQ(anchoredStatus, 0);
    EXPECT_NE(anchorProgress.find("computing 3 discrete geodesics"), std::string::npos) << anchorProgress;
    EXPECT_NE(anchorProgress.find("anchor geodesics 3/3 elapsed "), std::string::npos) << anchorProgress;
    EXPECT_LT(anchorProgress.find("anchor geodesics 3/3"), anchorProgress.find("step 1/2 loss ")) << anchorProgress;
}

TEST(KefTrain, BadInputs)
{
    const std::string out = temp("bad.kefnn");
    kef_test::expectUsageError({"train", "--robot", "nope", "--steps", "5", "--out", out}, "'nope'");
    kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "0", "--out", out}, "--steps");
    // One bad option each, on an otherwise good command: {option, value, what the error must name}.
    const std::vector<std::array<std::string, 3>> badOptions = {
        {"--anchors", "-1", "--anchors"},
        {"--anchor-weight", "nan", "--anchor-weight"},
        {"--anchor-gradient-weight", "-2", "--anchor-gradient-weight"},
        {"--anchor-batch", "0", "--anchor-batch"},
        {"--hidden", "0", "--hidden"},
        {"--activation", "relu", "relu"},
        {"--norm", "geodesic",
         "--norm: pair distance 'geodesic': unknown; expected euclidean, mean-metric or midpoint-metric"},
        {"--mala-fraction", "2", "--mala-fraction"},
        // Adam diverges above 1: --lr 1e10 wrote a model with U = 0 everywhere, and status 0.
        {"--lr", "1e10", "--lr and --final-lr: expected learning rates in (0, 1], got '1e10'"},
        {"--final-lr", "0", "--lr and --final-lr: expected learning rates in (0, 1]"},
    };
    for (const auto &[option, value, needle] : badOptions)
    {
        kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "5", option, value, "--out", out},
                                   needle);
    }
    kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "2.5", "--out", out}, "--steps");
    kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "5", "--out", "/nonexistent/dir/m.kefnn"},
                               "cannot write");
    kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "5"}, "--out");
}

TEST(KefTrain, InitStartsFromAModelOfTheSameRobotAndArchitecture)
{
    // The shipped planar2 model, one more step at a small learning rate: the parameters hardly move.
    const std::string out = temp("from_shipped.kefnn");
    const KefRun r = kefRun({"train", "--robot", "planar2", "--hidden", "64,64,64", "--norm", "mean-metric", "--batch",
                             "8", "--steps", "1", "--lr", "1e-4", "--init", "planar2", "--quiet", "--out", out});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto shipped = ompl_kef::catalogue::loadNeuralModel(SHIPPED_PLANAR2, "planar2");
    const auto tuned = ompl_kef::catalogue::loadNeuralModel(out, "planar2");
    const Eigen::VectorXd delta = tuned.field->network().parameters() - shipped.field->network().parameters();
    EXPECT_GT(delta.norm(), 0.0);
    EXPECT_LT(delta.cwiseAbs().maxCoeff(), 1.01e-4);
    EXPECT_NE(tuned.meta.at("command").find("--init planar2 --out"), std::string::npos) << tuned.meta.at("command");
    // Another architecture, pair distance or robot: refused before training, naming what the model has.
    kef_test::expectUsageError({"train", "--robot", "planar2", "--steps", "1", "--init", "planar2", "--out", out},
                               "has --hidden 64,64,64 --activation tanh --features joints-sin-cos --norm mean-metric");
    kef_test::expectUsageError(
        {"train", "--robot", "planar2", "--hidden", "64,64,64", "--steps", "1", "--init", "planar2", "--out", out},
        "--norm mean-metric; expected the same options here");
    kef_test::expectUsageError({"train", "--robot", "franka", "--hidden", "64,64,64", "--norm", "mean-metric",
                                "--steps", "1", "--init", "planar2", "--out", out},
                               "expected robot 'franka'");
    kef_test::expectUsageError(
        {"train", "--robot", "planar2", "--steps", "1", "--init", temp("no_such_model"), "--out", out},
        "no_such_model");
}

TEST(KefNeuralField, ShippedModelByNameGivesTheGeodesicJson)
{
    const std::string path = temp("geodesic.csv");
    const KefRun r = kefRun({"neural-field", "--model", "planar2", "--start", "-0.5,-0.8", "--goal", "2.5,2.0",
                             "--json", "--path-out", path});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex shape(
        R"(^\{"model": "[^"]*planar2.kefnn", "geodesic": \{"start": \[-0.5, -0.8\], "goal": \[2.5, 2\], "U": ([-0-9.e]+), "metric_length": ([-0-9.e]+), "straight_metric_length": ([-0-9.e]+), "points": ([0-9]+), "reached": true, "flow": "two-way", "from_goal": (true|false)\}\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, shape)) << r.out;
    const double U = std::stod(m[1]), metric = std::stod(m[2]), straight = std::stod(m[3]);
    EXPECT_NEAR(straight, 16.8497, 1e-3);
    EXPECT_LT(metric, straight);
    EXPECT_GT(U, 0.0);
    const auto file = ompl_kef::robots::readPathCsv(path, 2);
    EXPECT_EQ(file.points.size(), std::stoul(m[4]));
    EXPECT_NEAR(file.points.front()[0], -0.5, 1e-15);
    EXPECT_NEAR(file.points.back()[1], 2.0, 1e-15);
}

TEST(KefNeuralField, TwoWayFlowIsTheShorterOfTheOneWayFlows)
{
    // U is symmetric: the one-way flow from the goal of (b, a) is the other candidate of the two-way flow of (a, b).
    auto length = [](const std::vector<std::string> &args, const std::string &fromGoal)
    {
        const KefRun r = kefRun(args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("\"from_goal\": " + fromGoal), std::string::npos) << r.out;
        return kef_test::jsonNumber(r.out, "metric_length");
    };
    const std::vector<std::string> common = {"neural-field", "--model", "planar2", "--json"};
    auto with = [&](std::vector<std::string> extra)
    {
        std::vector<std::string> args = common;
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    };
    const double forward = length(with({"--start=-0.5,-0.8", "--goal=2.5,2.0", "--flow", "one-way"}), "false");
    const double backward = length(with({"--start=2.5,2.0", "--goal=-0.5,-0.8", "--flow", "one-way"}), "false");
    const double both = length(with({"--start=-0.5,-0.8", "--goal=2.5,2.0"}), backward < forward ? "true" : "false");
    EXPECT_NE(forward, backward);
    EXPECT_DOUBLE_EQ(both, std::min(forward, backward));
}

TEST(KefNeuralField, FieldWithModelIsTheNeuralField)
{
    const KefRun neural =
        kefRun({"neural-field", "--model", "planar2", "--start=-0.5,-0.8", "--goal=1.5,-2.0", "--json"});
    const KefRun field = kefRun({"field", "--model=planar2", "--start=-0.5,-0.8", "--goal=1.5,-2.0", "--json"});
    ASSERT_EQ(field.status, 0) << field.err;
    EXPECT_EQ(field.out, neural.out);
}

TEST(KefNeuralField, ModelNamesAreFoundUnderTheDataDirectoryOverride)
{
    // `--model NAME` looks in the same data folders as the robots: $OMPL_KEF_DATA_DIR first.
    const std::string dir = testing::TempDir() + "kef_model_override";
    ASSERT_EQ(std::system(("mkdir -p '" + dir + "/models'").c_str()), 0);
    {
        std::ifstream src(SHIPPED_PLANAR2, std::ios::binary);
        std::ofstream(dir + "/models/planar2_copy.kefnn", std::ios::binary) << src.rdbuf();
    }
    const std::vector<std::string> args = {"neural-field", "--model", "planar2_copy", "--start=-0.5,-0.8",
                                           "--goal",       "2.5,2.0", "--json"};
    ASSERT_EQ(setenv("OMPL_KEF_DATA_DIR", dir.c_str(), 1), 0);
    const KefRun found = kefRun(args);
    unsetenv("OMPL_KEF_DATA_DIR");
    EXPECT_EQ(found.status, 0) << found.err;
    EXPECT_NE(found.out.find("\"metric_length\""), std::string::npos) << found.out;
    const KefRun missing = kefRun(args);
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("planar2_copy"), std::string::npos) << missing.err;
}

TEST(KefNeuralField, BadInputs)
{
    kef_test::expectUsageError({"neural-field", "--model", "/nonexistent/m.kefnn", "--start", "0,0", "--goal", "1,1"},
                               "not found");
    // A path is one file: the error names it, not search-path guesses such as models//nonexistent/m.kefnn.kefnn.
    kef_test::expectUsageError({"neural-field", "--model", "/nonexistent/m.kefnn", "--start", "0,0", "--goal", "1,1"},
                               "no readable file at that path");
    kef_test::expectUsageError({"neural-field", "--model", SHIPPED_PLANAR2, "--start", "0,0,0", "--goal", "1,1"},
                               "--start: 3 values");
    kef_test::expectUsageError({"neural-field", "--model", SHIPPED_PLANAR2, "--start", "0,0", "--goal", "1,4"},
                               "--goal: outside the joint bounds");
    kef_test::expectUsageError({"neural-field", "--model", SHIPPED_PLANAR2, "--start", "0,0", "--goal", "1,x"},
                               "--goal");
    kef_test::expectUsageError(
        {"neural-field", "--model", SHIPPED_PLANAR2, "--start", "0,0", "--goal", "1,1", "--flow", "sideways"},
        "--flow: 'sideways'; expected one-way or two-way");
    const std::string foreign = temp("foreign.kefnn");
    std::ofstream(foreign) << "hello\n";
    kef_test::expectUsageError({"neural-field", "--model", foreign, "--start", "0,0", "--goal", "1,1"},
                               "not a kef neural model");
}

TEST(KefNeuralEval, PrintsOneJsonObjectOfFigures)
{
    const KefRun r = kefRun(
        {"neural-eval", "--model", "planar2", "--pairs", "3", "--residual-pairs", "50", "--segments", "16", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    for (const char *key : {"\"residual_median\": ", "\"u_rel_error_mean\": ", "\"u_gradient_cosine_median\": ",
                            "\"u_gradient_cosine_p5\": ", "\"u_gradient_error_median\": ", "\"u_gradient_error_p95\": ",
                            "\"flow_over_reference_median\": ", "\"flow_shorter_than_straight\": "})
    {
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
    }
    // The figures of the shipped planar2 model (measured: residual 0.0039, U error 0.85%, cosines 0.99976 and
    // 0.99965, gradient errors 0.023 / 0.026, flow 1.001 of the reference; 3 of 3 reached and shorter).
    const auto number = [&](const std::string &key) { return kef_test::jsonNumber(r.out, key); };
    EXPECT_LT(number("residual_median"), 0.02);
    EXPECT_GT(number("u_rel_error_mean"), 0.0);
    EXPECT_LT(number("u_rel_error_mean"), 0.03);
    EXPECT_GT(number("u_gradient_cosine_p5"), 0.999);
    EXPECT_LE(number("u_gradient_cosine_median"), 1.0);
    EXPECT_GT(number("u_gradient_error_median"), 0.0);
    EXPECT_LT(number("u_gradient_error_p95"), 0.1);
    EXPECT_NEAR(number("flow_over_reference_median"), 1.0, 0.02);
    EXPECT_EQ(number("flow_reached"), 3.0);
    EXPECT_EQ(number("flow_shorter_than_straight"), 3.0);
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--pairs", "-1"}, "--pairs");
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--flow", "both"}, "--flow: 'both'");
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--geodesic-pairs", "1.5"}, "--geodesic-pairs");
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--geodesic-pairs", "1", "--geodesic-margin", "4"},
                               "--geodesic-margin: larger than half the range of joint 0");
}

TEST(KefNeuralEval, CountsAndTheSeedAreIntegersEachNamedInItsOwnError)
{
    // Checked before the model is loaded: a model that does not exist is not reached.
    const std::vector<std::array<std::string, 3>> bad = {
        {"--seed", "-1", "--seed: expected an integer in 0..9007199254740991, got '-1'"},
        {"--seed", "1e20", "--seed: expected an integer in 0..9007199254740991, got '1e20'"},
        {"--seed", "1.5", "--seed: expected an integer in 0..9007199254740991, got '1.5'"},
        {"--seed", "9007199254740992", "--seed: expected an integer in 0..9007199254740991"},
        {"--pairs", "2.5", "--pairs: expected an integer in 0..1000000, got '2.5'"},
        {"--pairs", "2000000", "--pairs: expected an integer in 0..1000000"},
        {"--residual-pairs", "2.5", "--residual-pairs: expected an integer in 1..100000000, got '2.5'"},
        {"--residual-pairs", "0", "--residual-pairs: expected an integer in 1..100000000"},
        {"--segments", "2.5", "--segments: expected an integer in 2..4096, got '2.5'"},
        {"--segments", "1", "--segments: expected an integer in 2..4096"},
        {"--fm-sources", "0.5", "--fm-sources: expected an integer in 0..10000"},
        {"--fm-targets", "1.5", "--fm-targets: expected an integer in 1..1000000"},
        {"--fm-grid", "101.5", "--fm-grid: expected an integer in 11..4001"},
        {"--margin", "-0.1", "--margin -0.1: expected a number >= 0 (rad)"},
        {"--geodesic-margin", "-1", "--geodesic-margin -1: expected a number >= 0 (rad)"},
    };
    for (const auto &[option, value, needle] : bad)
    {
        kef_test::expectUsageError({"neural-eval", "--model", temp("no_such_model.kefnn"), option, value}, needle);
    }
    // Each error names its own option only.
    const KefRun segments = kefRun({"neural-eval", "--model", "planar2", "--segments", "2.5"});
    EXPECT_EQ(segments.status, 2);
    EXPECT_EQ(segments.err.find("--pairs"), std::string::npos) << segments.err;
    EXPECT_EQ(segments.err.find("--margin"), std::string::npos) << segments.err;
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--margin", "4"},
                               "--margin: larger than half the range of joint 0");
}

TEST(KefNeuralEval, ScoresTheGradientAgainstTheDiscreteGeodesicsDirection)
{
    // The shipped planar2 field points along its geodesics (300 pairs: cosine median 0.99988, error 0.017); a
    // field trained for 20 steps does not.
    auto figures = [](const std::string &model)
    {
        const KefRun r = kefRun({"neural-eval", "--model", model, "--pairs", "40", "--residual-pairs", "1", "--json"});
        EXPECT_EQ(r.status, 0) << r.err;
        return std::make_pair(kef_test::jsonNumber(r.out, "u_gradient_cosine_median"),
                              kef_test::jsonNumber(r.out, "u_gradient_error_median"));
    };
    const auto [shippedCosine, shippedError] = figures("planar2");
    EXPECT_GT(shippedCosine, 0.999);
    EXPECT_LT(shippedError, 0.05);
    const std::string rough = temp("rough.kefnn");
    ASSERT_EQ(kefRun({"train", "--robot", "planar2", "--steps", "20", "--batch", "16", "--hidden", "8", "--seed", "3",
                      "--threads", "1", "--quiet", "--out", rough})
                  .status,
              0);
    const auto [roughCosine, roughError] = figures(rough);
    EXPECT_LT(roughCosine, 0.99);
    EXPECT_GT(roughError, 5 * shippedError);
}

TEST(KefNeuralEval, GeodesicPairsScoreTheFlowAgainstTheStraightLineAndTheDiscreteGeodesic)
{
    const KefRun r = kefRun({"neural-eval", "--model", "planar2", "--pairs", "0", "--residual-pairs", "10",
                             "--geodesic-pairs", "4", "--quiet", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    // Without --quiet, progress on the process's stderr (not a terminal here): one plain line per pair (a tenth
    // of 4), no '\r'; stdout unchanged up to the timing.
    testing::internal::CaptureStderr();
    const KefRun loud = kefRun({"neural-eval", "--model", "planar2", "--pairs", "0", "--residual-pairs", "10",
                                "--geodesic-pairs", "4", "--json"});
    const std::string progress = testing::internal::GetCapturedStderr();
    ASSERT_EQ(loud.status, 0) << loud.err;
    EXPECT_EQ(progress, "geodesic pairs 1/4\ngeodesic pairs 2/4\ngeodesic pairs 3/4\ngeodesic pairs 4/4\n");
    EXPECT_EQ(loud.out.substr(0, loud.out.find("\"seconds\"")), r.out.substr(0, r.out.find("\"seconds\"")));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m,
                                  std::regex(R"("geodesic_pairs": 4, "geodesic_margin": 0.2, "geodesic_flow_reached": )"
                                             R"(([0-9]+), "geodesic_flow_shorter_than_straight": ([0-9]+), )"
                                             R"("geodesic_flow_over_straight_median": ([0-9.e+-]+), .*)"
                                             R"("geodesic_flow_over_reference_median": ([0-9.e+-]+), .*)"
                                             R"("geodesic_reference_over_straight_median": ([0-9.e+-]+), )")))
        << r.out;
    EXPECT_EQ(std::stoi(m[1]), 4);
    EXPECT_LE(std::stoi(m[2]), 4);
    // Invariants: the reference is the shorter of two minimisations that never lengthen their start paths, one of
    // them the straight line; the flow can be no shorter than a locally optimal geodesic by more than the
    // discretisation error.
    EXPECT_LE(std::stod(m[5]), 1.0 + 1e-12);
    EXPECT_GT(std::stod(m[4]), 0.999);
    EXPECT_LT(std::stod(m[4]), 1.05);  // the shipped planar2 model's flow is near the geodesic
    EXPECT_LT(std::stod(m[3]), 1.0);
}

TEST(KefNeuralEval, ResidualStepsScoreTheResidualByPairDistance)
{
    const KefRun r = kefRun({"neural-eval", "--model", "planar2", "--pairs", "0", "--residual-pairs", "400",
                             "--residual-steps", "0.05,1,2", "--quiet", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    const std::string number = "([0-9.e+-]+)";
    ASSERT_TRUE(
        std::regex_search(r.out, m,
                          std::regex(R"("residual_steps": \[0.05, 1, 2\], "residual_by_step_median": \[)" + number +
                                     ", " + number + ", " + number + R"(\], "residual_by_step_p95": \[)" + number +
                                     ", " + number + ", " + number + R"(\])")))
        << r.out;
    for (int k = 1; k <= 6; ++k)
    {
        EXPECT_GE(std::stod(m[k]), 0.0) << k;
        EXPECT_LE(std::stod(m[k]), std::stod(m[k <= 3 ? k + 3 : k])) << "median above p95 at " << k;
    }
    EXPECT_LT(std::stod(m[2]), 0.02);  // the shipped planar2 model, pairs 1 rad apart
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--residual-steps", "0.1,-1"}, "--residual-steps");
    kef_test::expectUsageError(
        {"neural-eval", "--model", "planar2", "--residual-pairs", "5", "--residual-steps", "100"},
        "--residual-steps: no pair 100");
}

TEST(KefNeuralEval, FastMarchingSourcesScoreUAgainstTheGridField)
{
    // Two sources x 20 targets on a coarse grid: the shipped planar2 model is within a few per cent of fast
    // marching on average (the grid's own error at 101^2 is about 0.1%); a 7-joint robot is refused.
    const KefRun r = kefRun({"neural-eval", "--model", "planar2", "--pairs", "0", "--residual-pairs", "10",
                             "--fm-sources", "2", "--fm-targets", "20", "--fm-grid", "101", "--quiet", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(r.out, m, std::regex(R"("fm_pairs": ([0-9]+), "u_fm_rel_error_mean": ([0-9.e+-]+), )")))
        << r.out;
    EXPECT_EQ(std::stoi(m[1]), 40);
    EXPECT_GT(std::stod(m[2]), 0.0);
    EXPECT_LT(std::stod(m[2]), 0.05);
    kef_test::expectUsageError({"neural-eval", "--model", "planar2", "--fm-sources", "1", "--fm-grid", "5"},
                               "--fm-grid");
    kef_test::expectUsageError({"neural-eval", "--model", "franka", "--pairs", "0", "--fm-sources", "1"},
                               "fast marching needs 2 or 3 joints");
}

TEST(KefNeuralField, UnknownQueryKernelsAreAOneLineError)
{
    // OMPL_KEF_KERNELS is read once per process: the real binary, with the variable set.
    const std::string exe = OMPL_KEF_KEF_EXECUTABLE;
    const std::string err = testing::TempDir() + "kernels_err.txt";
    const int status = std::system(("OMPL_KEF_KERNELS=bogus " + exe +
                                    " field --model planar2 --start=-0.5,-0.8 --goal 2.5,2.0 > /dev/null 2> " + err)
                                       .c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::ifstream in(err);
    std::string line;
    std::getline(in, line);
    EXPECT_NE(line.find("OMPL_KEF_KERNELS 'bogus': unknown; expected avx512, avx2 or portable"), std::string::npos)
        << line;
    EXPECT_EQ(std::system(("OMPL_KEF_KERNELS=portable " + exe +
                           " field --model planar2 --start=-0.5,-0.8 --goal 2.5,2.0 --json > /dev/null")
                              .c_str()),
              0);
}

TEST(KefTrain, SceneSpeedModelOptionsAreCheckedAndRecorded)
{
    // kef train --scene: a speed model from the clearance to the scene's obstacles; its options are refused
    // without it, a speed floor outside (0, 1] and the anchors' plain-metric directions are refused with it, and
    // the model records the scene in the command that reproduces it.
    const std::string scene = std::string(OMPL_KEF_SOURCE_DIR) + "/benchmarks/scenes/planar2_obstacles.yaml";
    const std::vector<std::string> tiny = {"train", "--robot", "planar2", "--steps",
                                           "3",     "--batch", "8",       "--hidden",
                                           "4",     "--quiet", "--out",   temp("tiny_scene.kefnn")};
    const auto with = [&](std::vector<std::string> extra)
    {
        std::vector<std::string> a = tiny;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    kef_test::expectUsageError(with({"--clearance-max", "0.2"}), "--clearance-max: shapes the speed model of --scene");
    kef_test::expectUsageError(with({"--speed-min", "0.5"}), "--speed-min: shapes the speed model of --scene");
    kef_test::expectUsageError(with({"--scene", scene, "--speed-min", "0"}), "--speed-min");
    kef_test::expectUsageError(with({"--scene", scene, "--speed-min", "1.5"}), "--speed-min");
    kef_test::expectUsageError(with({"--scene", scene, "--clearance-max", "-1"}), "--clearance-max");
    kef_test::expectUsageError(with({"--scene", scene, "--anchors", "2", "--anchor-gradient-weight", "1"}),
                               "--anchor-gradient-weight");
    kef_test::expectUsageError(with({"--scene", temp("no_such_scene.yaml")}), "--scene");
    const KefRun r = kefRun(with({"--scene", scene, "--clearance-max", "0.3", "--speed-min", "0.1"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string command =
        ompl_kef::catalogue::loadNeuralModel(temp("tiny_scene.kefnn"), "planar2").meta.at("command");
    EXPECT_NE(command.find("--scene"), std::string::npos) << command;
    EXPECT_NE(command.find("planar2_obstacles.yaml --clearance-max 0.3 --speed-min 0.1"), std::string::npos) << command;
}
