/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/robots/KinematicTreeAlgorithms.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>
#include <sys/stat.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "RobotTestSupport.h"

using namespace ompl_kef::robots;

namespace
{
    struct ReferenceSample
    {
        Eigen::VectorXd q;
        Eigen::MatrixXd M;
    };

    /** The reference mass matrices copied into tests/data (idx, q1..q7, 28 upper-triangle entries). */
    std::vector<ReferenceSample> readReferenceSamples()
    {
        std::ifstream in(std::string(OMPL_KEF_TEST_DATA_DIR) + "/franka_mass_matrix_samples.csv");
        EXPECT_TRUE(in.good());
        std::vector<ReferenceSample> samples;
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#' || line.rfind("idx", 0) == 0)
            {
                continue;
            }
            std::vector<double> v;
            std::stringstream s(line);
            std::string cell;
            while (std::getline(s, cell, ','))
            {
                v.push_back(std::stod(cell));
            }
            EXPECT_EQ(v.size(), 1u + 7u + 28u);
            ReferenceSample r;
            r.q = Eigen::Map<const Eigen::VectorXd>(v.data() + 1, 7);
            r.M.resize(7, 7);
            std::size_t k = 8;
            for (int i = 0; i < 7; ++i)
            {
                for (int j = i; j < 7; ++j)
                {
                    r.M(i, j) = r.M(j, i) = v[k++];
                }
            }
            samples.push_back(r);
        }
        return samples;
    }

    bool exists(const std::string &path)
    {
        struct stat st;
        return stat(path.c_str(), &st) == 0;
    }
}  // namespace

TEST(Franka, JointSpaceIsTheSevenArmJointsWithFrankaLimits)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    ASSERT_EQ(franka->dimension(), 7u);
    EXPECT_EQ(franka->jointNames().front(), "panda_joint1");
    EXPECT_EQ(franka->jointNames().back(), "panda_joint7");
    EXPECT_DOUBLE_EQ(franka->lowerBounds()[3], -3.0718);
    EXPECT_DOUBLE_EQ(franka->upperBounds()[3], -0.0698);
    EXPECT_DOUBLE_EQ(franka->upperBounds()[5], 3.7525);
    const auto &tree = dynamic_cast<const KinematicTree &>(*franka);
    double mass = 0.0;
    for (const TreeBody &b : tree.bodies())
    {
        mass += b.mass;
    }
    // Links 1-7 (Gaz et al.), hand 0.73 kg and two fingers of 0.015 kg; link0 is the fixed base.
    EXPECT_NEAR(mass, 4.970684 + 0.646926 + 3.228604 + 3.587895 + 1.225946 + 1.666555 + 0.735522 + 0.76, 1e-12);
}

TEST(Franka, MassMatrixMatchesReferenceSamples)
{
    const std::vector<ReferenceSample> samples = readReferenceSamples();
    ASSERT_EQ(samples.size(), 100u);
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    double worst = 0.0;
    for (const ReferenceSample &r : samples)
    {
        const Eigen::MatrixXd &M = computeMassMatrix(*franka, *data, r.q);
        const double rel = (M - r.M).norm() / r.M.norm();
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-9) << "q = " << r.q.transpose();
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
    std::cout << "Franka M against 100 reference samples: worst relative error (Frobenius) " << worst << "\n";
}

TEST(Franka, ArmatureShiftsEveryEigenvalue)
{
    ompl_kef::catalogue::RobotLoadOptions options;
    options.armature = {0.1};
    const auto bare = ompl_kef::catalogue::loadRobot("franka");
    const auto shifted = ompl_kef::catalogue::loadRobot("franka", options);
    auto d0 = bare->createData();
    auto d1 = shifted->createData();
    const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.1, -0.5, 0.3, -2.0, 0.4, 1.5, -0.6).finished();
    const Eigen::VectorXd e0 =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(computeMassMatrix(*bare, *d0, q)).eigenvalues();
    const Eigen::VectorXd e1 =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(computeMassMatrix(*shifted, *d1, q)).eigenvalues();
    EXPECT_LT((e1 - e0 - Eigen::VectorXd::Constant(7, 0.1)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Franka, EigenvalueRangeOver100000Samples)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    std::mt19937 rng(2024);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig;
    double lo = std::numeric_limits<double>::infinity();
    double hi = 0.0;
    Eigen::VectorXd q(7);
    for (int s = 0; s < 100000; ++s)
    {
        q = kef_test::randomConfiguration(*franka, rng);
        const Eigen::Matrix<double, 7, 7> M = computeMassMatrix(*franka, *data, q);
        eig.compute(M, Eigen::EigenvaluesOnly);
        lo = std::min(lo, eig.eigenvalues()[0]);
        hi = std::max(hi, eig.eigenvalues()[6]);
    }
    RecordProperty("min_eigenvalue", std::to_string(lo));
    RecordProperty("max_eigenvalue", std::to_string(hi));
    std::cout << "Franka M eigenvalues over 100000 samples: [" << lo << ", " << hi << "] kg m^2\n";
    EXPECT_GE(lo, 0.0043);
    EXPECT_LE(hi, 4.7);
    // Not vacuous: the sampled extremes come close to the reference range.
    EXPECT_LT(lo, 0.0043 * 1.25);
    EXPECT_GT(hi, 4.7 * 0.8);
}

TEST(Franka, DerivativesMatchCentralDifferences)
{
    for (const std::string name : {"franka", "franka_nohand"})
    {
        const auto franka = ompl_kef::catalogue::loadRobot(name);
        auto data = franka->createData();
        auto fd = franka->createData();
        std::mt19937 rng(17);
        const double h = 1e-6;
        for (int s = 0; s < 10; ++s)
        {
            const Eigen::VectorXd q = kef_test::randomConfiguration(*franka, rng);
            const std::vector<Eigen::MatrixXd> dM = computeMassMatrixDerivatives(*franka, *data, q);
            for (unsigned int k = 0; k < 7; ++k)
            {
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                const Eigen::MatrixXd Mp = computeMassMatrix(*franka, *fd, qp);  // a copy: M lives in fd
                const Eigen::MatrixXd Mm = computeMassMatrix(*franka, *fd, qm);
                const Eigen::MatrixXd central = (Mp - Mm) / (2 * h);
                EXPECT_LT((dM[k] - central).cwiseAbs().maxCoeff(), 1e-8) << name << " k = " << k;
            }
        }
    }
}

TEST(Franka, WithoutHandIsLighterAtTheWrist)
{
    const auto hand = ompl_kef::catalogue::loadRobot("franka");
    const auto bare = ompl_kef::catalogue::loadRobot("franka_nohand");
    EXPECT_EQ(bare->name(), "franka_nohand");
    ASSERT_EQ(bare->dimension(), 7u);
    const auto &tree = dynamic_cast<const KinematicTree &>(*bare);
    EXPECT_NO_THROW(tree.linkIndex("panda_link8"));
    EXPECT_THROW(tree.linkIndex("panda_hand"), ompl_kef::util::Exception);
    auto dh = hand->createData();
    auto db = bare->createData();
    const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.2, 0.3, -0.1, -1.8, 0.5, 2.0, 0.7).finished();
    const Eigen::MatrixXd Mh = computeMassMatrix(*hand, *dh, q);
    const Eigen::MatrixXd Mb = computeMassMatrix(*bare, *db, q);
    // The hand (0.76 kg) only adds inertia: Mh - Mb is positive semi-definite and non-zero.
    const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mh - Mb).eigenvalues();
    EXPECT_GT(e.minCoeff(), -1e-12);
    EXPECT_GT(e.maxCoeff(), 1e-3);
    // Link 7's own inertia about its axis: 0.004815 + m7 (c_x^2 + c_y^2) without the hand.
    EXPECT_NEAR(Mb(6, 6), 0.004815 + 0.735522 * (0.010517 * 0.010517 + 0.004252 * 0.004252), 1e-12);
}

TEST(Franka, AgreesWithTheReferenceUrdf)
{
    const std::string reference = std::string(OMPL_KEF_SHARED_REFERENCE_DIR) + "/franka/panda.urdf";
    if (!exists(reference))
    {
        GTEST_SKIP() << reference << " is absent";
    }
    KinematicTreeOptions options;
    options.tipLink = "panda_link8";
    const KinematicTree ref(parseUrdfFile(reference), options);
    const auto ours = ompl_kef::catalogue::loadRobot("franka");
    auto dr = ref.createData();
    auto d = ours->createData();
    ASSERT_EQ(ref.dimension(), 7u);
    EXPECT_EQ(ref.lowerBounds(), ours->lowerBounds());
    EXPECT_EQ(ref.upperBounds(), ours->upperBounds());
    std::mt19937 rng(99);
    for (int s = 0; s < 200; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*ours, rng);
        const Eigen::MatrixXd &Mr = computeMassMatrix(ref, *dr, q);
        const Eigen::MatrixXd &M = computeMassMatrix(*ours, *d, q);
        EXPECT_LT((M - Mr).norm() / Mr.norm(), 1e-12);
    }
    // The arm alone: the reference description without its hand subtree.
    const KinematicTree refBare(removeSubtree(parseUrdfFile(reference), "panda_hand"), options);
    const auto bare = ompl_kef::catalogue::loadRobot("franka_nohand");
    auto drb = refBare.createData();
    auto db = bare->createData();
    for (int s = 0; s < 50; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*bare, rng);
        const Eigen::MatrixXd &Mr = computeMassMatrix(refBare, *drb, q);
        const Eigen::MatrixXd &M = computeMassMatrix(*bare, *db, q);
        EXPECT_LT((M - Mr).norm() / Mr.norm(), 1e-12);
    }
}

TEST(Franka, DataDirectoryOverrideIsSearchedFirst)
{
    const std::string dir = testing::TempDir() + "kef_data_override";
    ASSERT_EQ(std::system(("mkdir -p '" + dir + "/robots/franka_panda'").c_str()), 0);
    std::ifstream src(ompl_kef::util::findDataFile("robots/franka_panda/franka_panda.urdf"));
    std::ofstream(dir + "/robots/franka_panda/franka_panda.urdf") << src.rdbuf();
    ASSERT_EQ(setenv("OMPL_KEF_DATA_DIR", dir.c_str(), 1), 0);
    EXPECT_EQ(ompl_kef::util::findDataFile("robots/franka_panda/franka_panda.urdf"),
              dir + "/robots/franka_panda/franka_panda.urdf");
    unsetenv("OMPL_KEF_DATA_DIR");
    EXPECT_NE(ompl_kef::util::findDataFile("robots/franka_panda/franka_panda.urdf"),
              dir + "/robots/franka_panda/franka_panda.urdf");
    EXPECT_THROW(ompl_kef::util::findDataFile("robots/none/none.urdf"), ompl_kef::util::Exception);
    // Without the override: beside the library, the source tree, then the configured install folder (what a
    // static build, whose library code lies in an executable anywhere, still finds; last, so that an older
    // install never overrides a build tree's data).
    const std::vector<std::string> path = ompl_kef::util::dataSearchPath();
    ASSERT_EQ(path.size(), 3u);
    EXPECT_EQ(path[1], OMPL_KEF_SOURCE_DIR);
    EXPECT_EQ(path[2], OMPL_KEF_INSTALL_DATA_DIR);
}

TEST(Franka, LockedFingersAndTheirMimicMoveApart)
{
    // panda_finger_joint1 locked at 0.03 m; finger 2 mimics it along -y: the finger frames are 0.06 m apart,
    // and the kinetic energy from link velocities still matches 1/2 qdot^T M qdot.
    ompl_kef::catalogue::RobotLoadOptions options;
    options.locked = {{"panda_finger_joint1", 0.03}};
    const auto open = ompl_kef::catalogue::loadRobot("franka", options);
    const auto &tree = static_cast<const KinematicTree &>(*open);
    auto data = open->createData();
    auto &td = static_cast<KinematicTreeData &>(*data);
    const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.2, 0.3, -0.1, -1.8, 0.5, 2.0, 0.7).finished();
    computeForwardKinematics(tree, td, q);
    const auto left = static_cast<std::size_t>(tree.linkIndex("panda_leftfinger"));
    const auto right = static_cast<std::size_t>(tree.linkIndex("panda_rightfinger"));
    EXPECT_NEAR((td.linkTranslation[left] - td.linkTranslation[right]).norm(), 0.06, 1e-12);
    const auto closed = ompl_kef::catalogue::loadRobot("franka");
    auto dc = closed->createData();
    const Eigen::MatrixXd Mo = computeMassMatrix(*open, *data, q);
    const Eigen::MatrixXd Mc = computeMassMatrix(*closed, *dc, q);
    EXPECT_GT((Mo - Mc).cwiseAbs().maxCoeff(), 1e-7);  // the fingers' masses moved
    EXPECT_LT((Mo - Mc).cwiseAbs().maxCoeff(), 1e-3);  // by a few centimetres only
    // The link-velocity pass (body twists and momenta, with the fingers where they are now) gives the same
    // kinetic energy as the mass matrix.
    const Eigen::VectorXd v = (Eigen::VectorXd(7) << 0.4, -0.7, 1.1, 0.3, -0.9, 0.6, 1.3).finished();
    const double T = computeKineticEnergyRecursive(tree, td, q, v);
    EXPECT_NEAR(T, 0.5 * v.dot(Mo * v), 1e-12 * T);
}
