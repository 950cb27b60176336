/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// make_franka_collision: writes the Franka Panda collision data shipped with ompl_kef. Run by hand (never at
// build time) after changing the capsule table below, from the source tree:
//     build/bin/make_franka_collision meshes meshes/franka_panda
//     build/bin/make_franka_collision acm robots/franka_panda/franka_panda_acm.yaml [SAMPLES] [SEED]
//
// `acm` computes the allowed-collision matrix as MoveIt's setup assistant does: over SAMPLES (default 20,000)
// uniformly random configurations within the joint limits (fingers at 0), a pair of non-adjacent links that is
// never in collision, or always in collision, is disabled; adjacent links are never checked.
//
// Each link's geometry is a union of capsules, tessellated into one binary STL per link (closed convex shells, one
// per capsule), loaded through assimp like any user's mesh. The capsules are *coverage capsules*, one per joint
// housing, fitted once by tools/franka_collision/fit_coverage_capsules.py so that each link's geometry contains
// every vertex of Franka's own collision mesh of that link (vertices, not whole faces: a long triangle whose
// corners lie in two capsules can bulge out of both; README, Collision).
//
// Franka's published self-collision capsules (franka_ros franka_arm.xacro / franka_hand.xacro; numbers in
// ../shared/reference/franka/SOURCES.md) are in publishedCapsules() below, with their raw radii -- the 3 cm
// `safety_distance` that franka_robot.xacro adds for its controller is NOT included. They are not shipped by default
// (`meshes DIR --with-published` adds them): taken link by link they leave up to 0.14 m of a link's mesh outside (they
// are meant to cover each other's links), and added to the coverage capsules they reach across the joints into the
// next-but-one link, so that link1-link3, link3-link5 and link5-link7 would collide in every configuration (measured
// with the `acm` command over 20,000 samples; the reference meshes collide 0, 0 and 6.8% of the time).
// The tessellation is circumscribed: every face lies outside its capsule (checked below), so the mesh is
// conservative with respect to the capsules.

#include <ompl_kef/collision/CollisionLibrary.h>
#include <ompl_kef/collision/Scene.h>
#include <ompl_kef/robots/RobotLibrary.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    struct Capsule
    {
        Eigen::Vector3d centre;     // capsule midpoint in the link frame [m]
        Eigen::Vector3d direction;  // unit axis
        double radius;              // [m]
        double length;              // distance between the two sphere centres [m]
    };

    const double S = std::sqrt(0.5);

    /** The capsule table, link by link, in each link's frame. */
    std::map<std::string, std::vector<Capsule>> capsuleTable()
    {
        const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
        std::map<std::string, std::vector<Capsule>> t;
        // Coverage capsules (fit_coverage_capsules.py, rounded outward to the millimetre).
        auto add = [&](const std::string &link, const Capsule &c) { t[link].push_back(c); };
        add("link0", {{0, 0, 0.0700}, Z, 0.104, 0.062});
        add("link0", {{-0.0413, 0, 0.0300}, X, 0.087, 0.099});
        add("link1", {{0, 0, -0.0685}, Z, 0.057, 0.228});
        add("link1", {{0, -0.0948, 0.0050}, Y, 0.062, 0.015});
        add("link2", {{0, 0, 0.0948}, Z, 0.063, 0.015});
        add("link2", {{0, -0.0694, 0}, Y, 0.057, 0.231});
        add("link3", {{0, 0, -0.0378}, Z, 0.058, 0.141});
        add("link3", {{0.0925, 0.0559, 0.0100}, Y, 0.058, 0.077});
        add("link4", {{0.0050, -0.0050, 0.0558}, Z, 0.058, 0.074});
        add("link4", {{-0.0825, 0.0394, 0}, Y, 0.058, 0.144});
        add("link5", {{0, 0.0200, -0.2188}, Z, 0.084, 0.017});
        add("link5", {{0, 0.0728, 0.0050}, Y, 0.052, 0.077});
        add("link6", {{0, 0, 0.0207}, Z, 0.054, 0.030});
        add("link6", {{0.0880, 0.0151, 0}, Y, 0.050, 0.110});
        add("link7", {{0.0120, 0.0120, 0.0800}, {S, S, 0}, 0.045, 0.077});
        add("link7", {{0, 0, 0.0794}, Z, 0.050, 0.010});
        add("hand", {{0, 0, -0.0099}, Z, 0.052, 0.0});
        add("hand", {{0, -0.0018, 0.0200}, Y, 0.050, 0.168});
        return t;
    }

    /** Franka's published self-collision capsules (raw radii), for `meshes DIR --with-published`. */
    std::map<std::string, std::vector<Capsule>> publishedCapsules()
    {
        const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
        std::map<std::string, std::vector<Capsule>> t;
        t["link0"] = {{{-0.075, 0, 0.06}, X, 0.06, 0.03}};
        t["link1"] = {{{0, 0, -0.1915}, Z, 0.06, 0.283}};
        t["link2"] = {{{0, 0, 0}, Z, 0.06, 0.12}};
        t["link3"] = {{{0, 0, -0.145}, Z, 0.06, 0.15}};
        t["link4"] = {{{0, 0, 0}, Z, 0.06, 0.12}};
        t["link5"] = {{{0, 0, -0.26}, Z, 0.060, 0.10}, {{0, 0.08, -0.13}, Z, 0.025, 0.14}};
        t["link6"] = {{{0, 0, -0.03}, Z, 0.05, 0.08}};
        // link7's capsules are given in a frame turned by +pi/4 about z; here in panda_link7.
        t["link7"] = {{{0, 0, 0.01}, Z, 0.04, 0.14}, {{0.06 * S, 0.06 * S, 0.082}, {S, S, 0}, 0.03, 0.01}};
        t["hand"] = {{{0, 0, 0.04}, Y, 0.04, 0.1}, {{0, 0, 0.10}, Y, 0.02, 0.1}};
        return t;
    }

    using Triangle = std::array<Eigen::Vector3d, 3>;

    /** \brief Tessellates a capsule with vertices on a capsule of radius R >= r (UV layout: SEGMENTS around the
        axis, RINGS latitude steps per hemisphere). */
    std::vector<Triangle> tessellate(const Capsule &c, double R)
    {
        constexpr int SEGMENTS = 16, RINGS = 4;
        const Eigen::Vector3d w = c.direction.normalized();
        const Eigen::Vector3d u = w.unitOrthogonal(), v = w.cross(u);
        // Rows of vertices from the bottom pole to the top pole.
        std::vector<std::vector<Eigen::Vector3d>> rows;
        auto ring = [&](double axial, double radial) {
            std::vector<Eigen::Vector3d> row;
            for (int s = 0; s < SEGMENTS; ++s)
            {
                const double theta = 2.0 * M_PI * s / SEGMENTS;
                row.push_back(c.centre + axial * w + radial * (std::cos(theta) * u + std::sin(theta) * v));
            }
            return row;
        };
        const double h = 0.5 * c.length;
        for (int k = RINGS; k >= 0; --k)  // bottom hemisphere, pole first
        {
            const double phi = 0.5 * M_PI * k / RINGS;
            rows.push_back(ring(-h - R * std::sin(phi), R * std::cos(phi)));
        }
        for (int k = 0; k <= RINGS; ++k)  // top hemisphere, equator first
        {
            const double phi = 0.5 * M_PI * k / RINGS;
            rows.push_back(ring(h + R * std::sin(phi), R * std::cos(phi)));
        }
        std::vector<Triangle> triangles;
        for (std::size_t r = 0; r + 1 < rows.size(); ++r)
        {
            for (int s = 0; s < SEGMENTS; ++s)
            {
                const int n = (s + 1) % SEGMENTS;
                const Eigen::Vector3d &a = rows[r][s], &b = rows[r][n], &cc = rows[r + 1][n], &d = rows[r + 1][s];
                // Degenerate triangles at the poles (repeated vertices) and between equal rings are skipped.
                if ((a - b).norm() > 1e-12 && (b - cc).norm() > 1e-12 && (cc - a).norm() > 1e-12)
                {
                    triangles.push_back({a, b, cc});
                }
                if ((a - cc).norm() > 1e-12 && (cc - d).norm() > 1e-12 && (d - a).norm() > 1e-12)
                {
                    triangles.push_back({a, cc, d});
                }
            }
        }
        // Orient every triangle outward (normal away from the capsule axis).
        for (Triangle &t : triangles)
        {
            const Eigen::Vector3d centroid = (t[0] + t[1] + t[2]) / 3.0;
            const double along = std::max(-h, std::min(h, (centroid - c.centre).dot(w)));
            const Eigen::Vector3d outward = centroid - (c.centre + along * w);
            if ((t[1] - t[0]).cross(t[2] - t[0]).dot(outward) < 0.0)
            {
                std::swap(t[1], t[2]);
            }
        }
        return triangles;
    }

    /** \brief Whether every face plane lies outside the capsule: the capsule's support in the face normal's
        direction is at most the plane's offset. For a convex shell this means the shell contains the capsule. */
    bool containsCapsule(const std::vector<Triangle> &triangles, const Capsule &c)
    {
        const Eigen::Vector3d w = c.direction.normalized();
        const Eigen::Vector3d p0 = c.centre - 0.5 * c.length * w, p1 = c.centre + 0.5 * c.length * w;
        for (const Triangle &t : triangles)
        {
            const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
            const double support = std::max(n.dot(p0), n.dot(p1)) + c.radius;
            if (support > n.dot(t[0]) + 1e-12)
            {
                return false;
            }
        }
        return true;
    }

    void writeBinaryStl(const std::string &path, const std::vector<Triangle> &triangles, const std::string &link)
    {
        std::ofstream out(path, std::ios::binary);
        if (!out)
        {
            throw std::runtime_error("cannot write " + path);
        }
        char header[80] = {};
        std::snprintf(header, sizeof(header), "ompl_kef franka_panda %s collision capsules", link.c_str());
        out.write(header, 80);
        const auto count = static_cast<std::uint32_t>(triangles.size());
        out.write(reinterpret_cast<const char *>(&count), 4);
        for (const Triangle &t : triangles)
        {
            const Eigen::Vector3f n = (t[1] - t[0]).cross(t[2] - t[0]).normalized().cast<float>();
            float values[12] = {n.x(), n.y(), n.z()};
            for (int k = 0; k < 3; ++k)
            {
                for (int j = 0; j < 3; ++j)
                {
                    values[3 + 3 * k + j] = static_cast<float>(t[k][j]);  // the 0.1 mm margin covers rounding
                }
            }
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char *>(values), sizeof(values));
            out.write(reinterpret_cast<const char *>(&attributes), 2);
        }
    }

    int writeMeshes(const std::string &folder, bool withPublished)
    {
        auto table = capsuleTable();
        if (withPublished)
        {
            for (const auto &[link, capsules] : publishedCapsules())
            {
                table[link].insert(table[link].end(), capsules.begin(), capsules.end());
            }
        }
        for (const auto &[link, capsules] : table)
        {
            std::vector<Triangle> all;
            for (const Capsule &c : capsules)
            {
                // Grow the vertex radius until the circumscribed shell contains the capsule, plus 0.1 mm so that
                // float rounding of the vertices cannot bring a face inside.
                double R = c.radius;
                std::vector<Triangle> shell = tessellate(c, R);
                while (!containsCapsule(shell, c))
                {
                    R *= 1.0005;
                    shell = tessellate(c, R);
                }
                shell = tessellate(c, R + 1e-4);
                all.insert(all.end(), shell.begin(), shell.end());
            }
            const std::string path = folder + "/" + link + ".stl";
            writeBinaryStl(path, all, link);
            std::cout << path << ": " << capsules.size() << " capsules, " << all.size() << " triangles\n";
        }
        return 0;
    }

    int writeAllowedCollisions(const std::string &file, unsigned long samples, unsigned long seed)
    {
        using ompl_kef::collision::AllowedCollisionMatrix;
        const auto robot = ompl_kef::robots::loadRobot("franka");
        // Start from adjacency only: the shipped matrix is what this computes.
        ompl_kef::collision::CollisionChecker checker(robot, ompl_kef::collision::loadRobotGeometry("franka", *robot),
                                                      ompl_kef::collision::Scene{});
        auto data = checker.createData();
        const auto links = static_cast<int>(robot->linkNames().size());
        std::vector<unsigned long> hits(static_cast<std::size_t>(links * links), 0);
        std::mt19937_64 rng(seed);
        Eigen::VectorXd q(robot->dimension());
        for (unsigned long s = 0; s < samples; ++s)
        {
            for (unsigned int k = 0; k < robot->dimension(); ++k)
            {
                q[k] = std::uniform_real_distribution<double>(robot->lowerBounds()[k], robot->upperBounds()[k])(rng);
            }
            for (int a = 0; a < links; ++a)
            {
                for (int b = a + 1; b < links; ++b)
                {
                    if (checker.allowedCollisions().isChecked(a, b) && checker.linksCollide(*data, q, a, b))
                    {
                        ++hits[static_cast<std::size_t>(a * links + b)];
                    }
                }
            }
        }
        AllowedCollisionMatrix acm(*robot);
        for (int a = 0; a < links; ++a)
        {
            for (int b = a + 1; b < links; ++b)
            {
                if (!acm.isChecked(a, b))
                {
                    continue;
                }
                const unsigned long h = hits[static_cast<std::size_t>(a * links + b)];
                std::cout << robot->linkNames()[a] << " - " << robot->linkNames()[b] << ": " << h << " / " << samples;
                if (h == 0)
                {
                    acm.set(a, b, AllowedCollisionMatrix::Reason::NEVER);
                    std::cout << "  never: disabled";
                }
                else if (h == samples)
                {
                    acm.set(a, b, AllowedCollisionMatrix::Reason::ALWAYS);
                    std::cout << "  always: disabled";
                }
                std::cout << "\n";
            }
        }
        acm.save(file);
        std::cout << "wrote " << file << "\n";
        return 0;
    }
    /** A whole decimal count in [lo, hi] (std::stoul took "-1" as 2^64 - 1 and "2e4" as 2). */
    unsigned long countArgument(const char *text, const char *what, unsigned long lo, unsigned long hi)
    {
        const std::string s(text);
        const bool digits = !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string::npos;
        const unsigned long v = digits ? std::stoul(s) : 0;
        if (!digits || v < lo || v > hi)
        {
            throw std::invalid_argument(std::string(what) + " '" + s + "': expected an integer in " +
                                        std::to_string(lo) + ".." + std::to_string(hi));
        }
        return v;
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        if ((argc == 3 || argc == 4) && std::strcmp(argv[1], "meshes") == 0)
        {
            const bool published = argc == 4 && std::strcmp(argv[3], "--with-published") == 0;
            if (argc == 4 && !published)
            {
                std::cerr << "make_franka_collision: unknown option " << argv[3] << "\n";
                return 2;
            }
            return writeMeshes(argv[2], published);
        }
        if (argc >= 3 && argc <= 5 && std::strcmp(argv[1], "acm") == 0)
        {
            // At least 100 samples: with 0, every pair has 0 hits and would be written as never colliding.
            return writeAllowedCollisions(argv[2],
                                          argc > 3 ? countArgument(argv[3], "SAMPLES", 100, 100000000) : 20000ul,
                                          argc > 4 ? countArgument(argv[4], "SEED", 0, 4294967295ul) : 1ul);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "make_franka_collision: " << e.what() << "\n";
        return 1;
    }
    std::cerr << "usage: make_franka_collision meshes OUTPUT_FOLDER [--with-published]\n"
                 "       make_franka_collision acm OUTPUT.yaml [SAMPLES] [SEED]\n";
    return 2;
}
