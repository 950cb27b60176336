/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The shipped Franka collision geometry (meshes/franka_panda, made by tools/franka_collision from Franka's
// published collision meshes) against those published meshes: every point of every published triangle lies on the
// shipped surface (link0's mounting face within 0.1 mm), and in configuration space the shipped checker misses no
// collision that an independent triangle-triangle test finds on the published meshes, with the shipped
// allowed-collision matrix. Needs
// ../shared/reference/franka; skips cleanly without it.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/TriangleMesh.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Random.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

#include "../SanitizedBuild.h"

using ompl_kef::collision::loadTriangleMesh;
using ompl_kef::collision::TriangleMesh;

namespace
{
    const char *const LINKS[] = {"link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand"};

    std::string referenceDir()
    {
        return std::string(OMPL_KEF_SHARED_REFERENCE_DIR) + "/franka/";
    }

    bool haveReference()
    {
        return static_cast<bool>(std::ifstream(referenceDir() + "panda.urdf"));
    }

    using Triangle = std::array<Eigen::Vector3d, 3>;

    /** Whether two closed triangles intersect: no separating axis among both normals, the nine edge-edge cross
        products and the six in-plane edge normals (the coplanar case). */
    bool trianglesIntersect(const Triangle &t, const Triangle &u)
    {
        const Eigen::Vector3d nt = (t[1] - t[0]).cross(t[2] - t[0]), nu = (u[1] - u[0]).cross(u[2] - u[0]);
        std::array<Eigen::Vector3d, 17> axes;
        std::size_t count = 0;
        axes[count++] = nt;
        axes[count++] = nu;
        for (int i = 0; i < 3; ++i)
        {
            const Eigen::Vector3d et = t[(i + 1) % 3] - t[i], eu = u[(i + 1) % 3] - u[i];
            for (int j = 0; j < 3; ++j)
            {
                axes[count++] = et.cross(u[(j + 1) % 3] - u[j]);
            }
            axes[count++] = nt.cross(et);
            axes[count++] = nu.cross(eu);
        }
        for (const Eigen::Vector3d &axis : axes)
        {
            if (axis.squaredNorm() < 1e-24)
            {
                continue;
            }
            const double t0 = axis.dot(t[0]), t1 = axis.dot(t[1]), t2 = axis.dot(t[2]);
            const double u0 = axis.dot(u[0]), u1 = axis.dot(u[1]), u2 = axis.dot(u[2]);
            if (std::max({t0, t1, t2}) < std::min({u0, u1, u2}) || std::max({u0, u1, u2}) < std::min({t0, t1, t2}))
            {
                return false;
            }
        }
        return true;
    }

    /** A link's published triangles in the world, with their boxes. */
    struct WorldMesh
    {
        std::vector<Triangle> triangles;
        std::vector<Eigen::AlignedBox3d> boxes;
        Eigen::AlignedBox3d box;
    };

    WorldMesh place(const TriangleMesh &mesh, const Eigen::Isometry3d &pose)
    {
        WorldMesh w;
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            const Triangle tri{pose * mesh.vertices[t[0]], pose * mesh.vertices[t[1]], pose * mesh.vertices[t[2]]};
            Eigen::AlignedBox3d b(tri[0]);
            b.extend(tri[1]).extend(tri[2]);
            w.triangles.push_back(tri);
            w.boxes.push_back(b);
            w.box.extend(b);
        }
        return w;
    }

    /** The independent test: whether any triangle of \p a meets one of \p b. */
    bool meshesIntersect(const WorldMesh &a, const WorldMesh &b)
    {
        if (!a.box.intersects(b.box))
        {
            return false;
        }
        const Eigen::AlignedBox3d common = a.box.intersection(b.box);
        std::vector<std::size_t> near;
        for (std::size_t j = 0; j < b.triangles.size(); ++j)
        {
            if (b.boxes[j].intersects(common))
            {
                near.push_back(j);
            }
        }
        for (std::size_t i = 0; i < a.triangles.size(); ++i)
        {
            if (!a.boxes[i].intersects(common))
            {
                continue;
            }
            for (const std::size_t j : near)
            {
                if (a.boxes[i].intersects(b.boxes[j]) && trianglesIntersect(a.triangles[i], b.triangles[j]))
                {
                    return true;
                }
            }
        }
        return false;
    }

    Eigen::VectorXd uniform(const ompl_kef::robots::RobotModel &robot, std::mt19937_64 &rng)
    {
        return ompl_kef::util::uniformInBox(rng, robot.lowerBounds(), robot.upperBounds());
    }
}  // namespace

TEST(FrankaMeshes, EveryPointOfEveryPublishedTriangleLiesOnTheShippedSurface)
{
    if (!haveReference())
    {
        GTEST_SKIP() << "no reference data at " << referenceDir();
    }
    for (const std::string link : LINKS)
    {
        const auto shipped =
            loadTriangleMesh(std::string(OMPL_KEF_SOURCE_DIR) + "/meshes/franka_panda/" + link + ".stl");
        const auto published = loadTriangleMesh(referenceDir() + "meshes/collision/" + link + ".stl");
        // 28 samples a triangle, its corners and edges included (6 in a sanitized build: the corners and the
        // edges' midpoints, a fifth of the brute-force work).
#ifdef OMPL_KEF_SANITIZED
        constexpr int STEPS = 2;
#else
        constexpr int STEPS = 6;
#endif
        const double worst = ompl_kef::collision::largestSurfaceDeviation(*published, *shipped, STEPS);
        std::cout << "[ franka mesh ] " << link << ": " << published->triangles.size()
                  << " published triangles; largest distance of a sample from the shipped surface " << worst * 1000.0
                  << " mm\n";
        // Up to rounding; link0's mounting face is lifted from up to 0.033 mm below z = 0 to 0.05 mm above it
        // (tools/franka_collision), so that a mount at z = 0 does not touch it.
        EXPECT_LE(worst, link == "link0" ? 1e-4 : 1e-9) << link;
    }
}

TEST(FrankaMeshes, TrianglesIntersectTestSeparatesAndMeets)
{
    const Triangle t{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
    // Piercing, touching at a corner, coplanar overlapping, parallel apart, crossing edge to edge.
    EXPECT_TRUE(trianglesIntersect(
        t, {Eigen::Vector3d(0.2, 0.2, -1), Eigen::Vector3d(0.2, 0.2, 1), Eigen::Vector3d(0.3, 0.25, 1)}));
    EXPECT_TRUE(trianglesIntersect(t, {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 1), Eigen::Vector3d(2, 1, 0)}));
    EXPECT_TRUE(trianglesIntersect(
        t, {Eigen::Vector3d(0.5, 0.5, 0), Eigen::Vector3d(-1, 0.2, 0), Eigen::Vector3d(0.2, -1, 0)}));
    EXPECT_FALSE(
        trianglesIntersect(t, {Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d(1, 0, 0.01), Eigen::Vector3d(0, 1, 0.01)}));
    EXPECT_FALSE(
        trianglesIntersect(t, {Eigen::Vector3d(0.6, 0.6, -1), Eigen::Vector3d(0.6, 0.6, 1), Eigen::Vector3d(2, 2, 0)}));
    EXPECT_TRUE(
        trianglesIntersect(t, {Eigen::Vector3d(0.4, 0.4, -1), Eigen::Vector3d(0.4, 0.4, 1), Eigen::Vector3d(2, 2, 0)}));
}

TEST(FrankaCollision, MissesNoCollisionOfThePublishedMeshes)
{
    // Over 20,000 uniform configurations (2,000 in a sanitized build), the shipped checker against an independent
    // triangle-triangle test of the published meshes, with the shipped SRDF's matrix: no published collision
    // reported free, and at most 1.15 times the published fraction reported colliding.
    if (!haveReference())
    {
        GTEST_SKIP() << "no reference data at " << referenceDir();
    }
#ifdef OMPL_KEF_SANITIZED
    constexpr int SAMPLES = 2000;
#else
    constexpr int SAMPLES = 20000;
#endif
    const auto robot = ompl_kef::catalogue::loadRobot("franka");
    const auto shipped = ompl_kef::catalogue::makeCollisionChecker("franka", robot, ompl_kef::collision::Scene{});
    const auto &acm = shipped->allowedCollisions();
    const auto &names = robot->linkNames();
    std::vector<int> meshLink;
    std::vector<std::shared_ptr<const TriangleMesh>> meshes;
    for (const std::string link : LINKS)
    {
        const auto it = std::find(names.begin(), names.end(), "panda_" + link);
        ASSERT_NE(it, names.end()) << link;
        meshLink.push_back(static_cast<int>(it - names.begin()));
        meshes.push_back(loadTriangleMesh(referenceDir() + "meshes/collision/" + link + ".stl"));
    }
    auto data = shipped->createData();
    auto robotData = robot->createData();
    std::mt19937_64 rng(11);
    int published = 0, reported = 0, missed = 0;
    for (int s = 0; s < SAMPLES; ++s)
    {
        const Eigen::VectorXd q = uniform(*robot, rng);
        const auto &frames = ompl_kef::robots::computeLinkFrames(*robot, *robotData, q);
        std::vector<WorldMesh> world;
        for (std::size_t m = 0; m < meshes.size(); ++m)
        {
            world.push_back(place(*meshes[m], frames[static_cast<std::size_t>(meshLink[m])]));
        }
        bool collides = false;
        for (std::size_t a = 0; a < meshes.size() && !collides; ++a)
        {
            for (std::size_t b = a + 1; b < meshes.size() && !collides; ++b)
            {
                collides = acm.isChecked(meshLink[a], meshLink[b]) && meshesIntersect(world[a], world[b]);
            }
        }
        const bool ours = shipped->isColliding(*data, q);
        published += collides;
        reported += ours;
        missed += collides && !ours;
    }
    std::cout << "[ franka collision ] " << SAMPLES << " uniform configurations: published meshes (triangle test) "
              << published << " colliding, shipped checker " << reported << ", published collisions missed " << missed
              << "\n";
    EXPECT_EQ(missed, 0);
    EXPECT_GT(published, SAMPLES / 20);  // not vacuous: about 12.7% collide
    EXPECT_LE(reported, 1.15 * published);
}

TEST(FrankaCollision, PublishedMeshUrdfWithTheShippedSrdfGivesTheShippedFraction)
{
    // The published-mesh URDF loaded as a user's robot: without an SRDF the hand and link7, and the two fingers,
    // touch in every configuration; with the shipped SRDF it agrees with the shipped robot configuration by
    // configuration (the same triangles, the same matrix).
    if (!haveReference())
    {
        GTEST_SKIP() << "no reference data at " << referenceDir();
    }
    const std::string urdf = referenceDir() + "panda.urdf";
    ompl_kef::catalogue::RobotLoadOptions arm;
    for (int j = 1; j <= 7; ++j)
    {
        arm.joints.push_back("panda_joint" + std::to_string(j));
    }
    const auto user = ompl_kef::catalogue::loadRobot(urdf, arm);
    const auto shippedRobot = ompl_kef::catalogue::loadRobot("franka");
    ASSERT_EQ(user->dimension(), shippedRobot->dimension());
    const auto adjacentOnly = ompl_kef::catalogue::makeCollisionChecker(urdf, user, ompl_kef::collision::Scene{});
    ompl_kef::catalogue::CollisionSetup setup;
    setup.srdf = ompl_kef::catalogue::shippedSrdfFile("franka");
    const auto withSrdf = ompl_kef::catalogue::makeCollisionChecker(urdf, user, ompl_kef::collision::Scene{}, setup);
    const auto shipped =
        ompl_kef::catalogue::makeCollisionChecker("franka", shippedRobot, ompl_kef::collision::Scene{});
    auto a = adjacentOnly->createData(), b = withSrdf->createData(), c = shipped->createData();
    std::mt19937_64 rng(5);
    int always = 0, disagree = 0, colliding = 0;
    constexpr int SAMPLES = 1000;
    for (int s = 0; s < SAMPLES; ++s)
    {
        const Eigen::VectorXd q = uniform(*user, rng);
        always += adjacentOnly->isColliding(*a, q);
        const bool mine = withSrdf->isColliding(*b, q);
        colliding += mine;
        disagree += mine != shipped->isColliding(*c, q);
    }
    EXPECT_EQ(always, SAMPLES);
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(colliding, SAMPLES / 20);
    EXPECT_LT(colliding, SAMPLES / 4);
}

TEST(FrankaCollision, ReadyPoseStandsOnATable)
{
    // The Panda mounted on a table: table top at z = 0 under its base. The ready pose is valid; a table top 5 mm
    // higher cuts into link0 and is reported.
    Eigen::VectorXd ready(7);
    ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    const auto robot = ompl_kef::catalogue::loadRobot("franka");
    for (const double top : {0.0, 0.005})
    {
        ompl_kef::collision::Scene scene;
        ompl_kef::collision::WorkspaceObstacle table;
        table.size = Eigen::Vector3d(1.5, 1.5, 0.04);
        table.pose.translation() = Eigen::Vector3d(0.3, 0.0, top - 0.02);
        table.name = "table";
        scene.obstacles.push_back(table);
        const auto checker = ompl_kef::catalogue::makeCollisionChecker("franka", robot, scene);
        auto data = checker->createData();
        ompl_kef::collision::CollisionReport report;
        const bool hit = checker->isColliding(*data, ready, &report);
        EXPECT_EQ(hit, top > 0.0) << "table top at z = " << top << ": " << checker->describe(report);
        if (hit)
        {
            EXPECT_EQ(checker->describe(report), "link 'panda_link0' touches obstacle 0 'table' (box) of the scene");
        }
    }
}

TEST(FrankaCollision, PaddingAgreesWithObstaclesGrownByIt)
{
    // Franka's meshes (hierarchies with hull prefilters) against 12 spheres: a padding of 2 cm reports the
    // configurations that the spheres grown by 2 cm collide with, without padding; none is missed.
#ifdef OMPL_KEF_SANITIZED
    constexpr int SAMPLES = 1000;
#else
    constexpr int SAMPLES = 10000;
#endif
    constexpr double PADDING = 0.02;
    const auto robot = ompl_kef::catalogue::loadRobot("franka");
    std::mt19937_64 rng(21);
    auto u = [&rng](double lo, double hi) { return ompl_kef::util::uniform(rng, lo, hi); };
    ompl_kef::collision::Scene padded, grown;
    for (int i = 0; i < 12; ++i)
    {
        ompl_kef::collision::WorkspaceObstacle sphere;
        sphere.type = ompl_kef::collision::WorkspaceObstacle::Type::SPHERE;
        sphere.radius = u(0.03, 0.12);
        sphere.pose.translation() = Eigen::Vector3d(u(-0.8, 0.8), u(-0.8, 0.8), u(0.0, 1.2));
        padded.obstacles.push_back(sphere);
        sphere.radius += PADDING;
        grown.obstacles.push_back(sphere);
    }
    ompl_kef::catalogue::CollisionSetup setup;
    setup.margins.padding = PADDING;
    const auto withPadding = ompl_kef::catalogue::makeCollisionChecker("franka", robot, padded, setup);
    const auto withGrown = ompl_kef::catalogue::makeCollisionChecker("franka", robot, grown);
    auto a = withPadding->createData(), b = withGrown->createData();
    int hits = 0, missed = 0, extra = 0;
    for (int s = 0; s < SAMPLES; ++s)
    {
        const Eigen::VectorXd q = uniform(*robot, rng);
        const bool p = withPadding->isColliding(*a, q), g = withGrown->isColliding(*b, q);
        hits += g;
        missed += g && !p;
        extra += p && !g;
    }
    std::cout << "[ franka padding ] " << SAMPLES << " configurations: grown spheres " << hits
              << " colliding; padding misses " << missed << ", reports " << extra << " more\n";
    EXPECT_GT(hits, SAMPLES / 20);
    EXPECT_EQ(missed, 0);
    EXPECT_LE(extra, SAMPLES / 1000);
}
