/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <ompl_kef/collision/TriangleMesh.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

namespace ompl_kef
{
    namespace collision
    {
        namespace
        {
            void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent,
                         const Eigen::Vector3d &scale, TriangleMesh &out)
            {
                const aiMatrix4x4 transform = parent * node->mTransformation;
                for (unsigned int m = 0; m < node->mNumMeshes; ++m)
                {
                    const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                    const int offset = static_cast<int>(out.vertices.size());
                    for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D p = transform * mesh->mVertices[v];
                        out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
                    }
                    for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                    {
                        const aiFace &face = mesh->mFaces[f];
                        if (face.mNumIndices == 3)  // points and lines of a mixed file carry no volume
                        {
                            out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                                       offset + static_cast<int>(face.mIndices[1]),
                                                       offset + static_cast<int>(face.mIndices[2]));
                        }
                    }
                }
                for (unsigned int c = 0; c < node->mNumChildren; ++c)
                {
                    collect(scene, node->mChildren[c], transform, scale, out);
                }
            }
        }  // namespace

        std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string &filename, const Eigen::Vector3d &scale)
        {
            if (!std::ifstream(filename))
            {
                throw util::Exception(filename, std::string("cannot read mesh file (") + std::strerror(errno) +
                                                    "); expected an STL, OBJ or DAE file");
            }
            if (!scale.allFinite() || (scale.array() == 0.0).any())
            {
                throw util::Exception(filename, "mesh scale must be finite and non-zero on every axis");
            }
            Assimp::Importer importer;
            // URDF meshes are in the link frame as written: keep a COLLADA file's axes (assimp would otherwise
            // turn a Z_UP file into Y-up); its <unit> scale still applies.
            importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
            const aiScene *scene = importer.ReadFile(
                filename, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
            if (scene == nullptr || scene->mRootNode == nullptr)
            {
                throw util::Exception(filename, std::string("cannot load mesh (assimp: ") + importer.GetErrorString() +
                                                    "); expected an STL, OBJ or DAE file");
            }
            TriangleMesh raw;
            collect(scene, scene->mRootNode, aiMatrix4x4(), scale, raw);
            // Before welding: a NaN key would break the ordering of the map below (and be merged into any vertex).
            for (const Eigen::Vector3d &v : raw.vertices)
            {
                if (!v.allFinite())
                {
                    throw util::Exception(filename, "mesh has a non-finite vertex; expected finite coordinates");
                }
            }
            // Weld vertices at the same position: assimp keeps STL's per-face normals apart, so its own joining
            // leaves every triangle on its own, and connectivity (convex pieces) would be lost.
            auto mesh = std::make_shared<TriangleMesh>();
            std::map<std::array<double, 3>, int> welded;
            std::vector<int> remap(raw.vertices.size());
            for (std::size_t v = 0; v < raw.vertices.size(); ++v)
            {
                const Eigen::Vector3d &p = raw.vertices[v];
                const auto it =
                    welded.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(mesh->vertices.size()));
                if (it.second)
                {
                    mesh->vertices.push_back(p);
                }
                remap[v] = it.first->second;
            }
            for (const Eigen::Vector3i &t : raw.triangles)
            {
                const Eigen::Vector3i w(remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])],
                                        remap[static_cast<std::size_t>(t[2])]);
                if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2])
                {
                    mesh->triangles.push_back(w);
                }
            }
            if (mesh->triangles.empty())
            {
                throw util::Exception(filename, "mesh has no triangles; expected a surface mesh");
            }
            return mesh;
        }

        double pointTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                     const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d n = (b - a).cross(c - a);
            if (n.squaredNorm() > 1e-30)
            {
                const Eigen::Vector3d q = p - n.dot(p - a) / n.squaredNorm() * n;
                if ((b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                    (a - c).cross(q - c).dot(n) >= 0)
                {
                    return (p - q).norm();
                }
            }
            auto segment = [&p](const Eigen::Vector3d &x, const Eigen::Vector3d &y)
            {
                const Eigen::Vector3d d = y - x;
                const double t = d.squaredNorm() > 0 ? std::clamp((p - x).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
                return (x + t * d - p).norm();
            };
            return std::min({segment(a, b), segment(b, c), segment(c, a)});
        }

        double largestSurfaceDeviation(const TriangleMesh &from, const TriangleMesh &to, int steps)
        {
            double worst = 0.0;
            for (const Eigen::Vector3i &t : from.triangles)
            {
                const Eigen::Vector3d &a = from.vertices[t[0]], &b = from.vertices[t[1]], &c = from.vertices[t[2]];
                for (int i = 0; i <= steps; ++i)
                {
                    for (int j = 0; i + j <= steps; ++j)
                    {
                        const Eigen::Vector3d p = a + (b - a) * i / steps + (c - a) * j / steps;
                        double best = std::numeric_limits<double>::infinity();
                        for (const Eigen::Vector3i &s : to.triangles)
                        {
                            best = std::min(best, pointTriangleDistance(p, to.vertices[s[0]], to.vertices[s[1]],
                                                                        to.vertices[s[2]]));
                        }
                        worst = std::max(worst, best);
                    }
                }
            }
            return worst;
        }
    }  // namespace collision
}  // namespace ompl_kef
