/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace ompl_kef;
using namespace ompl_kef::field;
using namespace ompl_kef::neural;

namespace
{
    std::shared_ptr<ompl_kef::neural::NeuralEnergyField> sampleField()
    {
        ompl_kef::neural::NetworkArchitecture arch;
        arch.joints = 3;
        arch.hidden = {6, 4, 5};
        arch.activation = ompl_kef::neural::Activation::SILU;
        ompl_kef::neural::EikonalNetwork net(arch);
        net.initialise(77);
        Eigen::VectorXd theta = net.parameters();
        theta[theta.size() - 1] = 0.123456789012345678;
        net.setParameters(theta);
        return std::make_shared<ompl_kef::neural::NeuralEnergyField>("robot3", Eigen::Vector3d(-1, -2, -3),
                                                                     Eigen::Vector3d(1, 2, 0.5), net, 1.0 / 3.0);
    }

    std::string tempPath(const std::string &name)
    {
        return testing::TempDir() + "neural_model_" + name;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    void writeAll(const std::string &path, const std::string &text)
    {
        std::ofstream(path, std::ios::binary) << text;
    }

    /** Expects loading \p path to throw an ompl_kef::util::Exception whose message names the file and holds
        \p needle. */
    void expectLoadError(const std::string &path, const std::string &needle, const std::string &robot = "")
    {
        try
        {
            ompl_kef::catalogue::loadNeuralModel(path, robot);
            ADD_FAILURE() << "no error for " << path;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find(path), std::string::npos) << what;
            EXPECT_NE(what.find(needle), std::string::npos) << what;
        }
    }
}  // namespace

TEST(NeuralModelFile, RoundTripIsExact)
{
    const auto field = sampleField();
    const std::string path = tempPath("roundtrip.kefnn");
    ompl_kef::neural::saveNeuralModel(*field, path, {{"command", "kef train --robot robot3 --steps 5"}, {"seed", "7"}});
    const ompl_kef::neural::NeuralModel model = ompl_kef::catalogue::loadNeuralModel(path, "robot3");
    EXPECT_EQ(model.field->robotName(), "robot3");
    EXPECT_EQ(model.field->dimension(), 3u);
    EXPECT_EQ(model.field->network().architecture().hidden, (std::vector<unsigned int>{6, 4, 5}));
    EXPECT_EQ(model.field->network().architecture().activation, ompl_kef::neural::Activation::SILU);
    EXPECT_EQ((model.field->network().parameters() - field->network().parameters()).norm(), 0.0);
    EXPECT_EQ(model.field->outputScale(), field->outputScale());
    EXPECT_EQ(model.field->lowerBounds(), field->lowerBounds());
    EXPECT_EQ(model.meta.at("command"), "kef train --robot robot3 --steps 5");
    EXPECT_EQ(model.meta.at("seed"), "7");
    const Eigen::Vector3d a(0.1, -0.5, 0.2), b(-0.7, 1.5, -2.0);
    EXPECT_EQ(model.field->value(a, b), field->value(a, b));
}

TEST(NeuralModelFile, ClearErrorsForOtherRobotTruncatedCorruptFutureAndForeignFiles)
{
    const auto field = sampleField();
    const std::string good = tempPath("good.kefnn");
    ompl_kef::neural::saveNeuralModel(*field, good);
    const std::string text = readAll(good);

    expectLoadError(good, "robot 'robot3', expected robot 'franka'", "franka");

    const std::string truncated = tempPath("truncated.kefnn");
    writeAll(truncated, text.substr(0, text.size() / 2));
    expectLoadError(truncated, "truncated");

    const std::string corrupt = tempPath("corrupt.kefnn");
    std::string flipped = text;
    const std::size_t at = flipped.find("parameters");
    flipped[flipped.find('\n', at) + 3] ^= 0x01;  // one bit of a weight
    writeAll(corrupt, flipped);
    expectLoadError(corrupt, "checksum mismatch");

    const std::string future = tempPath("future.kefnn");
    std::string newer = text;
    newer.replace(0, newer.find('\n'),
                  "kef-neural-model " + std::to_string(ompl_kef::neural::NEURAL_MODEL_FORMAT_VERSION + 1));
    writeAll(future, newer);
    expectLoadError(future, "format version " + std::to_string(ompl_kef::neural::NEURAL_MODEL_FORMAT_VERSION + 1) +
                                " is newer than this build reads (" +
                                std::to_string(ompl_kef::neural::NEURAL_MODEL_FORMAT_VERSION) + ")");

    const std::string foreign = tempPath("foreign.kefnn");
    writeAll(foreign, "q1,q2\n0,0\n");
    expectLoadError(foreign, "not a kef neural model");

    expectLoadError(tempPath("missing.kefnn"), "cannot be opened");
    expectLoadError(testing::TempDir(), "is a directory; expected a kef neural model file");  // "not a kef model"
    // A structurally wrong file with a valid checksum (hand-edited, then re-stamped).
    std::string body = text.substr(0, text.rfind("checksum "));
    body.replace(body.find("hidden 6 4 5"), 12, "hidden 6 4 7");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ompl_kef::neural::fnv1a64(body)));
    const std::string restamped = tempPath("restamped.kefnn");
    writeAll(restamped, body + "checksum " + hex + "\n");
    expectLoadError(restamped, "parameter count does not match the architecture");
}

TEST(NeuralModelFile, HandEditedFilesWithAValidChecksumAreRefusedNamingTheFile)
{
    // Each body is edited, then stamped with its own (valid) checksum: what the loader refuses is the content.
    const auto field = sampleField();
    const std::string good = tempPath("edit_base.kefnn");
    ompl_kef::neural::saveNeuralModel(*field, good);
    const std::string text = readAll(good);
    const std::string body = text.substr(0, text.rfind("checksum "));
    auto stamped = [](const std::string &b)
    {
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ompl_kef::neural::fnv1a64(b)));
        return b + "checksum " + hex + "\n";
    };
    auto edited = [&](const std::string &name, const std::string &from, const std::string &to)
    {
        std::string b = body;
        const std::size_t at = b.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        b.replace(at, from.size(), to);
        const std::string path = tempPath(name);
        writeAll(path, stamped(b));
        return path;
    };
    // A count past 2^32 is out of range, never cut down to a valid one (4294967299 -> 3 joints).
    expectLoadError(edited("huge_joints.kefnn", "joints 3", "joints 4294967299"), "out of range");
    expectLoadError(edited("huge_width.kefnn", "hidden 6 4 5", "hidden 6 4294967300 5"), "out of range");
    // Errors of the architecture and field checks name the file too.
    expectLoadError(edited("bad_activation.kefnn", "activation silu", "activation relu"), "activation 'relu'");
    expectLoadError(edited("zero_width.kefnn", "hidden 6 4 5", "hidden 6 0 5"), "hidden width 0");
    expectLoadError(edited("zero_scale.kefnn", "output_scale 0.3333333333333333", "output_scale 0"), "output scale");
    // Lines after the parameters, content after the checksum line, a line of a later version.
    {
        const std::string path = tempPath("extra_line.kefnn");
        writeAll(path, stamped(body + "0.5\n"));
        expectLoadError(path, "unexpected line after the");
    }
    {
        const std::string path = tempPath("after_checksum.kefnn");
        writeAll(path, text + "trailing\n");
        expectLoadError(path, "content after the checksum line");
    }
    expectLoadError(edited("v1_pair_distance.kefnn", "parameters ", "pair_distance midpoint-metric\nparameters "),
                    "expected version 3 or later");
    // The file as saved still loads.
    EXPECT_NO_THROW(ompl_kef::catalogue::loadNeuralModel(good));
}

TEST(NeuralModelFile, SavingARobotNameThatCannotBeReadBackIsRefused)
{
    const auto field = sampleField();
    const ompl_kef::neural::NeuralEnergyField spaced("my robot", field->lowerBounds(), field->upperBounds(),
                                                     field->network(), field->outputScale());
    EXPECT_THROW(ompl_kef::neural::saveNeuralModel(spaced, tempPath("spaced.kefnn")), ompl_kef::util::Exception);
    const ompl_kef::neural::NeuralEnergyField empty("", field->lowerBounds(), field->upperBounds(), field->network(),
                                                    field->outputScale());
    EXPECT_THROW(ompl_kef::neural::saveNeuralModel(empty, tempPath("empty.kefnn")), ompl_kef::util::Exception);
}

TEST(NeuralModelFile, ResolvesNamesInSearchDirectories)
{
    const auto field = sampleField();
    ompl_kef::neural::saveNeuralModel(*field, testing::TempDir() + "named_model.kefnn");
    EXPECT_EQ(ompl_kef::catalogue::resolveNeuralModelPath("named_model", {"/nonexistent", testing::TempDir()}),
              testing::TempDir() + "/named_model.kefnn");
    EXPECT_THROW(ompl_kef::catalogue::resolveNeuralModelPath("no_such_model", {testing::TempDir()}),
                 ompl_kef::util::Exception);
}

TEST(NeuralModelFile, NormMetricRoundTripsInVersion2AndEuclideanModelsStayVersion1)
{
    const auto euclidean = sampleField();
    Eigen::Matrix3d A;
    A << 2.0, 0.3, -0.1, 0.3, 0.7, 0.05, -0.1, 0.05, 0.0123456789012345;
    const auto metric = std::make_shared<ompl_kef::neural::NeuralEnergyField>(
        "robot3", euclidean->lowerBounds(), euclidean->upperBounds(), euclidean->network(), 1.0, A);
    EXPECT_FALSE(metric->euclideanNorm());
    EXPECT_TRUE(euclidean->euclideanNorm());
    const std::string p1 = tempPath("euclidean.kefnn"), p2 = tempPath("metric.kefnn");
    ompl_kef::neural::saveNeuralModel(*euclidean, p1, {});
    ompl_kef::neural::saveNeuralModel(*metric, p2, {});
    EXPECT_EQ(readAll(p1).rfind("kef-neural-model 1\n", 0), 0u);
    EXPECT_EQ(readAll(p1).find("norm_metric"), std::string::npos);
    EXPECT_EQ(readAll(p2).rfind("kef-neural-model 2\n", 0), 0u);
    const ompl_kef::neural::NeuralModel model = ompl_kef::catalogue::loadNeuralModel(p2, "robot3");
    EXPECT_FALSE(model.field->euclideanNorm());
    EXPECT_EQ((model.field->normMetric() - A).norm(), 0.0);
    const Eigen::Vector3d a(0.1, -0.5, 0.2), b(-0.7, 1.5, -2.0);
    EXPECT_EQ(model.field->value(a, b), metric->value(a, b));
    EXPECT_NE(metric->value(a, b), euclidean->value(a, b));

    // A norm_metric line of the wrong size is named.
    std::string text = readAll(p2);
    const std::size_t at = text.find("norm_metric");
    text.replace(at, text.find('\n', at) - at, "norm_metric 1 0 0 1");
    const std::size_t sum = text.rfind("\nchecksum ");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(ompl_kef::neural::fnv1a64(text.substr(0, sum + 1))));
    text = text.substr(0, sum + 1) + "checksum " + hex + "\n";
    const std::string bad = tempPath("badmetric.kefnn");
    writeAll(bad, text);
    expectLoadError(bad, "'norm_metric' has 4 values; expected 9");
}
