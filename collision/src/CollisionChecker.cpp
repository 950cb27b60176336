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
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "FclGeometry.h"

namespace ompl_kef
{
    namespace collision
    {
        using checker_detail::GeometryBuilder;
        using checker_detail::PlacedGeometry;
        using checker_detail::shapeOf;
        using checker_detail::typeName;
        using checker_detail::worldBox;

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

            /** \brief The FCL pieces of every shape of \p geometry into linkShapes; throws for a shape on a
                link the robot does not have. */
            void addLinkShapes(const RobotGeometry &geometry, GeometryBuilder &builder);

            /** \brief The FCL pieces of the scene's obstacles into obstacles, with their world boxes and the
                per-obstacle type and name; throws naming the obstacle a shape cannot be made for. */
            void addObstacles(const Scene &scene, GeometryBuilder &builder);

            /** \brief Keeps \p matrix (a default matrix when null) and lists the pairs of link shapes it
                checks; throws when its size is not the robot's link count. */
            void setAllowedCollisions(std::shared_ptr<const AllowedCollisionMatrix> matrix);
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
                    throw util::Exception(std::string("collision ") + name,
                                          std::to_string(value) + " m; expected a finite distance >= 0");
                }
            }

            /** \brief The (link, obstacle) table of the scene's allowed contacts, named by the robot's links and
                the obstacles' names. \throws ompl_kef::util::Exception naming the entry for an unknown name. */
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
                        throw util::Exception(where, "link '" + name + "': robot '" + model.name() +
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
                        throw util::Exception(where, "obstacle '" + c.obstacle +
                                                         "': the scene has no obstacle of that name; expected the name "
                                                         "of one of its obstacles");
                    }
                    table[linkIndex(c.link, where) * count + o] = 1;
                }
                return table;
            }
        }  // namespace

        void CollisionChecker::Impl::addLinkShapes(const RobotGeometry &geometry, GeometryBuilder &builder)
        {
            const robots::RobotModel &model = *robot;
            const int links = static_cast<int>(model.linkNames().size());
            for (const RobotGeometry::LinkShape &s : geometry.shapes)
            {
                if (s.link < 0 || s.link >= links)
                {
                    throw util::Exception("robot '" + model.name() + "'", "collision shape on link index " +
                                                                              std::to_string(s.link) +
                                                                              "; expected an index of linkNames()");
                }
                for (const PlacedGeometry &p : builder.place(s.shape, s.link))
                {
                    linkShapes.push_back(p);
                }
            }
        }

        void CollisionChecker::Impl::addObstacles(const Scene &scene, GeometryBuilder &builder)
        {
            for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
            {
                Shape shape;
                try
                {
                    shape = shapeOf(scene.obstacles[i]);
                }
                catch (const util::Exception &e)
                {
                    throw util::Exception(scene.source + ": obstacles[" + std::to_string(i) + "]", e.what());
                }
                for (const PlacedGeometry &p : builder.place(shape, -1))
                {
                    obstacles.push_back(p);
                    Eigen::Vector3d lo, hi;
                    worldBox(shape.origin, p.localCentre, p.localHalf, lo, hi);
                    obstacleLo.push_back(lo);
                    obstacleHi.push_back(hi);
                    obstacleIndex.push_back(static_cast<int>(i));
                }
                obstacleTypes.push_back(typeName(scene.obstacles[i].type));
                obstacleNames.push_back(scene.obstacles[i].name);
            }
        }

        void CollisionChecker::Impl::setAllowedCollisions(std::shared_ptr<const AllowedCollisionMatrix> matrix)
        {
            const robots::RobotModel &model = *robot;
            const int links = static_cast<int>(model.linkNames().size());
            acm = matrix ? std::move(matrix) : std::make_shared<AllowedCollisionMatrix>(model);
            if (acm->size() != model.linkNames().size())
            {
                throw util::Exception("robot '" + model.name() + "'", "allowed-collision matrix has " +
                                                                          std::to_string(acm->size()) +
                                                                          " links; expected " + std::to_string(links));
            }
            for (std::size_t a = 0; a < linkShapes.size(); ++a)
            {
                for (std::size_t b = a + 1; b < linkShapes.size(); ++b)
                {
                    if (acm->isChecked(linkShapes[a].link, linkShapes[b].link))
                    {
                        selfPairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
                    }
                }
            }
        }

        CollisionChecker::CollisionChecker(robots::RobotModelConstPtr robot, RobotGeometry geometry, const Scene &scene,
                                           std::shared_ptr<const AllowedCollisionMatrix> acm,
                                           const CollisionOptions &options)
            : impl_(std::make_unique<Impl>())
        {
            if (!robot)
            {
                throw util::Exception("CollisionChecker", "null robot model");
            }
            checkPadding(options.padding, "padding");
            checkPadding(options.selfPadding, "self-padding");
            Impl &m = *impl_;
            m.options = options;
            m.robot = std::move(robot);
            const robots::RobotModel &model = *m.robot;
            if (!scene.cspaceObstacles.empty() && scene.cspaceObstacles.dimension() != model.dimension())
            {
                throw util::Exception(scene.source.empty() ? "scene" : scene.source,
                                      "cspace_obstacles have " + std::to_string(scene.cspaceObstacles.dimension()) +
                                          " joint coordinates; expected " + std::to_string(model.dimension()) +
                                          " for robot '" + model.name() + "'");
            }
            GeometryBuilder builder;
            m.addLinkShapes(geometry, builder);
            m.addObstacles(scene, builder);
            m.contactAllowed = allowedContactTable(scene, model);
            m.sceneSource = scene.source;
            m.cspace = scene.cspaceObstacles;
            m.setAllowedCollisions(std::move(acm));
            // A padded link reaches its padding further from a joint's axis.
            m.reach = checker_detail::jointReach(model, m.linkShapes, std::max(options.padding, options.selfPadding));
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
            // libccd's GJK stops at FCL's default tolerance (1e-6) with a distance up to a millimetre too large
            // against curved shapes; padding compares distances with the margin, so it needs them exact.
            d->distanceRequest.distance_tolerance = 1e-10;
            return std::unique_ptr<CollisionData>(new CollisionData(std::move(d)));
        }

        CollisionData::Impl &CollisionChecker::ownData(CollisionData &data) const
        {
            if (data.impl_->owner != impl_.get())
            {
                // Its buffers are sized for the other checker's shapes: using them would write past their end.
                throw util::Exception("collision data",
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
                // A micrometre of slack on a margin: the hull's GJK distance need not be exact to the last digit.
                return touches(f, a.hull.get(), ta, b.hull.get(), tb, margin > 0.0 ? margin + 1e-6 : 0.0);
            }

            /** \brief Whether two world boxes come within \p margin of each other. */
            inline bool overlapWithin(const Eigen::Vector3d &loA, const Eigen::Vector3d &hiA,
                                      const Eigen::Vector3d &loB, const Eigen::Vector3d &hiB, double margin)
            {
                return (loA.array() <= hiB.array() + margin).all() && (loB.array() <= hiA.array() + margin).all();
            }

            /** \brief A placed shape: its geometry, world pose and world box. */
            struct Placed
            {
                const checker_detail::PlacedGeometry &geometry;
                const Eigen::Isometry3d &pose;
                const Eigen::Vector3d &lo, &hi;
            };

            /** \brief Whether the world boxes of two placed shapes come within \p margin: the first, cheapest test. */
            inline bool boxesMeet(const Placed &a, const Placed &b, double margin)
            {
                return overlapWithin(a.lo, a.hi, b.lo, b.hi, margin);
            }

            /** \brief Whether two placed shapes whose boxes meet touch or come within \p margin: the cheaper tests
                implied by contact first (oriented boxes, convex hulls), then FCL's. */
            inline bool shapesTouch(const Queries &f, const Placed &a, const Placed &b, double margin)
            {
                return !obbsSeparated(a.pose, a.geometry, b.pose, b.geometry, margin) &&
                       hullsMeet(f, a.geometry, a.pose, b.geometry, b.pose, margin) &&
                       touches(f, a.geometry.geometry.get(), a.pose, b.geometry.geometry.get(), b.pose, margin);
            }
        }  // namespace

        void CollisionChecker::placeShapes(CollisionData::Impl &d, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            const Impl &m = *impl_;
            const auto &frames = robots::computeLinkFrames(*m.robot, *d.robotData, q);
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                const PlacedGeometry &g = m.linkShapes[s];
                d.pose[s] = frames[static_cast<std::size_t>(g.link)] * g.origin;
                worldBox(d.pose[s], g.localCentre, g.localHalf, d.lo[s], d.hi[s]);
            }
        }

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
            placeShapes(d, q);
            const Queries queries{d.request, d.result, d.distanceRequest, d.distanceResult};
            for (std::size_t s = 0; s < m.linkShapes.size(); ++s)
            {
                const Placed shape{m.linkShapes[s], d.pose[s], d.lo[s], d.hi[s]};
                for (std::size_t o = 0; o < m.obstacles.size(); ++o)
                {
                    const Placed obstacle{m.obstacles[o], m.obstacles[o].origin, m.obstacleLo[o], m.obstacleHi[o]};
                    if (boxesMeet(shape, obstacle, m.options.padding) &&
                        !m.contactIsAllowed(shape.geometry.link, m.obstacleIndex[o]) &&
                        shapesTouch(queries, shape, obstacle, m.options.padding))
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
                const Placed first{m.linkShapes[ua], d.pose[ua], d.lo[ua], d.hi[ua]};
                const Placed second{m.linkShapes[ub], d.pose[ub], d.lo[ub], d.hi[ub]};
                if (boxesMeet(first, second, m.options.selfPadding) &&
                    shapesTouch(queries, first, second, m.options.selfPadding))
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
            placeShapes(d, q);
            for (const auto &[a, b] : m.selfPairs)
            {
                const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                const std::pair<int, int> links(std::min(m.linkShapes[ua].link, m.linkShapes[ub].link),
                                                std::max(m.linkShapes[ua].link, m.linkShapes[ub].link));
                const Placed first{m.linkShapes[ua], d.pose[ua], d.lo[ua], d.hi[ua]};
                const Placed second{m.linkShapes[ub], d.pose[ub], d.lo[ub], d.hi[ub]};
                if (std::find(pairs.begin(), pairs.end(), links) == pairs.end() &&
                    boxesMeet(first, second, m.options.selfPadding) &&
                    shapesTouch(queries, first, second, m.options.selfPadding))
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
