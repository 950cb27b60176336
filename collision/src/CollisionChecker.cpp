/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/robots/KinematicTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ompl_kef
{
    namespace collision
    {
        // A named namespace, not an anonymous one: CollisionChecker::Impl, a class with linkage, holds these
        // (a unity build, which includes this file into another, would warn with -Wsubobject-linkage).
        namespace checker_detail
        {
            using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

            /** \brief An FCL geometry with its pose in its frame and its local bounding box. */
            struct PlacedGeometry
            {
                Geometry geometry;
                // For a hierarchy (a non-convex mesh): the convex hull of its vertices, as an fcl::Convex without
                // faces (GJK needs only the support points). Meshes whose hulls are apart are apart: a cheap
                // rejection before the hierarchy's traversal. Else the geometry itself.
                Geometry hull;
                Eigen::Isometry3d origin;
                Eigen::Vector3d localCentre;
                Eigen::Vector3d localHalf;
                int link{-1};
                double boundingRadius{0.0};  // of the geometry about its frame's origin
            };
        }  // namespace checker_detail

        namespace
        {
            using checker_detail::Geometry;
            using checker_detail::PlacedGeometry;

            /** \brief The connected pieces of a mesh (triangles sharing vertices), as local vertex and triangle
                lists, each with whether it is convex (every vertex on the inner side of every face plane). */
            struct MeshPiece
            {
                std::vector<fcl::Vector3d> vertices;
                std::vector<Eigen::Vector3i> triangles;
                bool convex{false};
            };

            std::vector<MeshPiece> splitMesh(const TriangleMesh &mesh)
            {
                // Union-find over the vertices, iterative (no recursion however long a chain) with union by size
                // and path halving. Which vertex ends up a root does not matter: pieces are numbered below in the
                // order of their first triangle.
                std::vector<int> parent(mesh.vertices.size());
                std::vector<int> size(mesh.vertices.size(), 1);
                for (std::size_t i = 0; i < parent.size(); ++i)
                {
                    parent[i] = static_cast<int>(i);
                }
                auto root = [&parent](int v)
                {
                    while (parent[static_cast<std::size_t>(v)] != v)
                    {
                        const auto u = static_cast<std::size_t>(v);
                        parent[u] = parent[static_cast<std::size_t>(parent[u])];
                        v = parent[u];
                    }
                    return v;
                };
                auto unite = [&](int a, int b)
                {
                    a = root(a);
                    b = root(b);
                    if (a == b)
                    {
                        return;
                    }
                    if (size[static_cast<std::size_t>(a)] < size[static_cast<std::size_t>(b)])
                    {
                        std::swap(a, b);
                    }
                    parent[static_cast<std::size_t>(b)] = a;
                    size[static_cast<std::size_t>(a)] += size[static_cast<std::size_t>(b)];
                };
                for (const Eigen::Vector3i &t : mesh.triangles)
                {
                    unite(t[0], t[1]);
                    unite(t[0], t[2]);
                }
                std::map<int, std::size_t> pieceOf;
                std::vector<MeshPiece> pieces;
                std::vector<std::map<int, int>> local;
                for (const Eigen::Vector3i &t : mesh.triangles)
                {
                    const int r = root(t[0]);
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
                for (MeshPiece &piece : pieces)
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
                return pieces;
            }

            /** \brief Builds FCL geometry for shapes. A mesh whose connected pieces are all convex (such as the
                shipped Franka capsules) becomes one fcl::Convex per piece, tested by GJK with its own bounding
                box; any other mesh one OBBRSS hierarchy. Each mesh is converted once per checker. */
            class GeometryBuilder
            {
            public:
                std::vector<PlacedGeometry> place(const Shape &shape, int link)
                {
                    std::vector<PlacedGeometry> placed;
                    for (const Geometry &g : build(shape))
                    {
                        PlacedGeometry p;
                        p.geometry = g;
                        p.hull = g;
                        if (const auto *bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd> *>(g.get()))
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

            private:
                /** \brief The vertices of \p bvh as an fcl::Convex with no faces: FCL then finds support points by
                    a linear search over the vertices (its edge walk needs a convex mesh's faces), which is the
                    support of their convex hull. */
                static Geometry hullOf(const fcl::BVHModel<fcl::OBBRSSd> &bvh)
                {
                    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(bvh.vertices, bvh.vertices + bvh.num_vertices);
                    auto hull = std::make_shared<fcl::Convexd>(vertices, 0, std::make_shared<std::vector<int>>(), false);
                    hull->computeLocalAABB();
                    return hull;
                }

                std::vector<Geometry> build(const Shape &shape)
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
                        throw Exception(shape.meshFile.empty() ? "mesh shape" : shape.meshFile,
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
                            out.push_back(std::make_shared<fcl::Convexd>(
                                vertices, static_cast<int>(piece.triangles.size()), faces, false));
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

                std::map<const TriangleMesh *, std::vector<Geometry>> meshes_;
            };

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

            /** \brief World-aligned box of a local box (centre, half extents) moved by \p pose. */
            inline void worldBox(const Eigen::Isometry3d &pose, const Eigen::Vector3d &centre,
                                 const Eigen::Vector3d &half, Eigen::Vector3d &lo, Eigen::Vector3d &hi)
            {
                const Eigen::Vector3d c = pose * centre;
                const Eigen::Vector3d h = pose.linear().cwiseAbs() * half;
                lo = c - h;
                hi = c + h;
            }

        }  // namespace

        struct CollisionChecker::Impl
        {
            robots::RobotModelConstPtr robot;
            std::vector<checker_detail::PlacedGeometry> linkShapes;
            std::vector<checker_detail::PlacedGeometry> obstacles;
            std::vector<Eigen::Vector3d> obstacleLo, obstacleHi;
            std::vector<std::string> obstacleTypes;  // per scene obstacle
            std::vector<std::string> obstacleNames;  // per scene obstacle ("" for none)
            std::vector<char> contactAllowed;        // per (link, scene obstacle): link * obstacles + obstacle
            std::vector<int> obstacleIndex;          // per FCL obstacle piece: its scene obstacle
            std::string sceneSource;
            CSpaceObstacles cspace;
            std::shared_ptr<const AllowedCollisionMatrix> acm;
            std::vector<std::pair<int, int>> selfPairs;  // shape indices
            CollisionOptions options;
            Eigen::VectorXd reach;

            bool contactIsAllowed(int link, int obstacle) const
            {
                return contactAllowed[static_cast<std::size_t>(link) * obstacleTypes.size() +
                                      static_cast<std::size_t>(obstacle)] != 0;
            }
        };

        struct CollisionData::Impl
        {
            const void *owner{nullptr};  // the CollisionChecker::Impl whose createData() made it
            std::unique_ptr<robots::RobotData> robotData;
            std::vector<fcl::Transform3d, Eigen::aligned_allocator<fcl::Transform3d>> pose;
            std::vector<Eigen::Vector3d> lo, hi;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::DistanceRequestd distanceRequest;
            fcl::DistanceResultd distanceResult;
        };

        CollisionData::CollisionData(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
        CollisionData::~CollisionData() = default;

        namespace
        {
            void checkPadding(double value, const char *name)
            {
                if (!std::isfinite(value) || value < 0.0)
                {
                    throw Exception(std::string("collision ") + name,
                                    std::to_string(value) + " m; expected a finite distance >= 0");
                }
            }

            /** \brief The (link, obstacle) table of the scene's allowed contacts, named by the robot's links and
                the obstacles' names. \throws ompl_kef::Exception naming the entry for an unknown name. */
            std::vector<char> allowedContactTable(const Scene &scene, const robots::RobotModel &model)
            {
                const std::vector<std::string> &links = model.linkNames();
                const std::size_t count = scene.obstacles.size();
                std::vector<char> table(links.size() * count, 0);
                const std::string source = scene.source.empty() ? "scene" : scene.source;
                auto linkIndex = [&](const std::string &name, const std::string &where)
                {
                    const auto it = std::find(links.begin(), links.end(), name);
                    if (it == links.end())
                    {
                        throw Exception(where, "link '" + name + "': robot '" + model.name() +
                                                   "' has no such link; expected one of its " +
                                                   std::to_string(links.size()) + " links");
                    }
                    return static_cast<std::size_t>(it - links.begin());
                };
                for (std::size_t o = 0; o < count; ++o)
                {
                    for (const std::string &link : scene.obstacles[o].touchLinks)
                    {
                        table[linkIndex(link, source + ": obstacles[" + std::to_string(o) + "].touch_links") * count +
                              o] = 1;
                    }
                }
                for (const AllowedContact &c : scene.allowedContacts)
                {
                    const std::string where = c.where.empty() ? source + ": allowed_contacts" : c.where;
                    std::size_t o = 0;
                    while (o < count && (scene.obstacles[o].name.empty() || scene.obstacles[o].name != c.obstacle))
                    {
                        ++o;
                    }
                    if (o == count)
                    {
                        throw Exception(where, "obstacle '" + c.obstacle +
                                                   "': the scene has no obstacle of that name; expected the name "
                                                   "of one of its obstacles");
                    }
                    table[linkIndex(c.link, where) * count + o] = 1;
                }
                return table;
            }
        }  // namespace

        CollisionChecker::CollisionChecker(robots::RobotModelConstPtr robot, RobotGeometry geometry, const Scene &scene,
                                           std::shared_ptr<const AllowedCollisionMatrix> acm,
                                           const CollisionOptions &options)
            : impl_(std::make_unique<Impl>())
        {
            if (!robot)
            {
                throw Exception("CollisionChecker", "null robot model");
            }
            checkPadding(options.padding, "padding");
            checkPadding(options.selfPadding, "self-padding");
            Impl &m = *impl_;
            m.options = options;
            m.robot = std::move(robot);
            const robots::RobotModel &model = *m.robot;
            const int links = static_cast<int>(model.linkNames().size());
            if (!scene.cspaceObstacles.empty() && scene.cspaceObstacles.dimension() != model.dimension())
            {
                throw Exception(scene.source.empty() ? "scene" : scene.source,
                                "cspace_obstacles have " + std::to_string(scene.cspaceObstacles.dimension()) +
                                    " joint coordinates; expected " + std::to_string(model.dimension()) +
                                    " for robot '" + model.name() + "'");
            }
            GeometryBuilder builder;
            for (const RobotGeometry::LinkShape &s : geometry.shapes)
            {
                if (s.link < 0 || s.link >= links)
                {
                    throw Exception("robot '" + model.name() + "'", "collision shape on link index " +
                                                                        std::to_string(s.link) +
                                                                        "; expected an index of linkNames()");
                }
                for (const PlacedGeometry &p : builder.place(s.shape, s.link))
                {
                    m.linkShapes.push_back(p);
                }
            }
            for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
            {
                Shape shape;
                try
                {
                    shape = shapeOf(scene.obstacles[i]);
                }
                catch (const Exception &e)
                {
                    throw Exception(scene.source + ": obstacles[" + std::to_string(i) + "]", e.what());
                }
                for (const PlacedGeometry &p : builder.place(shape, -1))
                {
                    m.obstacles.push_back(p);
                    Eigen::Vector3d lo, hi;
                    worldBox(shape.origin, p.localCentre, p.localHalf, lo, hi);
                    m.obstacleLo.push_back(lo);
                    m.obstacleHi.push_back(hi);
                    m.obstacleIndex.push_back(static_cast<int>(i));
                }
                m.obstacleTypes.push_back(typeName(scene.obstacles[i].type));
                m.obstacleNames.push_back(scene.obstacles[i].name);
            }
            m.contactAllowed = allowedContactTable(scene, model);
            m.sceneSource = scene.source;
            m.cspace = scene.cspaceObstacles;
            m.acm = acm ? std::move(acm) : std::make_shared<AllowedCollisionMatrix>(model);
            if (m.acm->size() != model.linkNames().size())
            {
                throw Exception("robot '" + model.name() + "'", "allowed-collision matrix has " +
                                                                    std::to_string(m.acm->size()) +
                                                                    " links; expected " + std::to_string(links));
            }
            for (std::size_t a = 0; a < m.linkShapes.size(); ++a)
            {
                for (std::size_t b = a + 1; b < m.linkShapes.size(); ++b)
                {
                    if (m.acm->isChecked(m.linkShapes[a].link, m.linkShapes[b].link))
                    {
                        m.selfPairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
                    }
                }
            }

            // Reach of each coordinate. A revolute joint moves a point at most |dtheta| times its distance from
            // the axis; the origin of the joint's child link lies on the axis, and the distance between a link's
            // origin and its parent's does not depend on the other joints, so the sum of those distances along
            // the chain, plus the geometry's radius about the last frame, bounds that distance (evaluated at both
            // bound vectors: prismatic extremes). A prismatic joint moves every point it carries by exactly |dx|
            // (1 m per m). A coordinate that also drives mimic joints adds each joint's bound times |multiplier|.
            // A padded link reaches its padding further from the axis.
            const double grown = std::max(options.padding, options.selfPadding);
            std::vector<double> radius(static_cast<std::size_t>(links), 0.0);
            for (const PlacedGeometry &g : m.linkShapes)
            {
                radius[static_cast<std::size_t>(g.link)] =
                    std::max(radius[static_cast<std::size_t>(g.link)], g.boundingRadius + grown);
            }
            std::vector<double> hop(static_cast<std::size_t>(links), 0.0);  // |o_link - o_parent|
            if (links > 0)
            {
                auto data = model.createData();
                for (const Eigen::VectorXd &q : {model.lowerBounds(), model.upperBounds()})
                {
                    const auto &frames = robots::computeLinkFrames(model, *data, q);
                    for (int l = 0; l < links; ++l)
                    {
                        const int p = model.linkParents()[static_cast<std::size_t>(l)];
                        if (p >= 0)
                        {
                            hop[static_cast<std::size_t>(l)] = std::max(
                                hop[static_cast<std::size_t>(l)], (frames[static_cast<std::size_t>(l)].translation() -
                                                                   frames[static_cast<std::size_t>(p)].translation())
                                                                      .norm());
                        }
                    }
                }
            }
            // The joints that move links: a KinematicTree lists its moving bodies (planned and mimic joints, with
            // their type and multiplier); any other model is taken as one revolute joint per coordinate, moving
            // jointLinks()[k].
            struct Driver
            {
                unsigned int coordinate;
                int link;     // the joint's child link
                double gain;  // |multiplier|
                bool prismatic;
            };
            std::vector<Driver> drivers;
            if (const auto *tree = dynamic_cast<const robots::KinematicTree *>(&model))
            {
                const std::vector<robots::TreeLink> &treeLinks = tree->links();
                for (std::size_t b = 0; b < tree->bodies().size(); ++b)
                {
                    const robots::TreeBody &body = tree->bodies()[b];
                    if (body.coordinate < 0)
                    {
                        continue;
                    }
                    // The body's child link: the one of its links whose parent link is on another body.
                    for (int l = 0; l < links; ++l)
                    {
                        const int p = model.linkParents()[static_cast<std::size_t>(l)];
                        if (treeLinks[static_cast<std::size_t>(l)].body == static_cast<int>(b) &&
                            (p < 0 || treeLinks[static_cast<std::size_t>(p)].body != static_cast<int>(b)))
                        {
                            drivers.push_back(Driver{static_cast<unsigned int>(body.coordinate), l,
                                                     std::abs(body.multiplier), body.prismatic});
                            break;
                        }
                    }
                }
            }
            else if (!model.jointLinks().empty())
            {
                for (unsigned int k = 0; k < model.dimension(); ++k)
                {
                    drivers.push_back(Driver{k, model.jointLinks()[k], 1.0, false});
                }
            }
            m.reach = Eigen::VectorXd::Zero(model.dimension());
            Eigen::VectorXd along(model.dimension());  // per coordinate, the bound for one link
            for (int l = 0; l < links; ++l)
            {
                along.setZero();
                for (const Driver &j : drivers)
                {
                    double path = 0.0;
                    int at = l;
                    while (at >= 0 && at != j.link)
                    {
                        path += hop[static_cast<std::size_t>(at)];
                        at = model.linkParents()[static_cast<std::size_t>(at)];
                    }
                    if (at == j.link)
                    {
                        const double bound = j.prismatic ? 1.0 : path + radius[static_cast<std::size_t>(l)];
                        along[j.coordinate] += j.gain * bound;
                    }
                }
                m.reach = m.reach.cwiseMax(along);
            }
        }

        CollisionChecker::~CollisionChecker() = default;

        std::unique_ptr<CollisionData> CollisionChecker::createData() const
        {
            auto d = std::make_unique<CollisionData::Impl>();
            d->owner = impl_.get();
            d->robotData = impl_->robot->createData();
            d->pose.resize(impl_->linkShapes.size(), fcl::Transform3d::Identity());
            d->lo.resize(impl_->linkShapes.size());
            d->hi.resize(impl_->linkShapes.size());
            d->request = fcl::CollisionRequestd(1, false);
            return std::unique_ptr<CollisionData>(new CollisionData(std::move(d)));
        }

        CollisionData::Impl &CollisionChecker::ownData(CollisionData &data) const
        {
            if (data.impl_->owner != impl_.get())
            {
                // Its buffers are sized for the other checker's shapes: using them would write past their end.
                throw Exception("collision data",
                                "made by another CollisionChecker; expected one from this "
                                "checker's createData() (one per thread)");
            }
            return *data.impl_;
        }

        namespace
        {
            bool narrowPhase(const fcl::CollisionRequestd &request, fcl::CollisionResultd &result,
                             const fcl::CollisionGeometryd *a, const fcl::Transform3d &ta,
                             const fcl::CollisionGeometryd *b, const fcl::Transform3d &tb)
            {
                result.clear();
                return fcl::collide(a, ta, b, tb, request, result) > 0;
            }

            /** \brief FCL's requests and results of one thread. */
            struct Queries
            {
                const fcl::CollisionRequestd &request;
                fcl::CollisionResultd &result;
                const fcl::DistanceRequestd &distanceRequest;
                fcl::DistanceResultd &distanceResult;
            };

            /** \brief Whether two geometries touch or come nearer than \p margin (m). */
            bool touches(const Queries &f, const fcl::CollisionGeometryd *a, const fcl::Transform3d &ta,
                         const fcl::CollisionGeometryd *b, const fcl::Transform3d &tb, double margin)
            {
                if (narrowPhase(f.request, f.result, a, ta, b, tb))
                {
                    return true;
                }
                if (margin <= 0.0)
                {
                    return false;
                }
                f.distanceResult.clear();
                return fcl::distance(a, ta, b, tb, f.distanceRequest, f.distanceResult) < margin;
            }

            /** \brief Whether the oriented boxes of \p a and \p b (their local boxes) at their poses are
                more than \p margin apart along one of their 15 separating axes (Gottschalk's test): a cheap
                rejection before FCL's narrow phase, whose own first test is the same one on its root volumes. */
            bool obbsSeparated(const Eigen::Isometry3d &poseA, const checker_detail::PlacedGeometry &a,
                               const Eigen::Isometry3d &poseB, const checker_detail::PlacedGeometry &b, double margin)
            {
                const Eigen::Vector3d &ha = a.localHalf, &hb = b.localHalf;
                const Eigen::Matrix3d R = poseA.linear().transpose() * poseB.linear();  // B's axes in A's frame
                const Eigen::Vector3d t = poseA.linear().transpose() * (poseB * b.localCentre - poseA * a.localCentre);
                const Eigen::Matrix3d A = R.cwiseAbs().array() + 1e-12;
                for (int i = 0; i < 3; ++i)
                {
                    if (std::abs(t[i]) > ha[i] + A.row(i).dot(hb) + margin ||
                        std::abs(R.col(i).dot(t)) > A.col(i).dot(ha) + hb[i] + margin)
                    {
                        return true;
                    }
                }
                for (int i = 0; i < 3; ++i)
                {
                    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
                    for (int j = 0; j < 3; ++j)
                    {
                        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
                        const double ra = ha[i1] * A(i2, j) + ha[i2] * A(i1, j);
                        const double rb = hb[j1] * A(i, j2) + hb[j2] * A(i, j1);
                        if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb + margin)
                        {
                            return true;
                        }
                    }
                }
                return false;
            }

            /** \brief Whether the convex hulls of \p a and \p b touch or come within \p margin (true when neither
                is a hierarchy: the full test follows anyway). */
            bool hullsMeet(const Queries &f, const checker_detail::PlacedGeometry &a, const Eigen::Isometry3d &ta,
                           const checker_detail::PlacedGeometry &b, const Eigen::Isometry3d &tb, double margin)
            {
                if (a.hull == a.geometry && b.hull == b.geometry)
                {
                    return true;
                }
                return touches(f, a.hull.get(), ta, b.hull.get(), tb, margin);
            }

            /** \brief Whether two world boxes come within \p margin of each other. */
            inline bool overlapWithin(const Eigen::Vector3d &loA, const Eigen::Vector3d &hiA,
                                      const Eigen::Vector3d &loB, const Eigen::Vector3d &hiB, double margin)
            {
                return (loA.array() <= hiB.array() + margin).all() && (loB.array() <= hiA.array() + margin).all();
            }
        }  // namespace

        bool CollisionChecker::isColliding(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                           CollisionReport *report) const
        {
            const Impl &m = *impl_;
            CollisionData::Impl &d = ownData(data);
            CollisionReport found;
            auto hit = [&](CollisionReport r)
            {
                if (report != nullptr)
                {
                    *report = r;
                }
                return true;
            };
            if (q.size() != static_cast<Eigen::Index>(m.robot->dimension()) || !q.allFinite())
            {
                found.kind = CollisionReport::Kind::INVALID;
                return hit(found);
            }
            if (m.cspace.contains(q))
            {
                found.kind = CollisionReport::Kind::CSPACE;
                return hit(found);
            }
            if (report != nullptr)
            {
                *report = CollisionReport{};
            }
            if (m.linkShapes.empty())
            {
                return false;
            }
            const auto &frames = robots::computeLinkFrames(*m.robot, *d.robotData, q);
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                const PlacedGeometry &g = m.linkShapes[s];
                const Eigen::Isometry3d world = frames[static_cast<std::size_t>(g.link)] * g.origin;
                d.pose[s] = world;
                worldBox(world, g.localCentre, g.localHalf, d.lo[s], d.hi[s]);
            }
            const double padding = m.options.padding, selfPadding = m.options.selfPadding;
            const Queries queries{d.request, d.result, d.distanceRequest, d.distanceResult};
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                for (std::size_t o = 0; o < m.obstacles.size(); ++o)
                {
                    const PlacedGeometry &g = m.linkShapes[s], &h = m.obstacles[o];
                    if (overlapWithin(d.lo[s], d.hi[s], m.obstacleLo[o], m.obstacleHi[o], padding) &&
                        !m.contactIsAllowed(g.link, m.obstacleIndex[o]) &&
                        !obbsSeparated(d.pose[s], g, h.origin, h, padding) &&
                        hullsMeet(queries, g, d.pose[s], h, h.origin, padding) &&
                        touches(queries, m.linkShapes[s].geometry.get(), d.pose[s], m.obstacles[o].geometry.get(),
                                m.obstacles[o].origin, padding))
                    {
                        found.kind = CollisionReport::Kind::SCENE;
                        found.linkA = m.linkShapes[s].link;
                        found.obstacle = m.obstacleIndex[o];
                        return hit(found);
                    }
                }
            }
            for (const auto &[a, b] : m.selfPairs)
            {
                const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                const PlacedGeometry &ga = m.linkShapes[ua], &gb = m.linkShapes[ub];
                if (overlapWithin(d.lo[ua], d.hi[ua], d.lo[ub], d.hi[ub], selfPadding) &&
                    !obbsSeparated(d.pose[ua], ga, d.pose[ub], gb, selfPadding) &&
                    hullsMeet(queries, ga, d.pose[ua], gb, d.pose[ub], selfPadding) &&
                    touches(queries, ga.geometry.get(), d.pose[ua], gb.geometry.get(), d.pose[ub], selfPadding))
                {
                    found.kind = CollisionReport::Kind::SELF;
                    found.linkA = m.linkShapes[ua].link;
                    found.linkB = m.linkShapes[ub].link;
                    return hit(found);
                }
            }
            return false;
        }

        double CollisionChecker::clearance(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (isColliding(data, q))
            {
                return 0.0;  // isColliding also placed every shape at q
            }
            const Impl &m = *impl_;
            CollisionData::Impl &d = ownData(data);
            double best = std::numeric_limits<double>::infinity();
            auto measure = [&](const fcl::CollisionGeometryd *a, const fcl::Transform3d &ta,
                               const fcl::CollisionGeometryd *b, const fcl::Transform3d &tb, double margin)
            {
                d.distanceResult.clear();
                best = std::min(best, fcl::distance(a, ta, b, tb, d.distanceRequest, d.distanceResult) - margin);
            };
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                for (std::size_t o = 0; o < m.obstacles.size(); ++o)
                {
                    if (!m.contactIsAllowed(m.linkShapes[s].link, m.obstacleIndex[o]))
                    {
                        measure(m.linkShapes[s].geometry.get(), d.pose[s], m.obstacles[o].geometry.get(),
                                m.obstacles[o].origin, m.options.padding);
                    }
                }
            }
            for (const auto &[a, b] : m.selfPairs)
            {
                const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                measure(m.linkShapes[ua].geometry.get(), d.pose[ua], m.linkShapes[ub].geometry.get(), d.pose[ub],
                        m.options.selfPadding);
            }
            return std::max(0.0, best);
        }

        bool CollisionChecker::linksCollide(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q, int a,
                                            int b) const
        {
            const Impl &m = *impl_;
            CollisionData::Impl &d = ownData(data);
            const auto &frames = robots::computeLinkFrames(*m.robot, *d.robotData, q);
            for (const PlacedGeometry &ga : m.linkShapes)
            {
                if (ga.link != a)
                {
                    continue;
                }
                for (const PlacedGeometry &gb : m.linkShapes)
                {
                    if (gb.link == b && narrowPhase(d.request, d.result, ga.geometry.get(),
                                                    frames[static_cast<std::size_t>(a)] * ga.origin, gb.geometry.get(),
                                                    frames[static_cast<std::size_t>(b)] * gb.origin))
                    {
                        return true;
                    }
                }
            }
            return false;
        }

        void CollisionChecker::collidingLinkPairs(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                  std::vector<std::pair<int, int>> &pairs) const
        {
            const Impl &m = *impl_;
            CollisionData::Impl &d = ownData(data);
            pairs.clear();
            if (q.size() != static_cast<Eigen::Index>(m.robot->dimension()) || !q.allFinite())
            {
                return;
            }
            const Queries queries{d.request, d.result, d.distanceRequest, d.distanceResult};
            const auto &frames = robots::computeLinkFrames(*m.robot, *d.robotData, q);
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                const PlacedGeometry &g = m.linkShapes[s];
                d.pose[s] = frames[static_cast<std::size_t>(g.link)] * g.origin;
                worldBox(d.pose[s], g.localCentre, g.localHalf, d.lo[s], d.hi[s]);
            }
            for (const auto &[a, b] : m.selfPairs)
            {
                const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                const std::pair<int, int> links(std::min(m.linkShapes[ua].link, m.linkShapes[ub].link),
                                                std::max(m.linkShapes[ua].link, m.linkShapes[ub].link));
                if (std::find(pairs.begin(), pairs.end(), links) == pairs.end() &&
                    overlapWithin(d.lo[ua], d.hi[ua], d.lo[ub], d.hi[ub], m.options.selfPadding) &&
                    hullsMeet(queries, m.linkShapes[ua], d.pose[ua], m.linkShapes[ub], d.pose[ub],
                              m.options.selfPadding) &&
                    touches(queries, m.linkShapes[ua].geometry.get(), d.pose[ua], m.linkShapes[ub].geometry.get(),
                            d.pose[ub], m.options.selfPadding))
                {
                    pairs.push_back(links);
                }
            }
        }

        std::string CollisionChecker::describe(const CollisionReport &r) const
        {
            const auto &names = impl_->robot->linkNames();
            auto link = [&](int i) { return "link '" + names[static_cast<std::size_t>(i)] + "'"; };
            const std::string scene = impl_->sceneSource.empty() ? "the scene" : impl_->sceneSource;
            switch (r.kind)
            {
                case CollisionReport::Kind::NONE:
                    return "collision-free";
                case CollisionReport::Kind::INVALID:
                    return "not a valid configuration (not finite or wrong size)";
                case CollisionReport::Kind::CSPACE:
                    return "inside a C-space obstacle of " + scene;
                case CollisionReport::Kind::SCENE:
                {
                    const std::string &name = impl_->obstacleNames[static_cast<std::size_t>(r.obstacle)];
                    return link(r.linkA) + " touches obstacle " + std::to_string(r.obstacle) +
                           (name.empty() ? "" : " '" + name + "'") + " (" +
                           impl_->obstacleTypes[static_cast<std::size_t>(r.obstacle)] + ") of " + scene;
                }
                case CollisionReport::Kind::SELF:
                    break;
            }
            return link(r.linkA) + " touches " + link(r.linkB) + " (self-collision)";
        }

        const robots::RobotModelConstPtr &CollisionChecker::robot() const
        {
            return impl_->robot;
        }

        const AllowedCollisionMatrix &CollisionChecker::allowedCollisions() const
        {
            return *impl_->acm;
        }

        const CollisionOptions &CollisionChecker::options() const
        {
            return impl_->options;
        }

        const Eigen::VectorXd &CollisionChecker::jointReach() const
        {
            return impl_->reach;
        }
    }  // namespace collision
}  // namespace ompl_kef
