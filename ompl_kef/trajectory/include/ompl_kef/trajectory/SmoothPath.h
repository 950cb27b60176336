/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TRAJECTORY_SMOOTH_PATH_H
#define OMPL_KEF_TRAJECTORY_SMOOTH_PATH_H

#include <ompl_kef/robots/MetricLength.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_kef
{
    namespace trajectory
    {
        /** \brief A C2 joint-space curve q(s) through waypoints: one not-a-knot cubic spline per joint over the
            cumulative chord length s in [0, S] (s_0 = 0, s_{k+1} = s_k + |q_{k+1} - q_k|, Euclidean in joint
            space). The chord length depends on the waypoints only, not on a robot, so the same curve serves every
            time law; the time law absorbs the parameter's speed. Not-a-knot (the third derivative continuous at
            the second and the second-to-last knot) rather than natural (q'' = 0 at the ends): it reproduces a cubic
            exactly and keeps a geodesic's curvature up to its ends, where a natural spline would bend the curve and
            call for torque at constant speed. Three waypoints give one parabola, two the straight segment. Waypoints
           are taken as given (a continuous joint is not unwrapped); consecutive points closer than 1e-12 are merged.
           Immutable after construction; evaluation is allocation-free and thread-safe. */
        class SmoothPath
        {
        public:
            /** \brief How the curve passes through its waypoints. */
            enum class Interpolation
            {
                /** \brief The not-a-knot cubic spline (C2), as described above. */
                NOT_A_KNOT_SPLINE,
                /** \brief Straight segments between the waypoints (q'' = 0 on each, q' jumps at a waypoint): the
                    polyline itself, for a time law that stops at every interior waypoint. */
                STRAIGHT_SEGMENTS
            };

            /** \brief The curve through \p waypoints (each of one dimension n >= 1).
                \throws ompl_kef::util::Exception for fewer than 2 (distinct) waypoints, waypoints of different
                sizes, or a non-finite entry (naming the waypoint and the joint). */
            explicit SmoothPath(const robots::JointPath &waypoints,
                                Interpolation interpolation = Interpolation::NOT_A_KNOT_SPLINE);

            /** \brief Number of joints n. */
            unsigned int dimension() const { return static_cast<unsigned int>(points_.rows()); }

            /** \brief The parameter's end S (the path's Euclidean chord length). */
            double length() const { return knots_.back(); }

            /** \brief The parameter s_k of each (merged) waypoint, increasing from 0 to length(). */
            const std::vector<double> &knots() const { return knots_; }

            /** \brief The (merged) waypoints, one column each. */
            const Eigen::MatrixXd &waypoints() const { return points_; }

            /** \brief q(s), q'(s) = dq/ds and q''(s) = d^2q/ds^2 at \p s (clamped into [0, S]) into vectors of n
                entries (resized if needed). */
            void evaluate(double s, Eigen::VectorXd &q, Eigen::VectorXd &dq, Eigen::VectorXd &ddq) const;

            /** \brief q(s) alone (s clamped into [0, S]). */
            Eigen::VectorXd position(double s) const;

        private:
            std::size_t segment(double s) const;

            std::vector<double> knots_;
            Eigen::MatrixXd points_;     // n x K waypoints
            Eigen::MatrixXd curvature_;  // n x K second derivatives at the knots
        };
    }  // namespace trajectory
}  // namespace ompl_kef

#endif
