/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Geometry>
#include <cmath>
#include <ompl_kef/robots/KinematicTreeAlgorithms.hxx>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "RobotTestSupport.h"

using namespace ompl_kef::robots;

namespace
{
    /** The branched test tree, planned joints j_a, j_b, j_c, j_d, j_f; j_g locked at 0.4; j_e mimics j_d. */
    std::shared_ptr<KinematicTree> testTree(const std::vector<double> &armature = {})
    {
        KinematicTreeOptions options;
        options.plannedJoints = {"j_b", "j_a", "j_c", "j_d", "j_f"};  // not in tree order on purpose
        options.lockedValues = {{"j_g", 0.4}};
        options.armature = armature;
        return std::make_shared<KinematicTree>(parseUrdfFile(kef_test::urdfTestFile("tree.urdf")), options);
    }

    /** Kinetic energy from link velocities by central differences of forward kinematics (independent of
        the CRBA): sum over links of 1/2 m |v_c|^2 + 1/2 w^T I_world w. */
    double kineticEnergyFromLinkVelocities(const KinematicTree &model, KinematicTreeData &data,
                                           const Eigen::VectorXd &q, const Eigen::VectorXd &qdot)
    {
        const double h = 1e-5;
        const std::size_t nl = model.links().size();
        computeForwardKinematics(model, data, q + h * qdot);
        const std::vector<Eigen::Matrix3d> Rp = data.linkRotation;
        const std::vector<Eigen::Vector3d> pp = data.linkTranslation;
        computeForwardKinematics(model, data, q - h * qdot);
        const std::vector<Eigen::Matrix3d> Rm = data.linkRotation;
        const std::vector<Eigen::Vector3d> pm = data.linkTranslation;
        computeForwardKinematics(model, data, q);
        double energy = 0.0;
        for (std::size_t l = 0; l < nl; ++l)
        {
            const TreeLink &link = model.links()[l];
            const Eigen::Vector3d cp = pp[l] + Rp[l] * link.com;
            const Eigen::Vector3d cm = pm[l] + Rm[l] * link.com;
            const Eigen::Vector3d vc = (cp - cm) / (2 * h);
            const Eigen::Matrix3d W = (Rp[l] - Rm[l]) / (2 * h) * data.linkRotation[l].transpose();
            const Eigen::Vector3d w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
            const Eigen::Matrix3d I = data.linkRotation[l] * link.inertia * data.linkRotation[l].transpose();
            energy += 0.5 * link.mass * vc.squaredNorm() + 0.5 * w.dot(I * w);
        }
        return energy;
    }
}  // namespace

TEST(KinematicTree, Planar2FromUrdfMatchesPaperClosedForm)
{
    const KinematicTree model(parseUrdfFile(kef_test::urdfTestFile("planar2.urdf")));
    ASSERT_EQ(model.dimension(), 2u);
    EXPECT_EQ(model.jointNames(), (std::vector<std::string>{"joint1", "joint2"}));
    auto data = model.createData();
    const auto paper = ompl_kef::catalogue::paper2LinkArm();
    auto paperData = paper->createData();
    std::mt19937 rng(7);
    for (int s = 0; s < 200; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(model, rng);
        const Eigen::MatrixXd M = computeMassMatrix(model, *data, q);
        const double c2 = std::cos(q[1]);
        Eigen::Matrix2d closed;
        closed << 12 + 8 * c2, 4 + 4 * c2, 4 + 4 * c2, 4;
        EXPECT_LT((M - closed).cwiseAbs().maxCoeff(), 1e-9) << q.transpose();
        const std::vector<Eigen::MatrixXd> dM = computeMassMatrixDerivatives(model, *data, q);
        const std::vector<Eigen::MatrixXd> dPaper = computeMassMatrixDerivatives(*paper, *paperData, q);
        EXPECT_LT((dM[0] - dPaper[0]).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_LT((dM[1] - dPaper[1]).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(KinematicTree, TreeStructureFollowsOptions)
{
    const auto model = testTree();
    EXPECT_EQ(model->jointNames(), (std::vector<std::string>{"j_b", "j_a", "j_c", "j_d", "j_f"}));
    EXPECT_TRUE(model->isContinuous(0));
    EXPECT_FALSE(model->isContinuous(1));
    // Moving bodies: j_a, j_b, j_c, j_d, j_e (mimic), j_f; j_g is locked and lumped into j_f's body.
    ASSERT_EQ(model->bodies().size(), 6u);
    double lumped = 0.0;
    for (const TreeBody &b : model->bodies())
    {
        if (b.joint == "j_f")
        {
            lumped = b.mass;
        }
        if (b.joint == "j_e")
        {
            EXPECT_DOUBLE_EQ(b.multiplier, -0.7);
            EXPECT_DOUBLE_EQ(b.offset, 0.2);
        }
    }
    EXPECT_DOUBLE_EQ(lumped, 0.6 + 0.3);
    // Link without <inertial> has zero mass, not 1 kg.
    EXPECT_EQ(model->links()[static_cast<std::size_t>(model->linkIndex("d"))].mass, 0.0);
}

TEST(KinematicTree, KineticEnergyEqualsSumOverLinkVelocities)
{
    const auto model = testTree({0.0});
    auto data = model->createData();
    auto &treeData = static_cast<KinematicTreeData &>(*data);
    std::mt19937 rng(11);
    std::normal_distribution<double> normal;
    for (int s = 0; s < 50; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*model, rng);
        Eigen::VectorXd qdot(model->dimension());
        for (Eigen::Index i = 0; i < qdot.size(); ++i)
        {
            qdot[i] = normal(rng);
        }
        const double fromLinks = kineticEnergyFromLinkVelocities(*model, treeData, q, qdot);
        const Eigen::MatrixXd &M = computeMassMatrix(*model, *data, q);
        const double fromM = 0.5 * qdot.dot(M * qdot);
        EXPECT_NEAR(fromM, fromLinks, 1e-7 * std::max(1.0, fromLinks)) << q.transpose();
        EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    }
}

TEST(KinematicTree, ArmatureAddsToTheDiagonal)
{
    const auto bare = testTree();
    const auto withArmature = testTree({0.1, 0.2, 0.3, 0.4, 0.5});
    auto d0 = bare->createData();
    auto d1 = withArmature->createData();
    const Eigen::VectorXd q = (Eigen::VectorXd(5) << 0.3, -0.2, 0.1, 0.5, -0.4).finished();
    const Eigen::MatrixXd diff = computeMassMatrix(*withArmature, *d1, q) - computeMassMatrix(*bare, *d0, q);
    EXPECT_LT((diff - Eigen::VectorXd::LinSpaced(5, 0.1, 0.5).asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(),
              1e-14);
}

TEST(KinematicTree, MassMatrixDerivativesMatchCentralDifferences)
{
    const auto model = testTree({0.05});
    auto data = model->createData();
    auto fd = model->createData();
    std::mt19937 rng(5);
    const double h = 1e-6;
    for (int s = 0; s < 30; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*model, rng);
        const std::vector<Eigen::MatrixXd> dM = computeMassMatrixDerivatives(*model, *data, q);
        EXPECT_LT((data->M - computeMassMatrix(*model, *fd, q)).cwiseAbs().maxCoeff(), 1e-15);
        for (unsigned int k = 0; k < model->dimension(); ++k)
        {
            Eigen::VectorXd qp = q, qm = q;
            qp[k] += h;
            qm[k] -= h;
            const Eigen::MatrixXd Mp = computeMassMatrix(*model, *fd, qp);
            const Eigen::MatrixXd Mm = computeMassMatrix(*model, *fd, qm);
            const Eigen::MatrixXd central = (Mp - Mm) / (2 * h);
            EXPECT_LT((dM[k] - central).cwiseAbs().maxCoeff(), 1e-7) << "k = " << k << ", q = " << q.transpose();
        }
    }
}

TEST(KinematicTree, KineticEnergyRecursionMatchesTheMassMatrixAndItsDerivatives)
{
    // The O(n) pass against M v and 1/2 v^T dM/dq_k v from the composite-rigid-body matrices, on the branched
    // tree (two prismatic joints, a mimic joint, a locked joint, planned joints out of tree order, armature) and
    // on the Franka; its dT/dq against central differences of T too.
    const auto tree = testTree({0.05, 0.1, 0.0, 0.2, 0.3});
    const auto franka = std::dynamic_pointer_cast<const KinematicTree>(ompl_kef::catalogue::loadRobot("franka"));
    ASSERT_NE(franka, nullptr);
    std::mt19937 rng(11);
    for (const std::shared_ptr<const KinematicTree> &model : {std::shared_ptr<const KinematicTree>(tree), franka})
    {
        auto data = model->createData();
        auto reference = model->createData();
        const unsigned int n = model->dimension();
        for (int s = 0; s < 40; ++s)
        {
            const Eigen::VectorXd q = kef_test::randomConfiguration(*model, rng);
            Eigen::VectorXd v(n);
            std::normal_distribution<double> normal;
            for (unsigned int i = 0; i < n; ++i)
            {
                v[i] = normal(rng);
            }
            const double T = computeKineticEnergyDerivatives(*model, *data, q, v);
            const Eigen::MatrixXd &M = computeMassMatrix(*model, *reference, q);
            const Eigen::VectorXd Mv = M * v;
            const double scale = std::max(1.0, Mv.cwiseAbs().maxCoeff());
            EXPECT_NEAR(T, 0.5 * v.dot(Mv), 1e-12 * std::max(1.0, T)) << model->name() << " " << q.transpose();
            EXPECT_LT((data->momentum - Mv).cwiseAbs().maxCoeff(), 1e-12 * scale) << model->name();
            const std::vector<Eigen::MatrixXd> &dM = computeMassMatrixDerivatives(*model, *reference, q);
            const double h = 1e-6;
            auto fd = model->createData();
            for (unsigned int k = 0; k < n; ++k)
            {
                const double fromMatrices = 0.5 * v.dot(dM[k] * v);
                EXPECT_NEAR(data->kineticEnergyGradient[k], fromMatrices, 1e-11 * scale)
                    << model->name() << " k = " << k << " q = " << q.transpose();
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                const double central = (computeKineticEnergyDerivatives(*model, *fd, qp, v) -
                                        computeKineticEnergyDerivatives(*model, *fd, qm, v)) /
                                       (2 * h);
                EXPECT_NEAR(data->kineticEnergyGradient[k], central, 1e-6 * scale) << model->name() << " k = " << k;
            }
        }
    }
}

TEST(KinematicTree, KineticEnergyRejectsAVelocityOfTheWrongSize)
{
    const auto model = testTree();
    auto data = model->createData();
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(model->dimension());
    try
    {
        computeKineticEnergyDerivatives(*model, *data, q, Eigen::VectorXd::Zero(3));
        FAIL() << "expected an exception";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("joint velocity has 3 entries; expected 5"), std::string::npos)
            << e.what();
    }
    // The tree's own entry point says the same.
    auto &treeData = static_cast<KinematicTreeData &>(*data);
    EXPECT_THROW(
        {
            try
            {
                computeKineticEnergyRecursive(*model, treeData, q, Eigen::VectorXd::Zero(3));
            }
            catch (const ompl_kef::util::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find("joint velocity has 3 entries"), std::string::npos) << e.what();
                throw;
            }
        },
        ompl_kef::util::Exception);
}

TEST(KinematicTree, LinkJacobianMatchesFiniteDifferencesOfForwardKinematics)
{
    const auto model = testTree();
    auto data = model->createData();
    auto &td = static_cast<KinematicTreeData &>(*data);
    const unsigned int n = model->dimension();
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    std::mt19937 rng(3);
    const double h = 1e-6;
    for (int s = 0; s < 10; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*model, rng);
        for (const std::string name : {"c", "e", "g", "b_fixed", "base"})
        {
            const int link = model->linkIndex(name);
            computeForwardKinematics(*model, td, q);
            computeLinkJacobian(*model, td, link, J);
            const Eigen::Matrix3d R0 = td.linkRotation[static_cast<std::size_t>(link)];
            for (unsigned int k = 0; k < n; ++k)
            {
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                computeForwardKinematics(*model, td, qp);
                const Eigen::Vector3d pp = td.linkTranslation[static_cast<std::size_t>(link)];
                const Eigen::Matrix3d Rp = td.linkRotation[static_cast<std::size_t>(link)];
                computeForwardKinematics(*model, td, qm);
                const Eigen::Vector3d pm = td.linkTranslation[static_cast<std::size_t>(link)];
                const Eigen::Matrix3d Rm = td.linkRotation[static_cast<std::size_t>(link)];
                const Eigen::Vector3d v = (pp - pm) / (2 * h);
                const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R0.transpose();
                const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
                EXPECT_LT((J.col(k).head<3>() - v).norm(), 1e-7) << name << " k = " << k;
                EXPECT_LT((J.col(k).tail<3>() - w).norm(), 1e-7) << name << " k = " << k;
            }
        }
    }
}

TEST(KinematicTree, TipSelectsTheChainAndDefaultsPlanEveryMovableJoint)
{
    const RobotDescription d = parseUrdfFile(kef_test::urdfTestFile("tree.urdf"));
    KinematicTreeOptions tip;
    tip.tipLink = "e";
    const KinematicTree chain(d, tip);
    EXPECT_EQ(chain.jointNames(), (std::vector<std::string>{"j_a", "j_b", "j_c", "j_d"}));
    const KinematicTree all(d);
    EXPECT_EQ(all.dimension(), 6u);  // j_a, j_b, j_c, j_d, j_f, j_g (j_e mimics j_d)
    EXPECT_EQ(all.jointNames().front(), "j_a");
}

TEST(KinematicTree, BadOptionsNameTheJoint)
{
    const RobotDescription d = parseUrdfFile(kef_test::urdfTestFile("tree.urdf"));
    auto expectThrow = [&](const KinematicTreeOptions &o, const std::string &needle)
    {
        try
        {
            KinematicTree tree(d, o);
            ADD_FAILURE() << "no exception; expected one containing '" << needle << "'";
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    KinematicTreeOptions o;
    o.plannedJoints = {"j_a", "no_such_joint"};
    expectThrow(o, "planned joint 'no_such_joint' not found");
    o.plannedJoints = {"j_b_fixed"};
    expectThrow(o, "'j_b_fixed' is fixed");
    o.plannedJoints = {"j_e"};
    expectThrow(o, "mimics 'j_d'");
    o.plannedJoints = {"j_a", "j_a"};
    expectThrow(o, "listed twice");
    o = {};
    o.tipLink = "nowhere";
    expectThrow(o, "tip link 'nowhere' not found");
    o = {};
    o.plannedJoints = {"j_a"};
    o.lockedValues = {{"j_g", 7.0}};
    expectThrow(o, "outside its limits");
    o.lockedValues = {{"j_a", 0.0}};
    expectThrow(o, "cannot be locked");
    o.lockedValues = {};
    o.armature = {0.1, 0.2};
    expectThrow(o, "armature has 2 values");
    o.armature = {-0.1};
    expectThrow(o, "expected a finite value >= 0");
}

TEST(KinematicTree, AnalyticDerivativesMatchAutomaticDifferentiation)
{
    // The same CRBA kernels run on Eigen's AutoDiffScalar: its derivatives are exact up to rounding, so the
    // analytic dM/dq_k must agree to about machine precision.
    using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
    const auto model = testTree({0.02});
    auto data = model->createData();
    const unsigned int n = model->dimension();
    std::mt19937 rng(23);
    for (int s = 0; s < 20; ++s)
    {
        const Eigen::VectorXd q = kef_test::randomConfiguration(*model, rng);
        Eigen::Matrix<AD, Eigen::Dynamic, 1> qa(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            qa[i] = AD(q[i], Eigen::VectorXd::Unit(n, i));
        }
        const auto Ma = compositeRigidBodyMassMatrixT<AD>(*model, qa);
        const std::vector<Eigen::MatrixXd> dM = computeMassMatrixDerivatives(*model, *data, q);
        for (unsigned int a = 0; a < n; ++a)
        {
            for (unsigned int b = 0; b < n; ++b)
            {
                EXPECT_NEAR(Ma(a, b).value(), data->M(a, b), 1e-14);
                for (unsigned int k = 0; k < n; ++k)
                {
                    // A constant entry (no path to any joint) carries an empty derivative vector.
                    const Eigen::VectorXd &d = Ma(a, b).derivatives();
                    EXPECT_NEAR(d.size() == 0 ? 0.0 : d[k], dM[k](a, b), 1e-13) << a << b << k;
                }
            }
        }
    }
}

TEST(KinematicTree, IdentityProjectionOnlyWithoutMimicOrReordering)
{
    KinematicTreeOptions chain;
    chain.tipLink = "tip";
    EXPECT_TRUE(KinematicTree(parseUrdfFile(kef_test::urdfTestFile("planar2.urdf")), chain).identityProjection());
    EXPECT_FALSE(testTree()->identityProjection());  // a mimic joint and planned joints out of tree order
    // Reordered planned joints still give the same metric, permuted.
    const RobotDescription d = parseUrdfFile(kef_test::urdfTestFile("planar2.urdf"));
    KinematicTreeOptions swapped;
    swapped.plannedJoints = {"joint2", "joint1"};
    const KinematicTree a(d), b(d, swapped);
    EXPECT_FALSE(b.identityProjection());
    auto da = a.createData();
    auto db = b.createData();
    const Eigen::MatrixXd Ma = computeMassMatrix(a, *da, Eigen::Vector2d(0.3, -1.1));
    const Eigen::MatrixXd Mb = computeMassMatrix(b, *db, Eigen::Vector2d(-1.1, 0.3));
    EXPECT_LT((Ma - Mb.reverse()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(KinematicTree, JointLinkIsTheJointsChildNotALinkFixedToIt)
{
    // tool0 is fixed to link_6 with an identity origin, so both have the frame of joint_6's body; the link
    // joint_6 moves is still its URDF child, link_6 (tool0 comes later in urdfdom's name order).
    const std::string urdf = R"(<robot name="wrist">
        <link name="base_link"/>
        <link name="link_6"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0"
            izz="0.01"/></inertial></link>
        <link name="tool0"/>
        <joint name="joint_6" type="revolute"><parent link="base_link"/><child link="link_6"/>
            <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
            <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
        <joint name="tool0_fixed" type="fixed"><parent link="link_6"/><child link="tool0"/>
            <origin xyz="0 0 0" rpy="0 0 0"/></joint>
    </robot>)";
    const KinematicTree model(parseUrdfString(urdf, "wrist.urdf"));
    ASSERT_EQ(model.dimension(), 1u);
    ASSERT_EQ(model.jointLinks().size(), 1u);
    EXPECT_EQ(model.jointLinks()[0], model.linkIndex("link_6"));
    EXPECT_EQ(model.linkParents()[static_cast<std::size_t>(model.linkIndex("tool0"))], model.linkIndex("link_6"));
}
