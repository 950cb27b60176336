/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_INVERSE_KINEMATICS_H
#define OMPL_KEF_ROBOTS_INVERSE_KINEMATICS_H

#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/PoseError.h>

#include <random>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief Settings of solveInverseKinematics(). */
        struct IkOptions
        {
            /** \brief Solved means a position error at most this (m), > 0. */
            double positionTolerance{1e-4};
            /** \brief ... and an orientation error (computePoseError()) at most this (rad), > 0. */
            double orientationTolerance{1e-3};
            /** \brief Rotation about this axis of the link frame is free (only its direction must match). */
            FreeAxis freeAxis{FreeAxis::NONE};
            /** \brief Only the position counts: the orientation is free (the angular rows of the Jacobian and of
                the error twist are zero, the orientation error is 0 and the orientation tolerance does not
                apply); freeAxis is then ignored. */
            bool positionOnly{false};
            /** \brief Levenberg-Marquardt iterations from one start before a restart, >= 1. */
            unsigned int maxIterations{60};
            /** \brief Restarts from uniform configurations after the first start. */
            unsigned int maxRestarts{200};
            /** \brief The constant part w of the damping lambda = E + w of each step (E = |e|^2 / 2, e the 6-D
                error twist in m and rad), >= 0 and finite: keeps steps bounded near singularities. */
            double damping{1e-3};
        };

        /** \brief What solveInverseKinematics() found. */
        struct IkResult
        {
            /** \brief Whether q is within both tolerances of the target. */
            bool solved{false};
            /** \brief The solution, or the configuration of least error found when not solved; within the joint
                bounds (continuous joints in their one-turn range). */
            Eigen::VectorXd q;
            /** \brief Position error of q (m); +infinity when no start gave a finite error. */
            double positionError{0.0};
            /** \brief Orientation error of q (rad; with the free axis of the options); +infinity as positionError. */
            double orientationError{0.0};
            /** \brief Iterations over all starts. */
            unsigned int iterations{0};
            /** \brief Restarts used (0: solved from the first start). */
            unsigned int restarts{0};
        };

        /** \brief Numerical inverse kinematics of link \p link (an index of model.linkNames()) over the planned
            joints: Levenberg-Marquardt on the 6-D error twist e = (p* - p, rotation vector of R* R^T), world
            frame, with the geometric Jacobian J (KinematicTree: computeLinkJacobian(); other models: central
            differences of computeLinkFrames()); each step dq = J^T (J J^T + lambda I)^-1 e with
            lambda = |e|^2 / 2 + options.damping (Sugihara's damping), then q is clamped into the joint bounds.
            With a free axis a the angular rows are taken perpendicular to the current R a and the angular error
            is the rotation turning R a onto R* a; with options.positionOnly the angular rows and error are zero.
            The first start is \p start (clamped into the bounds as the steps are); a start that stalls or uses
           maxIterations is followed by a restart from util::uniformInBox(rng, lower, upper), up to options.maxRestarts.
            Thread-safe for a const model with one \p data and one \p rng per thread; the iterations do not
            allocate (each start draws one vector).
            \throws ompl_kef::util::Exception naming the problem on a link out of range, \p data of another model,
            a \p start of the wrong size or not finite, a target that makeLinkPose() refuses (it is normalised
            as makeLinkPose() does), or options out of range. */
        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, int link, const LinkPose &target,
                                        const Eigen::Ref<const Eigen::VectorXd> &start, const IkOptions &options,
                                        std::mt19937_64 &rng);

        /** \brief solveInverseKinematics() from a first start drawn by util::uniformInBox(rng, lower, upper). */
        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, int link, const LinkPose &target,
                                        const IkOptions &options, std::mt19937_64 &rng);

        /** \brief solveInverseKinematics() of the link named \p link (linkIndexOrThrow()), random first start. */
        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, const std::string &link,
                                        const LinkPose &target, const IkOptions &options, std::mt19937_64 &rng);
    }  // namespace robots
}  // namespace ompl_kef

#endif
