/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_SRC_FCL_GEOMETRY_H
#define OMPL_KEF_COLLISION_SRC_FCL_GEOMETRY_H

// Internal to the collision library: the FCL geometry of shapes, as the CollisionChecker holds it.

#include <fcl/geometry/collision_geometry.h>
#include <ompl_kef/collision/RobotGeometry.h>
#include <ompl_kef/collision/Scene.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        // A named namespace, not an anonymous one: CollisionChecker::Impl, a class with linkage, holds these
        // (a unity build, which includes a file into another, would warn with -Wsubobject-linkage).
        namespace checker_detail
        {
            using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

            /** \brief The largest mesh that gets a hull prefilter: GJK searches its vertices linearly. */
            constexpr int MAX_HULL_VERTICES = 500;

            /** \brief An FCL geometry with its pose in its frame and its local bounding box. */
            struct PlacedGeometry
            {
                Geometry geometry;
                // For a hierarchy (a non-convex mesh) of at most MAX_HULL_VERTICES vertices: the convex hull of
                // its vertices, as an fcl::Convex without faces (GJK needs only the support points). Meshes whose
                // hulls are apart are apart: a cheap rejection before the hierarchy's traversal. Else the geometry
                // itself, and no such test.
                Geometry hull;
                Eigen::Isometry3d origin;
                Eigen::Vector3d localCentre;
                Eigen::Vector3d localHalf;
                int link{-1};
                double boundingRadius{0.0};  // of the geometry about its frame's origin
            };

            /** \brief Builds FCL geometry for shapes. A mesh whose connected pieces are all convex becomes one
                fcl::Convex per piece, tested by GJK with its own bounding box; any other mesh one OBBRSS hierarchy
                with the convex hull of its vertices beside it. Each mesh is converted once per builder. */
            class GeometryBuilder
            {
            public:
                /** \brief The FCL pieces of \p shape on link \p link (-1 for an obstacle).
                    \throws ompl_kef::util::Exception for a mesh shape without triangles. */
                std::vector<PlacedGeometry> place(const Shape &shape, int link);

            private:
                std::vector<Geometry> build(const Shape &shape);

                std::map<const TriangleMesh *, std::vector<Geometry>> meshes_;
            };

            /** \brief The shape of a scene obstacle (a mesh is loaded). \throws ompl_kef::util::Exception from the
             * mesh. */
            Shape shapeOf(const WorkspaceObstacle &o);

            /** \brief "box", "sphere", "cylinder" or "mesh". */
            const char *typeName(WorkspaceObstacle::Type t);

            /** \brief World-aligned box of a local box (centre, half extents) moved by \p pose. */
            inline void worldBox(const Eigen::Isometry3d &pose, const Eigen::Vector3d &centre,
                                 const Eigen::Vector3d &half, Eigen::Vector3d &lo, Eigen::Vector3d &hi)
            {
                const Eigen::Vector3d c = pose * centre;
                const Eigen::Vector3d h = pose.linear().cwiseAbs() * half;
                lo = c - h;
                hi = c + h;
            }

            /** \brief For each planned joint k of \p model, an upper bound on how far a unit step of q[k] moves any
                point of \p shapes (CollisionChecker::jointReach()), the shapes grown by \p grown. A revolute
                joint moves a point at most |dtheta| times its distance from the axis; the origin of the joint's
                child link lies on the axis, so the sum of the link-to-parent distances along the chain plus the
                geometry's radius about the last frame bounds that distance. A prismatic joint moves every point it
                carries by exactly |dx|; a coordinate that also drives mimic joints adds each joint's bound times
                |multiplier|. */
            Eigen::VectorXd jointReach(const robots::RobotModel &model, const std::vector<PlacedGeometry> &shapes,
                                       double grown);
        }  // namespace checker_detail
    }      // namespace collision
}  // namespace ompl_kef

#endif
