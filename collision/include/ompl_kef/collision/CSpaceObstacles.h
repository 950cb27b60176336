/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_CSPACE_OBSTACLES_H
#define OMPL_KEF_COLLISION_CSPACE_OBSTACLES_H

#include <Eigen/Core>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        /** \brief Obstacles given directly in configuration space (the `cspace_obstacles` of a scene file):
            closed balls and axis-aligned boxes in joint coordinates. Thread-safe const queries. */
        class CSpaceObstacles
        {
        public:
            /** \brief A closed ball {q : |q - center| <= radius} (Euclidean norm in joint space). */
            struct Ball
            {
                Eigen::VectorXd center;
                double radius;
            };

            /** \brief A closed box {q : lower <= q <= upper}. */
            struct Box
            {
                Eigen::VectorXd lower;
                Eigen::VectorXd upper;
            };

            /** \brief Adds a ball. \throws ompl_kef::util::Exception on a non-positive radius or a dimension that
                differs from the obstacles already added. */
            void addBall(const Eigen::VectorXd &center, double radius);

            /** \brief Adds a box. \throws ompl_kef::util::Exception unless lower < upper component-wise with one
                dimension. */
            void addBox(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper);

            /** \brief Whether q lies in any obstacle. A q of another dimension, or not finite, counts as inside
                (it cannot be a valid state). Allocation-free. */
            bool contains(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief Joint-space dimension of the obstacles, 0 when there are none. */
            unsigned int dimension() const { return dimension_; }

            /** \brief Whether there are no obstacles. */
            bool empty() const { return balls_.empty() && boxes_.empty(); }

            const std::vector<Ball> &balls() const { return balls_; }
            const std::vector<Box> &boxes() const { return boxes_; }

        private:
            void setDimension(Eigen::Index n, const char *what);

            std::vector<Ball> balls_;
            std::vector<Box> boxes_;
            unsigned int dimension_{0};
        };
    }  // namespace collision
}  // namespace ompl_kef

#endif
