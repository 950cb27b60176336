/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_TRIANGLE_MESH_H
#define OMPL_KEF_COLLISION_TRIANGLE_MESH_H

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief A triangle mesh in its file's frame (metres), as loaded from STL, OBJ, DAE or any format assimp
            reads. Plain data; the collision checker builds FCL geometry from it. */
        struct TriangleMesh
        {
            /** \brief Vertex positions. */
            std::vector<Eigen::Vector3d> vertices;
            /** \brief Vertex indices of each triangle. */
            std::vector<Eigen::Vector3i> triangles;
        };

        /** \brief Loads every mesh of a file with assimp (triangulated, node transforms and the file's unit
            applied) and scales it per axis.
            \throws ompl_kef::util::Exception naming the file when it is missing, unreadable, in an unknown format, or
            holds no triangles. */
        std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string &filename,
                                                             const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());

        /** \brief The distance from \p p to the nearest point of triangle (a, b, c). */
        double pointTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                     const Eigen::Vector3d &c);

        /** \brief The largest distance from a point of a triangle of \p from to the surface of \p to, over a
            barycentric grid of \p steps steps a side on every triangle of \p from (its corners and edges
            included): how far \p from's surface strays from \p to's. Brute force, O(samples x triangles). */
        double largestSurfaceDeviation(const TriangleMesh &from, const TriangleMesh &to, int steps);
    }  // namespace collision
}  // namespace ompl_kef

#endif
