/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The midpoint pair distance |q1 - q2|_{M((q1 + q2) / 2)} of the neural field: its gradients, the training
// losses' parameter gradients through it, its limit on the diagonal, and its model files (format version 3).

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "ParameterGradientCheck.h"
#include "RandomNetwork.h"

using namespace ompl_kef;
using namespace ompl_kef::field;
using namespace ompl_kef::neural;

namespace
{
    /** A field of \p robot with the midpoint pair distance (the robot's own bounds). */
    ompl_kef::neural::NeuralEnergyField midpointField(const robots::RobotModelConstPtr &robot,
                                                      ompl_kef::neural::EikonalNetwork net, double scale = 1.0)
    {
        return ompl_kef::neural::NeuralEnergyField(robot->name(), robot->lowerBounds(), robot->upperBounds(),
                                                   std::move(net), scale, robot);
    }

    Eigen::VectorXd randomConfiguration(const robots::RobotModel &robot, ompl_kef::util::SplitMix64 &rng,
                                        double margin = 0.0)
    {
        Eigen::VectorXd q(robot.dimension());
        for (unsigned int i = 0; i < robot.dimension(); ++i)
        {
            const double lo = robot.lowerBounds()[i] + margin, hi = robot.upperBounds()[i] - margin;
            q[i] = lo + rng.uniform() * (hi - lo);
        }
        return q;
    }
}  // namespace

TEST(MidpointMetric, ValueIsSymmetricAndGradientsMatchFiniteDifferences)
{
    for (const char *name : {"planar2", "franka"})
    {
        const auto robot = catalogue::loadRobot(name);
        const unsigned int n = robot->dimension();
        const ompl_kef::neural::NeuralEnergyField field =
            midpointField(robot, kef_test::randomNetwork(n, {9, 7}, 5, 0.5), 1.2);
        EXPECT_TRUE(field.midpointMetric());
        EXPECT_FALSE(field.euclideanNorm());
        auto data = robot->createData();
        ompl_kef::util::SplitMix64 rng(3);
        for (int trial = 0; trial < 8; ++trial)
        {
            const Eigen::VectorXd a = randomConfiguration(*robot, rng, 0.01),
                                  b = randomConfiguration(*robot, rng, 0.01);
            const double U = field.value(a, b);
            EXPECT_DOUBLE_EQ(U, field.value(b, a)) << name;
            EXPECT_EQ(field.value(a, a), 0.0);
            // The distance factor is the straight segment's midpoint length.
            const Eigen::VectorXd d = a - b;
            const Eigen::MatrixXd M = robots::computeMassMatrix(*robot, *data, 0.5 * (a + b));
            EXPECT_NEAR(field.pairDistance(a.data(), b.data(), nullptr), std::sqrt(d.dot(M * d)), 1e-12);
            Eigen::VectorXd g1(n), g2(n), gv(n);
            EXPECT_DOUBLE_EQ(field.evaluate(a, b, g1, g2), U);
            EXPECT_DOUBLE_EQ(field.valueAndGradient(a, b, gv), U);
            EXPECT_EQ((gv - g1).norm(), 0.0);
            const double h = 1e-6;
            for (unsigned int i = 0; i < n; ++i)
            {
                Eigen::VectorXd ap = a, am = a, bp = b, bm = b;
                ap[i] += h;
                am[i] -= h;
                bp[i] += h;
                bm[i] -= h;
                EXPECT_NEAR(g1[i], (field.value(ap, b) - field.value(am, b)) / (2 * h), 2e-7 * (1 + std::abs(g1[i])))
                    << name << " joint " << i;
                EXPECT_NEAR(g2[i], (field.value(a, bp) - field.value(a, bm)) / (2 * h), 2e-7 * (1 + std::abs(g2[i])))
                    << name << " joint " << i;
            }
        }
        // Batched queries evaluate the same pair distance.
        Eigen::MatrixXd q1(n, 5), q2(n, 5), g(n, 5);
        for (int k = 0; k < 5; ++k)
        {
            q1.col(k) = randomConfiguration(*robot, rng);
            q2.col(k) = randomConfiguration(*robot, rng);
        }
        auto ws = field.createBatchWorkspace(4);
        Eigen::VectorXd values(5), g1(n);
        field.gradientBatch(q1, q2, values, g, ws);
        for (int k = 0; k < 5; ++k)
        {
            EXPECT_EQ(field.valueAndGradient(q1.col(k), q2.col(k), g1), values[k]);
            EXPECT_EQ((g1 - g.col(k)).norm(), 0.0);
        }
    }
}

TEST(MidpointMetric, TrainingLossGradientsMatchFiniteDifferences)
{
    const auto robot = catalogue::loadRobot("planar2");
    ompl_kef::neural::NeuralEnergyField field = midpointField(robot, kef_test::randomNetwork(2, {7, 5}, 11, 0.5));
    ompl_kef::util::SplitMix64 rng(13);
    Eigen::MatrixXd q1(2, 10), q2(2, 10), target(2, 10);
    Eigen::VectorXd d(10);
    for (int k = 0; k < 10; ++k)
    {
        q1.col(k) = randomConfiguration(*robot, rng);
        q2.col(k) = randomConfiguration(*robot, rng);
        target.col(k) = Eigen::Vector2d(2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0);
        d[k] = 1.0 + 5.0 * rng.uniform();
    }
    Eigen::VectorXd grad;
    ompl_kef::neural::eikonalLoss(field, *robot, q1, q2, &grad, 1);
    kef_test::expectParameterGradient(field, grad,
                                      [&] { return ompl_kef::neural::eikonalLoss(field, *robot, q1, q2, nullptr, 1); });
    ompl_kef::neural::anchorLoss(field, q1, q2, d, &grad);
    kef_test::expectParameterGradient(field, grad,
                                      [&] { return ompl_kef::neural::anchorLoss(field, q1, q2, d, nullptr); });
    ompl_kef::neural::anchorGradientLoss(field, *robot, q1, q2, target, &grad);
    kef_test::expectParameterGradient(
        field, grad, [&] { return ompl_kef::neural::anchorGradientLoss(field, *robot, q1, q2, target, nullptr); });
}

TEST(MidpointMetric, SolvesTheEikonalEquationOnTheDiagonalWhereAConstantMetricCannot)
{
    // A network whose softplus is 1 everywhere (zero weights, output bias log(e - 1)): U is the pair distance
    // itself. Pairs 1e-5 apart on the Franka: the midpoint distance meets ||grad U||_{M^-1} = 1 to O(|dq|), the
    // mean mass matrix misses it wherever M(q) is not a multiple of it.
    const auto robot = catalogue::loadRobot("franka");
    ompl_kef::neural::NetworkArchitecture arch;
    arch.joints = 7;
    arch.hidden = {8};
    ompl_kef::neural::EikonalNetwork net(arch);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(arch.parameterCount()));
    theta[theta.size() - 1] = std::log(std::exp(1.0) - 1.0);
    net.setParameters(theta);
    const ompl_kef::neural::NeuralEnergyField midpoint = midpointField(robot, net);
    const ompl_kef::neural::NeuralEnergyField mean(robot->name(), robot->lowerBounds(), robot->upperBounds(), net, 1.0,
                                                   ompl_kef::neural::meanMassMatrix(*robot));
    ompl_kef::util::SplitMix64 rng(7);
    Eigen::MatrixXd q1(7, 200), q2(7, 200);
    for (int k = 0; k < 200; ++k)
    {
        q1.col(k) = randomConfiguration(*robot, rng, 1e-3);
        Eigen::VectorXd u(7);
        for (int i = 0; i < 7; ++i)
        {
            u[i] = 2.0 * rng.uniform() - 1.0;
        }
        q2.col(k) = q1.col(k) + 1e-5 * u.normalized();
    }
    const Eigen::VectorXd rMid = ompl_kef::neural::eikonalResiduals(midpoint, *robot, q1, q2);
    const Eigen::VectorXd rMean = ompl_kef::neural::eikonalResiduals(mean, *robot, q1, q2);
    EXPECT_LT(rMid.maxCoeff(), 1e-4);
    EXPECT_GT(rMean.maxCoeff(), 0.5);  // the Franka's metric is far from constant
}

TEST(MidpointMetric, ModelFilesRoundTripAndNeedTheirRobot)
{
    const auto robot = catalogue::loadRobot("planar2");
    const ompl_kef::neural::NeuralEnergyField field =
        midpointField(robot, kef_test::randomNetwork(2, {6}, 2, 0.5), 1.1);
    const std::string path = testing::TempDir() + "midpoint_model.kefnn";
    ompl_kef::neural::saveNeuralModel(field, path, {{"seed", "1"}});
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "kef-neural-model 3");
    const Eigen::Vector2d a(0.3, -1.2), b(-2.0, 2.2);
    const ompl_kef::neural::NeuralModel byName =
        ompl_kef::catalogue::loadNeuralModel(path);  // planar2 comes from the robot library
    ASSERT_TRUE(byName.field->midpointMetric());
    EXPECT_EQ(byName.field->value(a, b), field.value(a, b));
    const ompl_kef::neural::NeuralModel passed = ompl_kef::catalogue::loadNeuralModel(path, "planar2", robot);
    EXPECT_EQ(passed.field->metricRobot(), robot);
    EXPECT_EQ(passed.field->value(a, b), field.value(a, b));
    // The robot passed must be the file's.
    try
    {
        ompl_kef::catalogue::loadNeuralModel(path, "", catalogue::loadRobot("franka"));
        ADD_FAILURE() << "a franka robot for a planar2 model was accepted";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("the robot passed for its metric is 'franka'"), std::string::npos)
            << e.what();
    }
    // A midpoint model of a robot the library does not know (its name re-stamped with a valid checksum).
    std::ifstream whole(path);
    std::stringstream text;
    text << whole.rdbuf();
    std::string body = text.str();
    body = body.substr(0, body.rfind("checksum "));
    body.replace(body.find("robot planar2"), 13, "robot nowhere");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ompl_kef::neural::fnv1a64(body)));
    const std::string unknown = testing::TempDir() + "midpoint_unknown.kefnn";
    std::ofstream(unknown) << body << "checksum " << hex << "\n";
    try
    {
        ompl_kef::catalogue::loadNeuralModel(unknown);
        ADD_FAILURE() << "a midpoint model of an unknown robot loaded";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("uses the mass matrix of robot 'nowhere'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(
        ompl_kef::neural::NeuralEnergyField("planar2", robot->lowerBounds(), robot->upperBounds(),
                                            kef_test::randomNetwork(2, {6}, 2, 0.5), 1.0, robots::RobotModelConstPtr()),
        ompl_kef::util::Exception);
    EXPECT_THROW(midpointField(catalogue::loadRobot("franka"), kef_test::randomNetwork(2, {6}, 2, 0.5)),
                 ompl_kef::util::Exception);
}
