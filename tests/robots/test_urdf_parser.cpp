/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <ompl_kef/util/Exception.h>

#include "RobotTestSupport.h"

using namespace ompl_kef::robots;

namespace
{
    /** Expects loading \p file (with \p options) to throw an ompl_kef::util::Exception whose message contains the
        file name and every string of \p needles. */
    void expectBadUrdf(const std::string &file, const std::vector<std::string> &needles,
                       const ompl_kef::catalogue::RobotLoadOptions &options = {})
    {
        try
        {
            ompl_kef::catalogue::loadRobot(file, options);
            ADD_FAILURE() << file << ": no exception";
        }
        catch (const ompl_kef::util::Exception &e)
        {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(file), std::string::npos) << msg;
            for (const std::string &needle : needles)
            {
                EXPECT_NE(msg.find(needle), std::string::npos) << "'" << needle << "' not in: " << msg;
            }
            EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line expected: " << msg;
        }
    }
}  // namespace

TEST(UrdfParser, ReadsLinksJointsAndInertials)
{
    const RobotDescription d = parseUrdfFile(kef_test::urdfTestFile("tree.urdf"));
    EXPECT_EQ(d.name, "test_tree");
    EXPECT_EQ(d.links.size(), 9u);
    EXPECT_EQ(d.joints.size(), 8u);
    EXPECT_EQ(d.links[static_cast<std::size_t>(d.root)].name, "base");
    for (const LinkDescription &l : d.links)
    {
        if (l.name == "a")
        {
            EXPECT_DOUBLE_EQ(l.mass, 2.5);
            EXPECT_TRUE(l.com.isApprox(Eigen::Vector3d(0.1, 0.05, 0.3)));
            // The inertial origin's rotation is applied: trace and eigenvalues are preserved.
            EXPECT_NEAR(l.inertia.trace(), 0.05 + 0.04 + 0.03, 1e-15);
            EXPECT_GT(std::abs(l.inertia(0, 0) - 0.05), 1e-4);
        }
        if (l.name == "d")
        {
            EXPECT_EQ(l.mass, 0.0);
            EXPECT_TRUE(l.inertia.isZero(0.0));
        }
    }
    for (const JointDescription &j : d.joints)
    {
        if (j.name == "j_b")
        {
            EXPECT_EQ(j.type, JointType::CONTINUOUS);
            EXPECT_NEAR(j.axis.norm(), 1.0, 1e-15);
        }
        if (j.name == "j_e")
        {
            EXPECT_EQ(j.mimicJoint, "j_d");
            EXPECT_DOUBLE_EQ(j.mimicMultiplier, -0.7);
        }
    }
}

TEST(UrdfParser, RemoveSubtreeDropsLinksAndJointsBelow)
{
    const RobotDescription d = parseUrdfFile(kef_test::urdfTestFile("tree.urdf"));
    const RobotDescription cut = removeSubtree(d, "c");
    EXPECT_EQ(cut.links.size(), 6u);   // c, d, e removed
    EXPECT_EQ(cut.joints.size(), 5u);  // j_c, j_d, j_e removed
    EXPECT_THROW(removeSubtree(d, "base"), ompl_kef::util::Exception);
    EXPECT_THROW(removeSubtree(d, "nope"), ompl_kef::util::Exception);
}

namespace
{
    /** A two-link arm whose links carry one collision element of each kind. */
    const char *const COLLISION_URDF = R"(<?xml version="1.0"?>
<robot name="collisions">
  <link name="base">
    <collision name="plate">
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <geometry><box size="1 2 0.5"/></geometry>
    </collision>
  </link>
  <link name="arm">
    <collision><geometry><sphere radius="0.25"/></geometry></collision>
    <collision>
      <origin xyz="0 0 0.5"/>
      <geometry><cylinder radius="0.05" length="1"/></geometry>
    </collision>
    <collision><geometry><mesh filename="package://arm/meshes/arm.stl" scale="2 1 0.5"/></geometry></collision>
    <collision><geometry><mesh filename="arm.stl"/></geometry></collision>
  </link>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>)";

    const LinkDescription &linkNamed(const RobotDescription &d, const std::string &name)
    {
        for (const LinkDescription &l : d.links)
        {
            if (l.name == name)
            {
                return l;
            }
        }
        throw std::runtime_error("no link " + name);
    }
}  // namespace

TEST(UrdfParser, RecordsEveryCollisionElementInOrder)
{
    using Type = CollisionDescription::Type;
    const RobotDescription d = parseUrdfString(COLLISION_URDF, "collisions.urdf");
    const LinkDescription &base = linkNamed(d, "base");
    ASSERT_EQ(base.collisions.size(), 1u);
    const CollisionDescription &box = base.collisions[0];
    EXPECT_EQ(box.type, Type::BOX);
    EXPECT_EQ(box.name, "plate");
    EXPECT_EQ(box.size, Eigen::Vector3d(1.0, 2.0, 0.5));
    EXPECT_EQ(box.translation, Eigen::Vector3d(0.1, 0.2, 0.3));
    EXPECT_TRUE((box.rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
    EXPECT_TRUE((box.rotation * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));

    const LinkDescription &arm = linkNamed(d, "arm");
    ASSERT_EQ(arm.collisions.size(), 4u);
    EXPECT_EQ(arm.collisions[0].type, Type::SPHERE);
    EXPECT_EQ(arm.collisions[0].radius, 0.25);
    EXPECT_TRUE(arm.collisions[0].name.empty());
    EXPECT_TRUE(arm.collisions[0].rotation.isIdentity(0.0));
    EXPECT_TRUE(arm.collisions[0].translation.isZero(0.0));
    EXPECT_EQ(arm.collisions[1].type, Type::CYLINDER);
    EXPECT_EQ(arm.collisions[1].radius, 0.05);
    EXPECT_EQ(arm.collisions[1].length, 1.0);
    EXPECT_EQ(arm.collisions[1].translation, Eigen::Vector3d(0.0, 0.0, 0.5));
    EXPECT_EQ(arm.collisions[2].type, Type::MESH);
    EXPECT_EQ(arm.collisions[2].meshFilename, "package://arm/meshes/arm.stl");
    EXPECT_EQ(arm.collisions[2].meshScale, Eigen::Vector3d(2.0, 1.0, 0.5));
    EXPECT_EQ(arm.collisions[3].type, Type::MESH);
    EXPECT_EQ(arm.collisions[3].meshFilename, "arm.stl");
    EXPECT_EQ(arm.collisions[3].meshScale, Eigen::Vector3d::Ones());
}

TEST(UrdfParser, RemoveSubtreeKeepsTheCollisionsOfTheLinksLeft)
{
    const RobotDescription d = parseUrdfString(COLLISION_URDF, "collisions.urdf");
    const RobotDescription cut = removeSubtree(d, "arm");
    ASSERT_EQ(cut.links.size(), 1u);
    EXPECT_EQ(cut.links[0].name, "base");
    ASSERT_EQ(cut.links[0].collisions.size(), 1u);
    EXPECT_EQ(cut.links[0].collisions[0].name, "plate");
}

TEST(UrdfParser, ShippedFrankaRecordsItsCollisionMeshes)
{
    const RobotDescription d = parseUrdfFile(ompl_kef::catalogue::robotDescriptionFile("franka"));
    std::size_t meshes = 0;
    for (const LinkDescription &l : d.links)
    {
        for (const CollisionDescription &c : l.collisions)
        {
            meshes += c.type == CollisionDescription::Type::MESH ? 1 : 0;
            EXPECT_FALSE(c.type == CollisionDescription::Type::MESH && c.meshFilename.empty()) << l.name;
        }
    }
    EXPECT_GT(meshes, 0u);
}

TEST(UrdfParser, UnreadableFile)
{
    expectBadUrdf(kef_test::urdfTestFile("does_not_exist.urdf"), {"cannot open"});
    // A directory read as an empty document ("URDF rejected by urdfdom: Error document empty").
    expectBadUrdf(kef_test::urdfTestFile(""), {"is a directory; expected a readable .urdf file"});
}

TEST(UrdfParser, NotWellFormedXml)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_xml.urdf"), {"URDF rejected"});
}

TEST(UrdfParser, MissingParentLink)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_missing_parent.urdf"), {"ghost_link", "elbow"});
}

TEST(UrdfParser, JointWhoseParentIsItsChildIsRejectedWithoutLeaking)
{
    // Found by fuzz_urdf (tests/fuzz): urdfdom accepts it and its links held themselves alive (a shared_ptr cycle,
    // reported by LeakSanitizer in scripts/test-sanitizers); now the links are released and the error names the link.
    expectBadUrdf(kef_test::urdfTestFile("bad_self_parent.urdf"), {"link1", "not connected to the root link 'base'"});
}

TEST(UrdfParser, JointWithoutLimits)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_no_limits.urdf"), {"shoulder", "limit"});
}

TEST(UrdfParser, PlannedJointWithEmptyLimits)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_equal_limits.urdf"), {"pitch", "lower < upper"});
}

TEST(UrdfParser, NegativeMass)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_negative_mass.urdf"), {"forearm", "mass", ">= 0"});
}

TEST(UrdfParser, NumbersUrdfdomCannotReadAreRefusedThoughItGoesOn)
{
    // urdfdom logs "mass [abc] is not a float" and returns a model without that inertial: the forearm loaded
    // silently massless. A collision element with a length "abc" was dropped alike. Every error it logs is refused.
    expectBadUrdf(kef_test::urdfTestFile("bad_unreadable_numbers.urdf"),
                  {"URDF rejected by urdfdom", "mass [abc] is not a float", "forearm"});
    expectBadUrdf(kef_test::urdfTestFile("bad_collision_length.urdf"),
                  {"URDF rejected by urdfdom", "length [abc] is not a valid float", "forearm"});
}

TEST(UrdfParser, NonPositiveDefiniteInertia)
{
    expectBadUrdf(kef_test::urdfTestFile("bad_inertia.urdf"), {"wrist", "<inertia>", "positive semi-definite"});
}

TEST(UrdfParser, PlannedJointThatDoesNotExist)
{
    ompl_kef::catalogue::RobotLoadOptions options;
    options.joints = {"joint1", "joint9"};
    expectBadUrdf(kef_test::urdfTestFile("planar2.urdf"), {"joint9", "not found", "joint1, joint2"}, options);
}

TEST(UrdfParser, UnsupportedJointTypeAndSecondRoot)
{
    const std::string floating = R"(<robot name="r"><link name="a"/><link name="b"/>
        <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
    try
    {
        parseUrdfString(floating, "floating.urdf");
        ADD_FAILURE() << "no exception";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("<joint name=\"free\">"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("unsupported joint type"), std::string::npos) << e.what();
    }
    const std::string twoRoots = R"(<robot name="r"><link name="a"/><link name="b"/></robot>)";
    try
    {
        parseUrdfString(twoRoots, "two_roots.urdf");
        ADD_FAILURE() << "no exception";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("two_roots.urdf"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("root"), std::string::npos) << e.what();
    }
}
