/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// A new robot end to end through the catalogue alone: one ShippedRobot entry (URDF with collision geometry, SRDF,
// neural model file), and every piece that takes a robot by name works with it: loading, geometry, allowed
// collisions, the collision checker, the neural model lookup, and the kef commands train, plan, acm and energy.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/collision/Scene.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <fstream>

#include "KefRunner.h"

namespace
{
    const std::string DATA = std::string(OMPL_KEF_TEST_DATA_DIR) + "/catalogue/";

    /** The test robot, added once per process (gtest may run the tests of this file in one process). */
    const std::string &arm3ModelFile()
    {
        static const std::string model = []
        {
            ompl_kef::catalogue::ShippedRobot arm3;
            arm3.name = "arm3";
            arm3.summary = "a 3-joint test arm";
            arm3.urdf = DATA + "arm3.urdf";
            arm3.srdf = DATA + "arm3.srdf";
            arm3.neuralModel = testing::TempDir() + "arm3.kefnn";
            ompl_kef::catalogue::addShippedRobot(arm3);
            return arm3.neuralModel;
        }();
        return model;
    }
}  // namespace

TEST(NewRobot, OneCatalogueEntryLoadsTheRobotItsGeometryAndItsAllowedCollisions)
{
    arm3ModelFile();
    const auto names = ompl_kef::catalogue::builtinRobotNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "arm3"), names.end());
    const auto robot = ompl_kef::catalogue::loadRobot("arm3");
    EXPECT_EQ(robot->name(), "arm3");
    EXPECT_EQ(robot->dimension(), 3u);
    EXPECT_EQ(ompl_kef::catalogue::robotDescriptionFile("arm3"), DATA + "arm3.urdf");

    const auto geometry = ompl_kef::catalogue::loadRobotGeometry("arm3", *robot);
    EXPECT_EQ(geometry.shapes.size(), 4u);  // base and three links, one box each
    EXPECT_EQ(ompl_kef::catalogue::shippedSrdfFile("arm3"), DATA + "arm3.srdf");
    const auto acm = ompl_kef::catalogue::loadAllowedCollisions("arm3", *robot);
    const auto link = [&robot](const std::string &name)
    {
        const auto &names = robot->linkNames();
        return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    EXPECT_FALSE(acm->isChecked(link("base"), link("link2")));  // the SRDF's pair
    EXPECT_TRUE(acm->isChecked(link("base"), link("link3")));
    const auto checker = ompl_kef::catalogue::makeCollisionChecker("arm3", robot, ompl_kef::collision::Scene{});
    const auto data = checker->createData();
    EXPECT_FALSE(checker->isColliding(*data, Eigen::Vector3d::Zero()));
    EXPECT_THROW(ompl_kef::catalogue::addShippedRobot(*ompl_kef::catalogue::findShippedRobot("arm3")),
                 ompl_kef::util::Exception);  // the name is taken
}

TEST(NewRobot, KefTrainsPlansAndScoresItByName)
{
    const std::string model = arm3ModelFile();
    const kef_test::KefRun train = kef_test::kefRun({"train", "--robot", "arm3", "--steps", "30", "--batch", "32",
                                                     "--hidden", "8,8", "--out", model, "--quiet", "--json"});
    ASSERT_EQ(train.status, 0) << train.err;
    EXPECT_EQ(ompl_kef::catalogue::findNeuralModel("arm3"), model);
    EXPECT_EQ(ompl_kef::catalogue::loadNeuralModel(model, "arm3").field->robotName(), "arm3");

    const kef_test::KefRun plan =
        kef_test::kefRun({"plan", "--robot", "arm3", "--start", "-1,0.3,0.3", "--goal", "1,-0.3,0.5", "--planner",
                          "KEF", "--model", "arm3", "--time", "2", "--json"});
    ASSERT_EQ(plan.status, 0) << plan.err;
    EXPECT_NE(plan.out.find("\"solved\": true"), std::string::npos) << plan.out;

    const std::string srdf = testing::TempDir() + "arm3_acm.srdf";
    const kef_test::KefRun acm =
        kef_test::kefRun({"acm", "--robot", "arm3", "--samples", "2000", "--out", srdf, "--json"});
    ASSERT_EQ(acm.status, 0) << acm.err;
    std::ifstream written(srdf);
    EXPECT_TRUE(written.good());

    const std::string path = kef_test::writeTempFile("arm3_path.csv", "0,0,0\n0.5,0.5,0.5\n");
    const kef_test::KefRun energy = kef_test::kefRun({"energy", "--robot", "arm3", "--path", path, "--json"});
    ASSERT_EQ(energy.status, 0) << energy.err;
}

TEST(NewRobot, GeometryOfArmsMadeInCodeAndOfAMismatchedModel)
{
    // A planar arm made in code, under a name of its own, gets the capsules of any PlanarArm.
    ompl_kef::robots::PlanarLink link;
    link.length = 1.0;
    link.mass = 1.0;
    link.com = 0.5;
    const auto arm = std::make_shared<ompl_kef::robots::PlanarArm>(
        "my_arm", std::vector<ompl_kef::robots::PlanarLink>{link, link, link}, Eigen::Vector3d::Constant(-3.0),
        Eigen::Vector3d::Constant(3.0));
    EXPECT_EQ(ompl_kef::catalogue::loadRobotGeometry("my_arm", *arm).shapes.size(), 3u);
    // The planar2 entry's geometry refuses a model that is not its planar arm, naming both.
    const auto urdfArm = ompl_kef::catalogue::loadRobot(std::string(OMPL_KEF_TEST_DATA_DIR) + "/urdf/planar2.urdf");
    const auto entry = ompl_kef::catalogue::findShippedRobot("planar2");
    ASSERT_TRUE(entry.has_value());
    try
    {
        entry->geometry(*urdfArm);
        ADD_FAILURE() << "expected an exception";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("robot 'planar2'"), std::string::npos) << e.what();
    }
}
