/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/collision/TriangleMesh.h>
#include <ompl_kef/util/Exception.h>

#include <fstream>

using ompl_kef::collision::largestSurfaceDeviation;
using ompl_kef::collision::loadTriangleMesh;
using ompl_kef::collision::pointTriangleDistance;
using ompl_kef::collision::TriangleMesh;

namespace
{
    std::string writeFile(const std::string &name, const std::string &text)
    {
        const std::string path = testing::TempDir() + name;
        std::ofstream(path) << text;
        return path;
    }

    const char *TETRAHEDRON_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}  // namespace

TEST(TriangleMesh, LoadsObjAndAsciiStlWithScale)
{
    const auto obj = loadTriangleMesh(writeFile("tet.obj", TETRAHEDRON_OBJ), Eigen::Vector3d(2, 3, 4));
    EXPECT_EQ(obj->triangles.size(), 4u);
    Eigen::Vector3d maxCorner = Eigen::Vector3d::Zero();
    for (const auto &v : obj->vertices)
    {
        maxCorner = maxCorner.cwiseMax(v);
    }
    EXPECT_TRUE(maxCorner.isApprox(Eigen::Vector3d(2, 3, 4)));

    const auto stl = loadTriangleMesh(writeFile("tri.stl",
                                                "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                                "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n"));
    EXPECT_EQ(stl->triangles.size(), 1u);
}

TEST(TriangleMesh, LoadsColladaWithUnitAndNodeTransform)
{
    // A triangle in millimetres under a node translated by 1000 mm along x.
    const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 100 0 0 0 100 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><translate>1000 0 0</translate>
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
    const auto mesh = loadTriangleMesh(writeFile("tri.dae", dae));
    ASSERT_EQ(mesh->triangles.size(), 1u);
    Eigen::Vector3d maxCorner = Eigen::Vector3d::Constant(-1e9);
    for (const auto &v : mesh->vertices)
    {
        maxCorner = maxCorner.cwiseMax(v);
    }
    EXPECT_NEAR(maxCorner.x(), 1.1, 1e-6);
    EXPECT_NEAR(maxCorner.y(), 0.1, 1e-6);
}

TEST(TriangleMesh, BadFiles)
{
    auto expectError = [](const std::string &path, const std::string &needle)
    {
        try
        {
            loadTriangleMesh(path);
            FAIL() << path;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError("/nonexistent/mesh.stl", "cannot read mesh file");
    expectError(writeFile("garbage.stl", "this is not a mesh at all"), "");
    expectError(writeFile("unknown.xyz123", "1 2 3\n"), "");
    EXPECT_THROW(loadTriangleMesh(writeFile("tet2.obj", TETRAHEDRON_OBJ), Eigen::Vector3d(1, 0, 1)),
                 ompl_kef::util::Exception);
}

TEST(TriangleMesh, NonFiniteVertexIsRefusedBeforeWelding)
{
    // A NaN vertex must not reach the welding map (NaN breaks its ordering and could be merged into another
    // vertex): the mesh is refused, naming the file.
    const std::string path =
        writeFile("nan_tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    try
    {
        loadTriangleMesh(path);
        FAIL() << "no exception for " << path;
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("non-finite vertex"), std::string::npos) << e.what();
    }
}

TEST(TriangleMesh, SurfaceDeviationMeasuresHowFarOneSurfaceStraysFromAnother)
{
    // A unit right triangle against itself, against a copy 1 cm above it, and against its own corner region.
    TriangleMesh flat;
    flat.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
    flat.triangles = {Eigen::Vector3i(0, 1, 2)};
    TriangleMesh lifted = flat;
    for (Eigen::Vector3d &v : lifted.vertices)
    {
        v.z() += 0.01;
    }
    TriangleMesh corner = flat;
    corner.vertices[1] = Eigen::Vector3d(0.5, 0, 0);
    corner.vertices[2] = Eigen::Vector3d(0, 0.5, 0);
    EXPECT_NEAR(largestSurfaceDeviation(flat, flat, 8), 0.0, 1e-15);
    EXPECT_NEAR(largestSurfaceDeviation(flat, lifted, 8), 0.01, 1e-12);
    EXPECT_NEAR(largestSurfaceDeviation(corner, flat, 8), 0.0, 1e-15);  // inside it
    EXPECT_NEAR(largestSurfaceDeviation(flat, corner, 8), 0.5, 1e-12);  // (1, 0) is 0.5 from (0.5, 0)
    EXPECT_NEAR(pointTriangleDistance(Eigen::Vector3d(2, 0, 0), flat.vertices[0], flat.vertices[1], flat.vertices[2]),
                1.0, 1e-15);
}
