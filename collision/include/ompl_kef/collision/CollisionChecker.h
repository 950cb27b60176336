/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_COLLISION_CHECKER_H
#define OMPL_KEF_COLLISION_COLLISION_CHECKER_H

#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/collision/RobotGeometry.h>
#include <ompl_kef/collision/Scene.h>
#include <ompl_kef/robots/RobotModel.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief What a collision check found first. */
        struct CollisionReport
        {
            /** \brief Kind of contact. */
            enum class Kind
            {
                NONE,    ///< collision-free
                CSPACE,  ///< inside a configuration-space obstacle of the scene
                SCENE,   ///< a link touches a workspace obstacle
                SELF,    ///< two links touch
                INVALID  ///< the configuration is not finite or has the wrong size
            };
            Kind kind{Kind::NONE};
            /** \brief The link (SCENE, SELF), index in RobotModel::linkNames(). */
            int linkA{-1};
            /** \brief The other link (SELF). */
            int linkB{-1};
            /** \brief The obstacle index in the scene's list (SCENE: obstacles, CSPACE: -1, balls and boxes
                are not told apart). */
            int obstacle{-1};
        };

        class CollisionChecker;

        /** \brief Safety margins of a CollisionChecker, as MoveIt's link padding: a link collides with what comes
            nearer than the margin to its geometry. */
        struct CollisionOptions
        {
            /** \brief Margin between every link and every workspace obstacle (m, finite, >= 0; default 0). */
            double padding{0.0};
            /** \brief Margin between two links whose pair is checked (m, finite, >= 0; default 0: self-collision
                is checked on the geometry as it is). */
            double selfPadding{0.0};
        };

        /** \brief Workspace of a CollisionChecker for one thread (link frames, world shapes, FCL results). */
        class CollisionData
        {
        public:
            ~CollisionData();

        private:
            friend class CollisionChecker;
            struct Impl;
            explicit CollisionData(std::unique_ptr<Impl> impl);
            std::unique_ptr<Impl> impl_;
        };

        /** \brief Collision checking of a robot against itself and a scene, with FCL: link geometry (meshes as
            OBBRSS bounding-volume hierarchies, primitives as FCL shapes) is built once and shared; each thread
            uses its own CollisionData. Before the narrow phase a pair must pass three cheaper tests, each implied by
            contact: the shapes' world AABBs overlap, their oriented local boxes overlap, and (for a mesh hierarchy)
            the convex hulls of their vertices meet (GJK).

            Self-collision is checked for every pair of links that the AllowedCollisionMatrix does not disable. */
        class CollisionChecker
        {
        public:
            /** \brief Builds the checker. \p acm defaults to "adjacent links disabled". The scene's allowed
                contacts (Scene::allowedContacts, WorkspaceObstacle::touchLinks) are pairs of a link and an obstacle
                that are not checked.
                \throws ompl_kef::util::Exception when the scene's C-space obstacles have another dimension than the
                robot, a mesh of the scene cannot be loaded, a shape names a link the robot does not have, an
                allowed contact names a link or obstacle that does not exist, or a padding is negative or not
                finite. */
            CollisionChecker(robots::RobotModelConstPtr robot, RobotGeometry geometry, const Scene &scene,
                             std::shared_ptr<const AllowedCollisionMatrix> acm = nullptr,
                             const CollisionOptions &options = CollisionOptions{});
            ~CollisionChecker();

            /** \brief A new workspace for one thread. */
            std::unique_ptr<CollisionData> createData() const;

            /** \brief Whether \p q collides (C-space obstacles, then scene, then self-collision); the first
                contact found goes into \p report when given. Never throws for any q: a non-finite or wrong-size q
                collides (Kind::INVALID); throws ompl_kef::util::Exception only for \p data made by another checker (a
                programming error). Joint limits are not this checker's business. */
            bool isColliding(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                             CollisionReport *report = nullptr) const;

            /** \brief Clearance at \p q: the smallest workspace distance (m) between a link and a scene obstacle or
                between two links whose pair is checked; 0 when \p q collides (or is not finite), +infinity with
                nothing to measure. C-space obstacles count only as collisions (their distance is in joint units).
                Slower than isColliding(): every pair's distance is computed. */
            double clearance(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief Whether \p a and \p b touch at \p q, whatever the allowed-collision matrix says. */
            bool linksCollide(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q, int a, int b) const;

            /** \brief Every pair of links (a < b, indices of RobotModel::linkNames()) that the allowed-collision
                matrix checks and that touch at \p q (self-padding applied), each once, into \p pairs (cleared
                first). Used to compute a matrix. A non-finite or wrong-size q gives no pairs. */
            void collidingLinkPairs(CollisionData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                    std::vector<std::pair<int, int>> &pairs) const;

            /** \brief A sentence for a report: "link 'panda_link3' touches obstacle 2 (box) of scene.yaml". */
            std::string describe(const CollisionReport &report) const;

            /** \brief The robot. */
            const robots::RobotModelConstPtr &robot() const;

            /** \brief The allowed-collision matrix in use. */
            const AllowedCollisionMatrix &allowedCollisions() const;

            /** \brief The safety margins in use. */
            const CollisionOptions &options() const;

            /** \brief For each planned joint k, an upper bound on how far a unit step of q[k] moves any point of
                the robot, so that a joint step dq moves no point further than sum_k |dq_k| * reach[k]. A revolute
                joint contributes a bound on the distance from its axis of the geometry it moves (m per rad), a
                prismatic joint exactly 1 (m per m); when q[k] also drives mimic joints, their contributions add,
                each times |multiplier|. Joint types and mimic joints are read from a robots::KinematicTree; any
                other RobotModel is taken to have one revolute joint per coordinate, moving jointLinks()[k].
                The geometry's radius includes the larger padding. Used by the motion validator to choose its
                resolution. */
            const Eigen::VectorXd &jointReach() const;

        private:
            /** \brief The state of \p data. \throws ompl_kef::util::Exception when another checker made it. */
            CollisionData::Impl &ownData(CollisionData &data) const;

            /** \brief Places every link shape at \p q in \p data: world poses and world boxes. */
            void placeShapes(CollisionData::Impl &data, const Eigen::Ref<const Eigen::VectorXd> &q) const;

            struct Impl;
            std::unique_ptr<Impl> impl_;
        };
    }  // namespace collision
}  // namespace ompl_kef

#endif
