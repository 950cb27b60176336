/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TRAJECTORY_TIME_OPTIMAL_H
#define OMPL_KEF_TRAJECTORY_TIME_OPTIMAL_H

#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/trajectory/SpeedProfile.h>
#include <ompl_kef/trajectory/TimingOptions.h>

#include <vector>

namespace ompl_kef
{
    namespace trajectory
    {
        class PathConstraints;
        class SmoothPath;

        /** \brief The squared-speed interval [lo, hi] of a controllable set. */
        struct SpeedInterval
        {
            double lo, hi;
        };

        /** \brief TOPP-RA (Pham and Pham, "A New Approach to Time-Optimal Path Parameterization Based on
            Reachability Analysis", IEEE T-RO 34(3), 2018) on the rows of \p constraints: the backward pass
            (controllableSets()) and the greedy forward pass, which on every segment takes the largest s'' that
            keeps the next point in its controllable set. The path starts and ends at rest (x_0 = x_N = 0).
            Rows of point i hold at (u_i, x_i) and, "first-order interpolation" of the paper, rows of point i + 1 at
            (u_i, x_{i+1}) with x_{i+1} = x_i + 2 (s_{i+1} - s_i) u_i, so every limit holds at both ends of every
            constant-u segment. The result is the fastest SpeedProfile on the grid under these rows.
            \throws ompl_kef::util::Exception when a grid point has no velocity row (no finite velocity limit of a
            moving joint), or no speed there meets the limits (say, a torque limit below the gravity torque). */
        SpeedProfile timeOptimal(const PathConstraints &constraints);

        /** \brief Throws ompl_kef::util::Exception, naming every joint of \p model without a finite velocity limit in
            \p limits, when there is one: without it the fastest traversal is not bounded; and as
            checkJointLimits() (limits of other sizes than the model's joints, a negative limit). */
        void checkVelocityLimitsForTimeOptimal(const robots::RobotModel &model, const robots::JointLimits &limits);

        /** \brief timeOptimal() of \p path under \p limits (velocity, acceleration and effort; +infinity: none) on
            \p options' grid, with torques under \p options.gravity.
            \throws ompl_kef::util::Exception as PathConstraints and timeOptimal(const PathConstraints &), and when a
            joint has no finite velocity limit (naming every such joint): without one the fastest traversal is not
           bounded. */
        SpeedProfile timeOptimal(const SmoothPath &path, const robots::RobotModel &model,
                                 const robots::JointLimits &limits, const TimingOptions &options = {});

        /** \brief The backward pass of TOPP-RA: K_i, the squared speeds at s_i from which the end can be reached
            at rest under the rows (K_N = [0, 0]), each an exact two-variable LP (LinearProgram2D).
            \throws ompl_kef::util::Exception as timeOptimal(const PathConstraints &). */
        std::vector<SpeedInterval> controllableSets(const PathConstraints &constraints);
    }  // namespace trajectory
}  // namespace ompl_kef

#endif
