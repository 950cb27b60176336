/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// make_franka_collision: writes the Franka Panda collision meshes shipped in meshes/franka_panda/.
// Run by hand (never at build time) after changing the capsule table below:
//     build/bin/make_franka_collision meshes meshes/franka_panda
//
// Each link's geometry is the union of capsules, tessellated into one binary STL per link (closed convex shells,
// one per capsule), loaded through assimp like any user's mesh:
//  - Franka's published self-collision capsules (franka_ros franka_arm.xacro / franka_hand.xacro; the numbers are
//    in ../shared/reference/franka/SOURCES.md), with their raw radii: the 3 cm `safety_distance` that
//    franka_robot.xacro adds for its controller is NOT included (a planner that wants clearance asks for it);
//  - coverage capsules, one per joint housing, fitted once by tools/franka_collision/fit_coverage_capsules.py
//    so that each link's geometry contains Franka's own collision mesh of that link (the published capsules are
//    meant to be used together and leave up to 0.14 m of a link's mesh outside when taken link by link).
// The tessellation is circumscribed: every face lies outside its capsule (checked below), so the mesh is
// conservative with respect to the capsules.

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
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
        // Published self-collision capsules (raw radii).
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
        // Coverage capsules (fit_coverage_capsules.py, rounded outward to the millimetre).
        auto add = [&](const std::string &link, const Capsule &c) { t[link].push_back(c); };
        add("link0", {{0, 0, 0.0700}, Z, 0.104, 0.061});
        add("link0", {{-0.0413, 0, 0.0600}, X, 0.097, 0.121});
        add("link1", {{0, 0, -0.0685}, Z, 0.057, 0.227});
        add("link1", {{0, -0.0948, 0}, Y, 0.063, 0.015});
        add("link2", {{0, 0, 0.0948}, Z, 0.063, 0.015});
        add("link2", {{0, -0.0694, 0}, Y, 0.057, 0.230});
        add("link3", {{0, 0, -0.0378}, Z, 0.058, 0.142});
        add("link3", {{0.0825, 0.0559, 0}, Y, 0.059, 0.076});
        add("link4", {{0, 0, 0.0558}, Z, 0.059, 0.076});
        add("link4", {{-0.0825, 0.0394, 0}, Y, 0.058, 0.145});
        add("link5", {{0, 0, -0.1083}, Z, 0.094, 0.158});
        add("link5", {{0, 0.0729, 0}, Y, 0.054, 0.070});
        add("link6", {{0, 0, 0.0207}, Z, 0.053, 0.032});
        add("link6", {{0.0880, 0.0151, 0}, Y, 0.050, 0.109});
        add("link7", {{0, 0, 0.0794}, Z, 0.092, 0.0});
        add("hand", {{0, 0, -0.0099}, Z, 0.052, 0.0});
        add("hand", {{0, -0.0018, 0.0400}, Y, 0.068, 0.140});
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

    int writeMeshes(const std::string &folder)
    {
        for (const auto &[link, capsules] : capsuleTable())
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
}  // namespace

int main(int argc, char **argv)
{
    if (argc == 3 && std::strcmp(argv[1], "meshes") == 0)
    {
        try
        {
            return writeMeshes(argv[2]);
        }
        catch (const std::exception &e)
        {
            std::cerr << "make_franka_collision: " << e.what() << "\n";
            return 1;
        }
    }
    std::cerr << "usage: make_franka_collision meshes OUTPUT_FOLDER\n";
    return 2;
}
