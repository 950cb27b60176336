/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Eigenvalues>
#include <ompl_kef/robots/PlanarArm.hxx>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "RobotTestSupport.h"

using ompl_kef::robots::PlanarArm;
using ompl_kef::robots::PlanarLink;

namespace
{
    /** A 4-link arm with distributed masses and link inertias, to exercise every term of the model. */
    std::shared_ptr<PlanarArm> makeFourLinkArm()
    {
        std::vector<PlanarLink> links = {
            {1.0, 2.0, 0.4, 0.1}, {0.8, 1.5, 0.5, 0.05}, {0.6, 0.7, 0.6, 0.0}, {0.3, 0.4, 0.1, 0.02}};
        const Eigen::VectorXd lower = Eigen::VectorXd::Constant(4, -3.0);
        const Eigen::VectorXd upper = Eigen::VectorXd::Constant(4, 3.0);
        return std::make_shared<PlanarArm>("general4", links, lower, upper);
    }
}  // namespace

TEST(PlanarArm, Planar2MatchesPaperClosedForm)
{
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    ASSERT_EQ(robot->dimension(), 2u);
    EXPECT_NEAR(robot->lowerBounds()[0], -M_PI, 1e-15);
    EXPECT_NEAR(robot->upperBounds()[1], M_PI, 1e-15);
    auto data = robot->createData();
    std::mt19937 rng(1);
    for (int trial = 0; trial < 200; ++trial)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*robot, rng);
        const Eigen::MatrixXd &M = ompl_kef::robots::computeMassMatrix(*robot, *data, q);
        const double c = std::cos(q[1]);
        EXPECT_NEAR(M(0, 0), 12.0 + 8.0 * c, 1e-12);
        EXPECT_NEAR(M(0, 1), 4.0 + 4.0 * c, 1e-12);
        EXPECT_NEAR(M(1, 0), 4.0 + 4.0 * c, 1e-12);
        EXPECT_NEAR(M(1, 1), 4.0, 1e-12);
    }
}

TEST(PlanarArm, MassMatrixIsSymmetricPositiveDefinite)
{
    for (const auto &robot : {std::shared_ptr<const ompl_kef::robots::RobotModel>(ompl_kef::catalogue::paper2LinkArm()),
                              std::shared_ptr<const ompl_kef::robots::RobotModel>(makeFourLinkArm())})
    {
        auto data = robot->createData();
        std::mt19937 rng(2);
        for (int trial = 0; trial < 500; ++trial)
        {
            const Eigen::VectorXd q = kef_test::randomConfiguration(*robot, rng);
            const Eigen::MatrixXd M = ompl_kef::robots::computeMassMatrix(*robot, *data, q);
            EXPECT_LT((M - M.transpose()).norm(), 1e-14) << robot->name();
            const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
            EXPECT_GT(eig.minCoeff(), 1e-9) << robot->name() << " at q = " << q.transpose();
        }
    }
}

TEST(PlanarArm, DerivativesMatchCentralDifferences)
{
    for (const auto &robot : {std::shared_ptr<const ompl_kef::robots::RobotModel>(ompl_kef::catalogue::paper2LinkArm()),
                              std::shared_ptr<const ompl_kef::robots::RobotModel>(makeFourLinkArm())})
    {
        auto data = robot->createData();
        auto probe = robot->createData();
        std::mt19937 rng(3);
        const double h = 1e-6;
        for (int trial = 0; trial < 100; ++trial)
        {
            const Eigen::VectorXd q = kef_test::randomConfiguration(*robot, rng);
            const std::vector<Eigen::MatrixXd> dM = ompl_kef::robots::computeMassMatrixDerivatives(*robot, *data, q);
            // computeMassMatrixDerivatives also fills M, to the bit as computeMassMatrix does (the same sums in
            // the same order, in one pass with the derivatives).
            EXPECT_TRUE(data->M == ompl_kef::robots::computeMassMatrix(*robot, *probe, q)) << robot->name();
            for (unsigned int k = 0; k < robot->dimension(); ++k)
            {
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                const Eigen::MatrixXd Mp = ompl_kef::robots::computeMassMatrix(*robot, *probe, qp);
                const Eigen::MatrixXd Mm = ompl_kef::robots::computeMassMatrix(*robot, *probe, qm);
                const Eigen::MatrixXd fd = (Mp - Mm) / (2.0 * h);
                EXPECT_LT((dM[k] - fd).cwiseAbs().maxCoeff(), 1e-7) << robot->name() << " k = " << k;
            }
        }
    }
}

TEST(PlanarArm, DerivativesMatchAutomaticDifferentiation)
{
    using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
    const auto robot = makeFourLinkArm();
    auto data = robot->createData();
    std::mt19937 rng(4);
    const auto n = static_cast<Eigen::Index>(robot->dimension());
    for (int trial = 0; trial < 20; ++trial)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*robot, rng);
        Eigen::Matrix<AD, Eigen::Dynamic, 1> qa(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            qa[i] = AD(q[i], n, i);
        }
        const Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic> Ma = robot->massMatrixT<AD>(qa);
        const auto &dM = ompl_kef::robots::computeMassMatrixDerivatives(*robot, *data, q);
        for (Eigen::Index a = 0; a < n; ++a)
        {
            for (Eigen::Index b = 0; b < n; ++b)
            {
                EXPECT_NEAR(Ma(a, b).value(), data->M(a, b), 1e-12);
                for (Eigen::Index k = 0; k < n; ++k)
                {
                    EXPECT_NEAR(Ma(a, b).derivatives()[k], dM[static_cast<std::size_t>(k)](a, b), 1e-12);
                }
            }
        }
    }
}

TEST(PlanarArm, KineticEnergyMatchesPointMassVelocities)
{
    // Independent check: 1/2 qdot^T M qdot against 1/2 sum m |v|^2 + 1/2 I w^2 from finite differences of
    // the centre-of-mass positions.
    const auto robot = makeFourLinkArm();
    auto data = robot->createData();
    std::mt19937 rng(5);
    auto comPositions = [&](const Eigen::VectorXd &q)
    {
        std::vector<Eigen::Vector2d> p;
        Eigen::Vector2d joint = Eigen::Vector2d::Zero();
        double theta = 0.0;
        for (std::size_t i = 0; i < robot->links().size(); ++i)
        {
            theta += q[static_cast<Eigen::Index>(i)];
            const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
            p.push_back(joint + robot->links()[i].com * u);
            joint += robot->links()[i].length * u;
        }
        return p;
    };
    for (int trial = 0; trial < 50; ++trial)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*robot, rng);
        Eigen::VectorXd qdot = Eigen::VectorXd::Random(4);
        const double h = 1e-6;
        const auto pp = comPositions(q + h * qdot), pm = comPositions(q - h * qdot);
        double energy = 0.0, omega = 0.0;
        for (std::size_t i = 0; i < pp.size(); ++i)
        {
            omega += qdot[static_cast<Eigen::Index>(i)];
            const Eigen::Vector2d v = (pp[i] - pm[i]) / (2.0 * h);
            energy += 0.5 * robot->links()[i].mass * v.squaredNorm() + 0.5 * robot->links()[i].inertia * omega * omega;
        }
        const Eigen::MatrixXd &M = ompl_kef::robots::computeMassMatrix(*robot, *data, q);
        EXPECT_NEAR(0.5 * qdot.dot(M * qdot), energy, 1e-7 * std::max(1.0, energy));
    }
}

TEST(PlanarArm, KineticEnergyDerivativesMatchTheMassMatrixAndItsDerivatives)
{
    // The arm's own O(n^2) pass against M v and 1/2 v^T dM/dq_k v (themselves checked against automatic
    // differentiation above) and against central differences of T, on planar2 and a 4-link arm with offset
    // centres of mass and inertias.
    using namespace ompl_kef::robots;
    const auto planar2 = ompl_kef::catalogue::loadRobot("planar2");
    ASSERT_NE(dynamic_cast<const PlanarArm *>(planar2.get()), nullptr);
    const std::shared_ptr<const RobotModel> general = makeFourLinkArm();
    std::mt19937 rng(11);
    for (const auto &arm : {planar2, general})
    {
        auto data = arm->createData();
        auto reference = arm->createData();
        const Eigen::Index n = arm->dimension();
        for (int trial = 0; trial < 40; ++trial)
        {
            const Eigen::VectorXd q = kef_test::randomConfiguration(*arm, rng);
            const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
            const double T = computeKineticEnergyDerivatives(*arm, *data, q, v);
            const Eigen::MatrixXd M = computeMassMatrix(*arm, *reference, q);
            const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
            EXPECT_NEAR(T, 0.5 * v.dot(M * v), 1e-12 * scale);
            EXPECT_LT((data->momentum - M * v).cwiseAbs().maxCoeff(), 1e-12 * scale);
            const std::vector<Eigen::MatrixXd> &dM = computeMassMatrixDerivatives(*arm, *reference, q);
            for (Eigen::Index k = 0; k < n; ++k)
            {
                EXPECT_NEAR(data->kineticEnergyGradient[k], 0.5 * v.dot(dM[static_cast<std::size_t>(k)] * v),
                            1e-12 * scale)
                    << arm->name() << " joint " << k;
                const double h = 1e-6;
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                const double Tp = 0.5 * v.dot(computeMassMatrix(*arm, *reference, qp) * v);
                const double Tm = 0.5 * v.dot(computeMassMatrix(*arm, *reference, qm) * v);
                EXPECT_NEAR(data->kineticEnergyGradient[k], (Tp - Tm) / (2.0 * h), 1e-6 * scale)
                    << arm->name() << " joint " << k;
            }
        }
    }
}

TEST(PlanarArm, RejectsBadParameters)
{
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, -1.0), hi = Eigen::VectorXd::Constant(1, 1.0);
    auto expectError = [&](PlanarLink link, const std::string &needle)
    {
        try
        {
            PlanarArm arm("bad", {link}, lo, hi);
            FAIL() << "expected an exception mentioning " << needle;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError({0.0, 1.0, 1.0, 0.0}, "length");
    expectError({1.0, -1.0, 1.0, 0.0}, "mass");
    expectError({1.0, 1.0, 1.0, -0.1}, "inertia");
    expectError({1.0, 1.0, std::nan(""), 0.0}, "com");
    EXPECT_THROW(
        PlanarArm("bad", {PlanarLink{}}, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, -1.0)),
        ompl_kef::util::Exception);
    EXPECT_THROW(PlanarArm("bad", {PlanarLink{}, PlanarLink{}}, lo, hi), ompl_kef::util::Exception);
}

TEST(PlanarArm, RejectsForeignDataAndWrongSizes)
{
    const auto a = ompl_kef::catalogue::paper2LinkArm();
    const auto b = ompl_kef::catalogue::paper2LinkArm();
    auto dataB = b->createData();
    EXPECT_THROW(ompl_kef::robots::computeMassMatrix(*a, *dataB, Eigen::Vector2d(0.0, 0.0)), ompl_kef::util::Exception);
    auto dataA = a->createData();
    EXPECT_THROW(ompl_kef::robots::computeMassMatrix(*a, *dataA, Eigen::Vector3d(0.0, 0.0, 0.0)),
                 ompl_kef::util::Exception);
}

TEST(RobotLibrary, UnknownRobotNamesAcceptedOnes)
{
    try
    {
        ompl_kef::catalogue::loadRobot("planar7");
        FAIL();
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("planar7"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("planar2"), std::string::npos);
    }
}

TEST(RobotModel, WithinBounds)
{
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    EXPECT_TRUE(robot->isWithinBounds(Eigen::Vector2d(0.0, 3.0)));
    EXPECT_FALSE(robot->isWithinBounds(Eigen::Vector2d(0.0, 3.2)));
    EXPECT_FALSE(robot->isWithinBounds(Eigen::Vector2d(std::nan(""), 0.0)));
    EXPECT_FALSE(robot->isWithinBounds(Eigen::Vector3d(0.0, 0.0, 0.0)));
}

TEST(PlanarArm, LinkFramesFollowTheArm)
{
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    ASSERT_EQ(robot->linkNames(), (std::vector<std::string>{"link1", "link2"}));
    EXPECT_EQ(robot->linkParents(), (std::vector<int>{-1, 0}));
    EXPECT_EQ(robot->findLink("link2"), 1);
    EXPECT_EQ(robot->jointLinks(), (std::vector<int>{0, 1}));
    EXPECT_EQ(robot->findLink("nope"), -1);
    auto data = robot->createData();
    const Eigen::Vector2d q(0.4, -1.1);
    const auto &frames = ompl_kef::robots::computeLinkFrames(*robot, *data, q);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_TRUE(frames[0].translation().isZero());
    const Eigen::Vector3d elbow(2.0 * std::cos(0.4), 2.0 * std::sin(0.4), 0.0);
    EXPECT_TRUE(frames[1].translation().isApprox(elbow));
    // The tip is 2 m along link2's x axis.
    const Eigen::Vector3d tip = elbow + 2.0 * Eigen::Vector3d(std::cos(-0.7), std::sin(-0.7), 0.0);
    EXPECT_TRUE((frames[1] * Eigen::Vector3d(2.0, 0.0, 0.0)).isApprox(tip));
}
