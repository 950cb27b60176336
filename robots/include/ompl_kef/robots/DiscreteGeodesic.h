/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_DISCRETE_GEODESIC_H
#define OMPL_KEF_ROBOTS_DISCRETE_GEODESIC_H

#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotModel.h>

#include <functional>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief Optional constraints of minimizeDiscreteGeodesic(): a moved point or a segment next to one is
            kept only when these accept it (collision-free states and motions, for the planners' refiner). An
            empty function accepts everything. The start path must satisfy them; the result always does. */
        struct DiscreteGeodesicConstraints
        {
            /** \brief Whether configuration \p q is allowed. */
            std::function<bool(const Eigen::VectorXd &q)> stateValid;
            /** \brief Whether the straight segment from \p a to \p b is allowed (both ends already accepted). */
            std::function<bool(const Eigen::VectorXd &a, const Eigen::VectorXd &b)> motionValid;
        };

        /** \brief Controls of minimizeDiscreteGeodesic(). */
        struct DiscreteGeodesicOptions
        {
            /** \brief The input polyline is subdivided (its vertices kept, points inserted on its segments) so that
                no segment is longer than 1/segments of its Euclidean length; 0 keeps the input points. */
            unsigned int segments{32};
            /** \brief After the optimisation converges, every segment is halved (midpoints inserted) and the
                optimisation resumes, this many times: a coarse-to-fine schedule (32 segments, 1 subdivision -> 64). */
            unsigned int subdivisions{1};
            /** \brief Most L-BFGS iterations per level. */
            unsigned int maxIterations{1000};
            /** \brief Converged when the last five accepted steps together lowered the discrete energy by at most
                this fraction of it. */
            double energyTolerance{1e-7};
            /** \brief Converged when the gradient's largest entry times the path's Euclidean length is at most
                this fraction of the energy (a scale-free stationarity test). */
            double gradientTolerance{1e-7};
            /** \brief Number of L-BFGS correction pairs. */
            unsigned int memory{8};
            /** \brief Keep the points inside the joint bounds of bounded joints (projection onto the box). */
            bool respectBounds{true};
            /** \brief Wall-clock budget in seconds for the whole optimisation; 0 or less: none. */
            double timeLimit{0.0};
            /** \brief Quadrature of the metric lengths reported in the result. */
            QuadratureOptions quadrature{};
        };

        /** \brief What minimizeDiscreteGeodesic() found. */
        struct DiscreteGeodesicResult
        {
            /** \brief The optimised path, end points as given; the input path itself when no shorter one was
                found, so metricLength <= initialMetricLength always. */
            JointPath path;
            /** \brief Metric length of path (pathMetricLength(), the MetricLength quadrature). */
            double metricLength{0.0};
            /** \brief Metric length of the input path. */
            double initialMetricLength{0.0};
            /** \brief Discrete energy (discretePathEnergy()) of path. */
            double energy{0.0};
            /** \brief L-BFGS iterations over all levels. */
            unsigned int iterations{0};
            /** \brief Whether the last level met a convergence test (not the iteration or time limit). */
            bool converged{false};
            /** \brief Seconds spent. */
            double time{0.0};
        };

        /** \brief Discrete path energy of a polyline q_0..q_N with N segments,
            E = N * sum_i dq_i^T Mbar_i dq_i, dq_i = q_{i+1} - q_i, Mbar_i = (M(q_i) + 4 M(m_i) + M(q_{i+1})) / 6
            with m_i the segment midpoint (Simpson's rule for the metric along the segment). It discretises
            the energy integral int_0^1 qdot^T M(q) qdot dt of a path traversed in unit time with the time step
            h = 1/N per segment (Eq. (2) of the KEF paper, twice the kinetic energy). By Cauchy-Schwarz
            (sum_i l_i)^2 <= N sum_i l_i^2 with equality only at constant speed, so its minimisers are
            constant-speed discrete geodesics, and they minimise the discrete length too.
            \param[in] model the robot
            \param[in,out] data a workspace of \p model
            \param[in] path at least two points of model.dimension() entries
            \param[out] gradient when not null, resized to n x (N+1): column j is dE/dq_j, from M and dM/dq
            (computeMassMatrixDerivatives()); the end-point columns are filled too
            \return E, or +infinity when a point is not finite
            \throws ompl_kef::util::Exception on a path of fewer than two points or points of the wrong size. */
        double discretePathEnergy(const RobotModel &model, RobotData &data, const JointPath &path,
                                  Eigen::MatrixXd *gradient = nullptr);

        /** \brief The locally optimal discrete geodesic near \p initial with its end points fixed: minimises
            discretePathEnergy() over the interior points by L-BFGS with a backtracking (Armijo) line search,
            coarse to fine (DiscreteGeodesicOptions::segments, subdivisions). The L-BFGS initial matrix is the
            inverse of the energy Hessian's metric part (block tridiagonal: 2N (Mbar_{j-1} + Mbar_j) on the
            diagonal, -2N Mbar_j beside it), so the metric's conditioning does not slow it down (on three Franka pairs:
           980 to 1,940 iterations with a scaled identity and a tighter stopping test, 14 to 98 with this one). The
           energy rather than the sum of segment lengths is minimised because the length is invariant under sliding
           points along the path (a singular Hessian) and not differentiable at a zero-length segment, while the energy
           is smooth and fixes the spacing (constant speed); at its minimum the discrete length is minimal too. With \p
           constraints, a trial step keeps each point and the segments beside it only when accepted (a rejected point's
           step is halved, then the point stays for that iteration, and it is held fixed while the rest relaxes, then
           released so that it can slide along what blocked it), so the result stays feasible. Bounded joints stay in
           their bounds when respectBounds (a projected step; joints at a bound whose descent leads out are held). The
           result is never longer in metric length than \p initial. \throws ompl_kef::util::Exception on an input of
           fewer than two points, points of the wrong size or not finite, or (with constraints) an input that violates
           them.
         */
        DiscreteGeodesicResult minimizeDiscreteGeodesic(const RobotModel &model, const JointPath &initial,
                                                        const DiscreteGeodesicOptions &options = {},
                                                        const DiscreteGeodesicConstraints &constraints = {});

        /** \brief The polyline \p path with points inserted on its segments (vertices kept, same geometry) so that
            no segment is longer than \p maxSegmentLength (Euclidean). \throws ompl_kef::util::Exception unless
            maxSegmentLength > 0. */
        JointPath subdividePath(const JointPath &path, double maxSegmentLength);
    }  // namespace robots
}  // namespace ompl_kef

#endif
