/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <fstream>

using namespace ompl_kef::collision;

namespace
{
    Scene parse(const std::string &text)
    {
        return parseScene(text, "s.yaml", testing::TempDir());
    }

    void expectError(const std::string &text, const std::vector<std::string> &needles)
    {
        try
        {
            parse(text);
            FAIL() << "no error for:\n" << text;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            const std::string what = e.what();
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            for (const std::string &n : needles)
            {
                EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
            }
        }
    }
}  // namespace

TEST(SceneFile, ParsesEveryObstacleType)
{
    std::ofstream(testing::TempDir() + "scene_mesh.stl") << "solid x\nendsolid x\n";
    const Scene s = parse(R"(
obstacles:
  - {type: box, size: [1, 2, 3], position: [0.5, 0, 0], rpy: [0, 0, 1.5707963267948966]}
  - {type: sphere, radius: 0.25, position: [1, 1, 1]}
  - {type: cylinder, radius: 0.1, length: 2}
  - {type: mesh, file: scene_mesh.stl, scale: [2, 2, 2]}
cspace_obstacles:
  - {type: ball, center: [1.0, 0.5], radius: 0.6}
  - {type: box, lower: [-2, -2], upper: [-1.5, -1]}
)");
    ASSERT_EQ(s.obstacles.size(), 4u);
    EXPECT_EQ(s.obstacles[0].type, WorkspaceObstacle::Type::BOX);
    EXPECT_EQ(s.obstacles[0].size, Eigen::Vector3d(1, 2, 3));
    EXPECT_TRUE(s.obstacles[0].pose.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));
    EXPECT_TRUE((s.obstacles[0].pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_EQ(s.obstacles[1].radius, 0.25);
    EXPECT_EQ(s.obstacles[2].length, 2.0);
    EXPECT_TRUE(s.obstacles[2].pose.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_EQ(s.obstacles[3].meshFile, testing::TempDir() + "/scene_mesh.stl");
    EXPECT_EQ(s.obstacles[3].scale, Eigen::Vector3d(2, 2, 2));
    EXPECT_EQ(s.cspaceObstacles.dimension(), 2u);
    EXPECT_TRUE(s.cspaceObstacles.contains(Eigen::Vector2d(1.0, 0.5)));
    EXPECT_TRUE(s.cspaceObstacles.contains(Eigen::Vector2d(1.59, 0.5)));
    EXPECT_FALSE(s.cspaceObstacles.contains(Eigen::Vector2d(1.61, 0.5)));
    EXPECT_TRUE(s.cspaceObstacles.contains(Eigen::Vector2d(-1.75, -1.5)));
    EXPECT_FALSE(s.cspaceObstacles.contains(Eigen::Vector2d(0.0, 0.0)));
    EXPECT_TRUE(s.cspaceObstacles.contains(Eigen::Vector2d(std::nan(""), 0.0)));  // not a valid state
}

TEST(SceneFile, EmptySceneAndOptionalLists)
{
    EXPECT_TRUE(parse("").obstacles.empty());
    EXPECT_TRUE(parse("obstacles: []\n").cspaceObstacles.empty());
    EXPECT_FALSE(parse("obstacles: []\n").cspaceObstacles.contains(Eigen::Vector2d(0, 0)));
}

TEST(SceneFile, ErrorsNameFileIndexAndKey)
{
    expectError("obstacles:\n  - {type: box, size: [1, 2]}\n", {"s.yaml:2", "obstacles[0].size", "3 numbers, got 2"});
    expectError("obstacles:\n  - {type: sphere, radius: -1}\n", {"obstacles[0].radius", "> 0"});
    expectError("obstacles:\n  - {type: box, size: [1, 1, 1]}\n  - {type: sphere, radius: 1, colour: red}\n",
                {"s.yaml:3", "obstacles[1].colour", "unknown key"});
    expectError("obstacles:\n  - {type: cone, radius: 1}\n", {"obstacles[0].type", "unknown obstacle type 'cone'"});
    expectError("obstacles:\n  - {type: cylinder, radius: 1}\n", {"obstacles[0]", "missing key 'length'"});
    expectError("obstacles:\n  - {type: mesh, file: no_such_mesh.stl}\n",
                {"obstacles[0].file", "cannot read mesh", "no_such_mesh.stl"});
    expectError("obstacles:\n  - {type: box, size: [1, .nan, 1]}\n", {"obstacles[0].size[1]", "finite"});
    expectError("obstacles:\n  - {type: box, size: [1, x, 1]}\n", {"obstacles[0].size[1]", "'x'"});
    expectError(
        "cspace_obstacles:\n  - {type: ball, center: [0, 0], radius: 1}\n  - {type: ball, center: [0, 0, 0], "
        "radius: 1}\n",
        {"cspace_obstacles[1]", "expected 2"});
    expectError("cspace_obstacles:\n  - {type: box, lower: [0, 0], upper: [1, -1]}\n",
                {"cspace_obstacles[0]", "lower < upper"});
    expectError("walls: []\n", {"walls", "unknown key"});
    expectError("obstacles: {type: box}\n", {"obstacles", "expected a list"});
    expectError("obstacles:\n  - [1, 2]\n", {"obstacles[0]", "expected a mapping"});
    expectError("obstacles: [\n", {"s.yaml", "invalid YAML"});
}

TEST(SceneFile, WhatYamlCppDropsSilentlyIsRefused)
{
    // A key twice (yaml-cpp kept the first radius, 0.1), a second document (ignored), and sizes that FCL's
    // bounding volumes overflow on (a sphere of radius 1e300 around the start collided with nothing).
    expectError("obstacles:\n  - {type: sphere, radius: 0.1, radius: 10}\n",
                {"s.yaml:2", "obstacles[0].radius", "duplicate key"});
    expectError("obstacles: []\nobstacles:\n  - {type: sphere, radius: 1}\n", {"s.yaml:2", "obstacles: duplicate key"});
    expectError("obstacles: []\n---\nobstacles:\n  - {type: sphere, radius: 1}\n",
                {"s.yaml:2", "a second YAML document"});
    expectError("obstacles: []\n...\n", {"s.yaml:2", "a second YAML document"});
    EXPECT_TRUE(parse("# a scene\n---\nobstacles: []\n").obstacles.empty());  // --- before content starts the first
    // fuzz_scene_yaml: YAML::LoadAll took over a minute and gigabytes on this; YAML::Load reads it as null (a text
    // that starts with ',' is an empty document to yaml-cpp), and the C-space obstacles after it were dropped.
    expectError(", scale: [1, 1,]" + std::string(120, ']') +
                    " 1]}\ncspace_obstacles:\n  - {type: ball, center: [0.5, -0.5], radius: 0.2}\n",
                {"s.yaml", "no scene could be read from its content"});
    EXPECT_TRUE(parse("# only a comment\n\n").obstacles.empty());  // an empty file is still an empty scene
    expectError("obstacles:\n  - {type: sphere, radius: 1e300}\n", {"obstacles[0].radius", "magnitude at most 1e6"});
    expectError("obstacles:\n  - {type: box, size: [1, 1e80, 1]}\n", {"obstacles[0].size[1]", "1e6"});
    expectError("obstacles:\n  - {type: box, size: [1, 1, 1], position: [0, 0, -1e7]}\n",
                {"obstacles[0].position[2]", "1e6"});
    EXPECT_EQ(parse("obstacles:\n  - {type: sphere, radius: 1e6}\n").obstacles.size(), 1u);  // the bound itself
    // A directory opened as a file read as an empty scene.
    try
    {
        loadScene(testing::TempDir());
        FAIL() << "a directory was read as a scene";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("is a directory; expected a readable YAML scene file"), std::string::npos)
            << e.what();
    }
}

TEST(SceneFile, MissingFileAndRobotDimension)
{
    EXPECT_THROW(loadScene("/nonexistent/scene.yaml"), ompl_kef::util::Exception);
    const Scene s = parse("cspace_obstacles:\n  - {type: ball, center: [0, 0, 0], radius: 1}\n");
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    try
    {
        checkSceneForRobot(s, *robot);
        FAIL();
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("expected 2 for robot 'planar2'"), std::string::npos) << e.what();
    }
}
