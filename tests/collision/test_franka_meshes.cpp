/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The shipped Franka collision meshes (meshes/franka_panda, made by tools/franka_collision) are conservative:
// every vertex of Franka's own collision mesh of a link lies inside our geometry of that link or within 1 cm.
// Needs ../shared/reference/franka; skips cleanly without it.

#include <gtest/gtest.h>

#include <ompl_kef/collision/CollisionLibrary.h>
#include <ompl_kef/collision/TriangleMesh.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

using ompl_kef::collision::loadTriangleMesh;
using ompl_kef::collision::TriangleMesh;

namespace
{
    /** Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom and Strackee). */
    double solidAngle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        return 2.0 * std::atan2(numerator, denominator);
    }

    /** Generalised winding number of the closed shells of \p mesh around \p p: the number of shells that contain
        p (about 0 outside all of them). */
    double windingNumber(const TriangleMesh &mesh, const Eigen::Vector3d &p)
    {
        double total = 0.0;
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            total += solidAngle(mesh.vertices[t[0]] - p, mesh.vertices[t[1]] - p, mesh.vertices[t[2]] - p);
        }
        return total / (4.0 * M_PI);
    }

    double pointTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                 const Eigen::Vector3d &c)
    {
        // Minimise |a + s (b - a) + t (c - a) - p| over the triangle by checking the interior projection and
        // the three edges.
        const Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() > 1e-15)
        {
            const Eigen::Vector3d nn = n.normalized();
            const Eigen::Vector3d q = p - nn.dot(p - a) * nn;
            const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                                (a - c).cross(q - c).dot(n) >= 0;
            if (inside)
            {
                return (p - q).norm();
            }
        }
        auto segment = [&](const Eigen::Vector3d &x, const Eigen::Vector3d &y) {
            const Eigen::Vector3d d = y - x;
            const double t = d.squaredNorm() > 0 ? std::clamp((p - x).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            return (x + t * d - p).norm();
        };
        return std::min({segment(a, b), segment(b, c), segment(c, a)});
    }

    /** 0 inside our geometry, else the distance to its surface. */
    double outsideDistance(const TriangleMesh &mesh, const Eigen::Vector3d &p)
    {
        if (windingNumber(mesh, p) > 0.5)
        {
            return 0.0;
        }
        double best = INFINITY;
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            best = std::min(best, pointTriangleDistance(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
        }
        return best;
    }
}  // namespace

TEST(FrankaMeshes, ShippedGeometryContainsEveryReferenceVertex)
{
    const std::string reference = std::string(OMPL_KEF_SHARED_REFERENCE_DIR) + "/franka/meshes/collision/";
    if (!std::ifstream(reference + "link0.stl"))
    {
        GTEST_SKIP() << "no reference meshes at " << reference;
    }
    const std::string ours = std::string(OMPL_KEF_SOURCE_DIR) + "/meshes/franka_panda/";
    for (const std::string link : {"link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand"})
    {
        const auto mine = loadTriangleMesh(ours + link + ".stl");
        const auto theirs = loadTriangleMesh(reference + link + ".stl");
        double worst = 0.0;
        Eigen::Vector3d worstVertex = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d &v : theirs->vertices)
        {
            const double d = outsideDistance(*mine, v);
            if (d > worst)
            {
                worst = d;
                worstVertex = v;
            }
        }
        std::cout << "[ franka mesh ] " << link << ": worst reference vertex " << worstVertex.transpose() << " is "
                  << worst * 1000.0 << " mm outside (" << theirs->vertices.size() << " vertices)\n";
        EXPECT_LE(worst, 1e-6) << link;  // inside, up to rounding (the README says every vertex is inside)
    }
}

TEST(FrankaMeshes, OwnMeshesAreClosedShells)
{
    // Winding number 1 at each capsule's core, 0 far away: the tool wrote closed, outward-oriented shells.
    const auto link1 = loadTriangleMesh(std::string(OMPL_KEF_SOURCE_DIR) + "/meshes/franka_panda/link1.stl");
    EXPECT_NEAR(windingNumber(*link1, Eigen::Vector3d(0, 0, 2.0)), 0.0, 1e-9);
    EXPECT_GE(windingNumber(*link1, Eigen::Vector3d(0, 0, -0.0685)), 0.99);
}

TEST(FrankaCollision, ConservativeInConfigurationSpace)
{
    // Our link geometry contains the vertices of Franka's own collision meshes, so where those collide (the pairs
    // we check), ours should collide too. It is vertex-conservative, not surface-conservative: a long triangle
    // between two capsules can stick out (link5's middle section), so a few reference collisions are missed; the
    // test bounds them at 1% of the configurations and prints the figure. Needs ../shared/reference/franka.
    const std::string urdf = std::string(OMPL_KEF_SHARED_REFERENCE_DIR) + "/franka/panda.urdf";
    if (!std::ifstream(urdf))
    {
        GTEST_SKIP() << "no reference URDF at " << urdf;
    }
    const auto robot = ompl_kef::robots::loadRobot("franka");
    const auto ours = ompl_kef::collision::makeCollisionChecker("franka", robot, ompl_kef::collision::Scene{});
    const ompl_kef::collision::CollisionChecker reference(robot, ompl_kef::collision::loadUrdfGeometry(urdf, *robot),
                                                          ompl_kef::collision::Scene{},
                                                          ompl_kef::collision::loadAllowedCollisions("franka", *robot));
    auto a = ours->createData();
    auto b = reference.createData();
    std::mt19937_64 rng(3);
    int referenceHits = 0, oursHits = 0, missed = 0;
    Eigen::VectorXd q(robot->dimension());
    for (int i = 0; i < 2000; ++i)
    {
        for (unsigned int k = 0; k < robot->dimension(); ++k)
        {
            q[k] = std::uniform_real_distribution<double>(robot->lowerBounds()[k], robot->upperBounds()[k])(rng);
        }
        const bool r = reference.isColliding(*b, q), o = ours->isColliding(*a, q);
        missed += (r && !o) ? 1 : 0;
        referenceHits += r;
        oursHits += o;
    }
    std::cout << "[ franka collision ] self-collision over 2000 random configurations: reference meshes " << referenceHits
              << ", shipped geometry " << oursHits << "; reference collisions missed: " << missed << "\n";
    EXPECT_LE(missed, 20);
    EXPECT_GT(referenceHits, 20);  // the check is not vacuous
    Eigen::VectorXd ready(7);
    ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    EXPECT_FALSE(ours->isColliding(*a, ready));
}
