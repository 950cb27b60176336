/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// make_franka_collision: writes the Franka Panda collision meshes shipped in meshes/franka_panda/ from Franka's
// published collision meshes (franka_description, Apache-2.0). Run by hand (never at build time), from the source
// tree:
//     build/bin/make_franka_collision ../shared/reference/franka/meshes/collision meshes/franka_panda
//
// The shipped geometry is the published triangles themselves, welded and written as binary STL (the checker builds
// one OBBRSS hierarchy per link from them): it contains every point of every published triangle and lies on the
// published surface. The tool checks that by sampling each published triangle densely and measuring the distance of
// every sample to the written surface, and prints the largest per link. The allowed-collision matrix is made by
// `kef acm` from these meshes (robots/franka_panda/franka_panda.srdf).
//
// One exception: link0's mounting face. The real base ends at z = 0, where it stands on its mount; the published
// mesh puts that face up to 0.033 mm below z = 0 (rounding), so a table top at z = 0 would touch it. The vertices
// within MOUNT_BAND of z = 0 are set to z = MOUNT_LIFT instead (at most 0.083 mm from the published surface).

#include <ompl_kef/collision/TriangleMesh.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{
    using ompl_kef::collision::TriangleMesh;

    constexpr double MOUNT_BAND = 1e-4;   // m: vertices of link0 this close to z = 0 form the mounting face
    constexpr double MOUNT_LIFT = 5e-5;   // m: where the mounting face is put, above a mount at z = 0

    const char *const LINKS[] = {"link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand"};

    void writeBinaryStl(const std::string &path, const TriangleMesh &mesh, const std::string &link)
    {
        std::ofstream out(path, std::ios::binary);
        if (!out)
        {
            throw std::runtime_error(path + ": cannot be written");
        }
        char header[80] = {};
        std::snprintf(header, sizeof(header), "Franka Robotics collision mesh %s, Apache-2.0, see NOTICE",
                      link.c_str());
        out.write(header, 80);
        const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
        out.write(reinterpret_cast<const char *>(&count), 4);
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            const Eigen::Vector3f n = (b - a).cross(c - a).normalized().cast<float>();
            std::array<float, 12> values{n.x(), n.y(), n.z()};
            for (int k = 0; k < 3; ++k)
            {
                for (int j = 0; j < 3; ++j)
                {
                    values[static_cast<std::size_t>(3 + 3 * k + j)] =
                        static_cast<float>(mesh.vertices[t[k]][j]);  // the published values are floats already
                }
            }
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char *>(values.data()), sizeof(values));
            out.write(reinterpret_cast<const char *>(&attributes), 2);
        }
        if (!out.flush())
        {
            throw std::runtime_error(path + ": write failed");
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: make_franka_collision PUBLISHED_MESH_FOLDER OUTPUT_FOLDER\n"
                     "  e.g. make_franka_collision ../shared/reference/franka/meshes/collision meshes/franka_panda\n";
        return 2;
    }
    try
    {
        for (const std::string link : LINKS)
        {
            const std::string in = std::string(argv[1]) + "/" + link + ".stl";
            const std::string out = std::string(argv[2]) + "/" + link + ".stl";
            const auto published = ompl_kef::collision::loadTriangleMesh(in);
            TriangleMesh mesh = *published;
            if (link == "link0")
            {
                for (Eigen::Vector3d &v : mesh.vertices)
                {
                    v.z() = std::abs(v.z()) < MOUNT_BAND ? MOUNT_LIFT : v.z();
                }
            }
            writeBinaryStl(out, mesh, link);
            const auto shipped = ompl_kef::collision::loadTriangleMesh(out);
            std::cout << out << ": " << shipped->triangles.size() << " triangles, " << shipped->vertices.size()
                      << " vertices; largest distance of the published surface from the shipped one "
                      << ompl_kef::collision::largestSurfaceDeviation(*published, *shipped, 12) * 1000.0 << " mm\n";
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "make_franka_collision: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
