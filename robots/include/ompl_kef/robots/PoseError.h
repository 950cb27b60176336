/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_POSE_ERROR_H
#define OMPL_KEF_ROBOTS_POSE_ERROR_H

#include <ompl_kef/robots/LinkPose.h>

#include <string>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief An axis of the link frame about which a target's rotation is free (a symmetric tool: only the
            direction of that axis must match the target's), or none. */
        enum class FreeAxis
        {
            NONE,  ///< the full orientation must match
            X,     ///< rotation about the link's x axis is free
            Y,     ///< rotation about the link's y axis is free
            Z,     ///< rotation about the link's z axis is free
        };

        /** \brief "x", "y" or "z" as a FreeAxis ("" or "none": NONE).
            \throws ompl_kef::util::Exception naming \p text and the accepted names for anything else. */
        FreeAxis parseFreeAxis(const std::string &text);

        /** \brief "none", "x", "y" or "z". */
        std::string toString(FreeAxis axis);

        /** \brief The unit vector of \p axis in the link frame; zero for NONE. */
        Eigen::Vector3d freeAxisVector(FreeAxis axis);

        /** \brief How far a pose is from a target. */
        struct PoseError
        {
            /** \brief Distance between the two origins (m). */
            double position{0.0};
            /** \brief Angle of the relative rotation target^-1 * pose, in [0, pi] (rad); with a free axis a, the
                angle between the directions R a and R_target a instead. */
            double orientation{0.0};
        };

        /** \brief The error of \p pose to \p target, with rotation about \p freeAxis (of the link frame) free.
            Both orientations must be unit quaternions (makeLinkPose(), computeLinkPose()). */
        PoseError computePoseError(const LinkPose &pose, const LinkPose &target, FreeAxis freeAxis = FreeAxis::NONE);

        /** \brief The rotation vector (unit axis times the angle in [0, pi]) of the rotation matrix \p R: the
            orientation error twist of inverse kinematics and of the central-difference Jacobians. */
        Eigen::Vector3d rotationVector(const Eigen::Matrix3d &R);
    }  // namespace robots
}  // namespace ompl_kef

#endif
