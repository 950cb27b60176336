/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_METRIC_BOUNDS_H
#define OMPL_KEF_BASE_METRIC_BOUNDS_H

#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace base
    {
        /** \brief Bounds of the kinetic-energy metric over a robot's joint box. */
        struct MetricBounds
        {
            /** \brief A lower bound of the smallest eigenvalue of M(q) over the box (margin included). Then
                sqrt(lambdaMin) |dq| <= the metric length of any path whose end points differ by dq. */
            double lambdaMin{0.0};
            /** \brief An upper bound of the largest eigenvalue of M(q) over the box (margin included). */
            double lambdaMax{0.0};
            /** \brief The smallest eigenvalue found before the margin was applied. */
            double lambdaMinFound{0.0};
            /** \brief The largest eigenvalue found before the margin was applied. */
            double lambdaMaxFound{0.0};
        };

        /** \brief Options of computeMetricBounds(). */
        struct MetricBoundsOptions
        {
            /** \brief Total points of the coarse grid over the box (at least 3 per joint; where 3 per joint would
                exceed it, above 7 joints at the default, this many points of that grid drawn at random). */
            unsigned int coarsePoints{4096};
            /** \brief Refinement levels around the best coarse points (each shrinks the cell by 4). Above 5 joints:
                8 starts for each extreme (the best of the grid and of 4,096 fixed random configurations), each
                refined by a compass search over 4 x refineLevels step halvings. */
            unsigned int refineLevels{8};
            /** \brief Relative margin: lambdaMin = (1 - margin) lambdaMinFound, lambdaMax = (1 + margin)
                lambdaMaxFound. Covers what the sampled search may miss between grid points. */
            double margin{0.02};
        };

        /** \brief The extreme eigenvalues of the mass matrix M(q) over the robot's joint box (continuous joints
            over one turn): a coarse grid, then a local refinement around the best points, then the relative
            margin. The admissible heuristic sqrt(lambda_min) |dq| of the kinetic-energy objective is built on it.
            \throws ompl_kef::Exception when M is not positive definite somewhere on the grid or the options are
            invalid. */
        MetricBounds computeMetricBounds(const robots::RobotModel &model, const MetricBoundsOptions &options = {});
    }  // namespace base
}  // namespace ompl_kef

#endif
