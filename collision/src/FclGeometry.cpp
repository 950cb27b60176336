/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "FclGeometry.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>

namespace ompl_kef
{
    namespace collision
    {
        namespace checker_detail
        {
            namespace
            {

                /** \brief The connected pieces of a mesh (triangles sharing vertices), as local vertex and triangle
                    lists, each with whether it is convex (every vertex on the inner side of every face plane). */
                struct MeshPiece
                {
                    std::vector<fcl::Vector3d> vertices;
                    std::vector<Eigen::Vector3i> triangles;
                    bool convex{false};
                };

                /** \brief Union-find over the vertices, iterative (no recursion however long a chain) with union
                    by size and path halving. */
                class VertexSets
                {
                public:
                    explicit VertexSets(std::size_t count) : parent_(count), size_(count, 1)
                    {
                        for (std::size_t i = 0; i < parent_.size(); ++i)
                        {
                            parent_[i] = static_cast<int>(i);
                        }
                    }

                    /** \brief The representative of \p v's set. */
                    int root(int v)
                    {
                        while (parent_[static_cast<std::size_t>(v)] != v)
                        {
                            const auto u = static_cast<std::size_t>(v);
                            parent_[u] = parent_[static_cast<std::size_t>(parent_[u])];
                            v = parent_[u];
                        }
                        return v;
                    }

                    /** \brief Joins the sets of \p a and \p b. */
                    void unite(int a, int b)
                    {
                        a = root(a);
                        b = root(b);
                        if (a == b)
                        {
                            return;
                        }
                        if (size_[static_cast<std::size_t>(a)] < size_[static_cast<std::size_t>(b)])
                        {
                            std::swap(a, b);
                        }
                        parent_[static_cast<std::size_t>(b)] = a;
                        size_[static_cast<std::size_t>(a)] += size_[static_cast<std::size_t>(b)];
                    }

                private:
                    std::vector<int> parent_;
                    std::vector<int> size_;
                };

                /** \brief The triangles of \p mesh grouped by the set of their vertices, with local vertex lists;
                    pieces are numbered in the order of their first triangle (which vertex is a set's root does not
                    matter). */
                std::vector<MeshPiece> collectPieces(const TriangleMesh &mesh, VertexSets &sets)
                {
                    std::map<int, std::size_t> pieceOf;
                    std::vector<MeshPiece> pieces;
                    std::vector<std::map<int, int>> local;
                    for (const Eigen::Vector3i &t : mesh.triangles)
                    {
                        const int r = sets.root(t[0]);
                        auto it = pieceOf.find(r);
                        if (it == pieceOf.end())
                        {
                            it = pieceOf.emplace(r, pieces.size()).first;
                            pieces.emplace_back();
                            local.emplace_back();
                        }
                        MeshPiece &piece = pieces[it->second];
                        std::map<int, int> &index = local[it->second];
                        Eigen::Vector3i lt;
                        for (int k = 0; k < 3; ++k)
                        {
                            auto found = index.find(t[k]);
                            if (found == index.end())
                            {
                                found = index.emplace(t[k], static_cast<int>(piece.vertices.size())).first;
                                piece.vertices.push_back(mesh.vertices[static_cast<std::size_t>(t[k])]);
                            }
                            lt[k] = found->second;
                        }
                        piece.triangles.push_back(lt);
                    }
                    return pieces;
                }

                /** \brief Sets piece.convex, orienting its triangles outward (from the centroid) until one shows
                    it is not convex. */
                void classifyConvex(MeshPiece &piece)
                {
                    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
                    for (const auto &v : piece.vertices)
                    {
                        centroid += v;
                    }
                    centroid /= static_cast<double>(piece.vertices.size());
                    double extent = 0.0;
                    for (const auto &v : piece.vertices)
                    {
                        extent = std::max(extent, (v - centroid).norm());
                    }
                    piece.convex = piece.triangles.size() >= 4 && extent > 0.0;
                    for (Eigen::Vector3i &t : piece.triangles)
                    {
                        const Eigen::Vector3d &a = piece.vertices[t[0]], &b = piece.vertices[t[1]],
                                              &c = piece.vertices[t[2]];
                        Eigen::Vector3d n = (b - a).cross(c - a);
                        if (n.norm() < 1e-14)
                        {
                            continue;  // a degenerate triangle bounds nothing
                        }
                        n.normalize();
                        if (n.dot(a - centroid) < 0.0)
                        {
                            std::swap(t[1], t[2]);  // orient outward
                            n = -n;
                        }
                        for (const auto &v : piece.vertices)
                        {
                            if (n.dot(v - a) > 1e-6 * extent)  // float vertices of planar quads
                            {
                                piece.convex = false;
                                break;
                            }
                        }
                        if (!piece.convex)
                        {
                            break;
                        }
                    }
                }

                std::vector<MeshPiece> splitMesh(const TriangleMesh &mesh)
                {
                    VertexSets sets(mesh.vertices.size());
                    for (const Eigen::Vector3i &t : mesh.triangles)
                    {
                        sets.unite(t[0], t[1]);
                        sets.unite(t[0], t[2]);
                    }
                    std::vector<MeshPiece> pieces = collectPieces(mesh, sets);
                    for (MeshPiece &piece : pieces)
                    {
                        classifyConvex(piece);
                    }
                    return pieces;
                }

                /** \brief The vertices of \p bvh as an fcl::Convex with no faces: FCL then finds support points by
                    a linear search over the vertices (its edge walk needs a convex mesh's faces), which is the
                    support of their convex hull. */
                Geometry hullOf(const fcl::BVHModel<fcl::OBBRSSd> &bvh)
                {
                    auto vertices =
                        std::make_shared<std::vector<fcl::Vector3d>>(bvh.vertices, bvh.vertices + bvh.num_vertices);
                    auto hull =
                        std::make_shared<fcl::Convexd>(vertices, 0, std::make_shared<std::vector<int>>(), false);
                    hull->computeLocalAABB();
                    return hull;
                }
            }  // namespace

            std::vector<PlacedGeometry> GeometryBuilder::place(const Shape &shape, int link)
            {
                std::vector<PlacedGeometry> placed;
                for (const Geometry &g : build(shape))
                {
                    PlacedGeometry p;
                    p.geometry = g;
                    p.hull = g;
                    // The hull's support is a linear search: worth it for link-sized meshes, not for a room's.
                    const auto *bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd> *>(g.get());
                    if (bvh != nullptr && bvh->num_vertices <= MAX_HULL_VERTICES)
                    {
                        p.hull = hullOf(*bvh);
                    }
                    p.geometry->computeLocalAABB();
                    const fcl::AABBd &box = p.geometry->aabb_local;
                    p.localCentre = 0.5 * (box.min_ + box.max_);
                    p.localHalf = 0.5 * (box.max_ - box.min_);
                    p.origin = shape.origin;
                    p.link = link;
                    p.boundingRadius = (shape.origin * p.localCentre).norm() + p.localHalf.norm();
                    placed.push_back(p);
                }
                return placed;
            }

            std::vector<Geometry> GeometryBuilder::build(const Shape &shape)
            {
                switch (shape.type)
                {
                    case Shape::Type::BOX:
                        return {std::make_shared<fcl::Boxd>(shape.size)};
                    case Shape::Type::SPHERE:
                        return {std::make_shared<fcl::Sphered>(shape.radius)};
                    case Shape::Type::CYLINDER:
                        return {std::make_shared<fcl::Cylinderd>(shape.radius, shape.length)};
                    case Shape::Type::CAPSULE:
                        return {std::make_shared<fcl::Capsuled>(shape.radius, shape.length)};
                    case Shape::Type::MESH:
                        break;
                }
                if (!shape.mesh)
                {
                    throw util::Exception(shape.meshFile.empty() ? "mesh shape" : shape.meshFile,
                                          "mesh shape without triangles; expected a loaded mesh");
                }
                auto it = meshes_.find(shape.mesh.get());
                if (it != meshes_.end())
                {
                    return it->second;
                }
                const std::vector<MeshPiece> pieces = splitMesh(*shape.mesh);
                std::vector<Geometry> out;
                if (std::all_of(pieces.begin(), pieces.end(), [](const MeshPiece &p) { return p.convex; }))
                {
                    for (const MeshPiece &piece : pieces)
                    {
                        auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(piece.vertices);
                        auto faces = std::make_shared<std::vector<int>>();
                        for (const Eigen::Vector3i &t : piece.triangles)
                        {
                            faces->insert(faces->end(), {3, t[0], t[1], t[2]});
                        }
                        out.push_back(std::make_shared<fcl::Convexd>(vertices, static_cast<int>(piece.triangles.size()),
                                                                     faces, false));
                    }
                }
                else
                {
                    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                    std::vector<fcl::Vector3d> points(shape.mesh->vertices.begin(), shape.mesh->vertices.end());
                    std::vector<fcl::Triangle> triangles;
                    triangles.reserve(shape.mesh->triangles.size());
                    for (const Eigen::Vector3i &t : shape.mesh->triangles)
                    {
                        triangles.emplace_back(t[0], t[1], t[2]);
                    }
                    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
                    bvh->addSubModel(points, triangles);
                    bvh->endModel();
                    out.push_back(bvh);
                }
                meshes_.emplace(shape.mesh.get(), out);
                return out;
            }

            Shape shapeOf(const WorkspaceObstacle &o)
            {
                Shape s;
                s.origin = o.pose;
                switch (o.type)
                {
                    case WorkspaceObstacle::Type::BOX:
                        s.type = Shape::Type::BOX;
                        s.size = o.size;
                        break;
                    case WorkspaceObstacle::Type::SPHERE:
                        s.type = Shape::Type::SPHERE;
                        s.radius = o.radius;
                        break;
                    case WorkspaceObstacle::Type::CYLINDER:
                        s.type = Shape::Type::CYLINDER;
                        s.radius = o.radius;
                        s.length = o.length;
                        break;
                    case WorkspaceObstacle::Type::MESH:
                        s.type = Shape::Type::MESH;
                        s.meshFile = o.meshFile;
                        s.mesh = loadTriangleMesh(o.meshFile, o.scale);
                        break;
                }
                return s;
            }

            const char *typeName(WorkspaceObstacle::Type t)
            {
                switch (t)
                {
                    case WorkspaceObstacle::Type::BOX:
                        return "box";
                    case WorkspaceObstacle::Type::SPHERE:
                        return "sphere";
                    case WorkspaceObstacle::Type::CYLINDER:
                        return "cylinder";
                    case WorkspaceObstacle::Type::MESH:
                        break;
                }
                return "mesh";
            }
        }  // namespace checker_detail
    }      // namespace collision
}  // namespace ompl_kef
