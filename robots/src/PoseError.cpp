/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/PoseError.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>

namespace ompl_kef
{
    namespace robots
    {
        FreeAxis parseFreeAxis(const std::string &text)
        {
            if (text.empty() || text == "none")
            {
                return FreeAxis::NONE;
            }
            if (text == "x")
            {
                return FreeAxis::X;
            }
            if (text == "y")
            {
                return FreeAxis::Y;
            }
            if (text == "z")
            {
                return FreeAxis::Z;
            }
            throw util::Exception("free axis '" + text + "'", "unknown; expected x, y, z or none");
        }

        std::string toString(FreeAxis axis)
        {
            switch (axis)
            {
                case FreeAxis::X:
                    return "x";
                case FreeAxis::Y:
                    return "y";
                case FreeAxis::Z:
                    return "z";
                case FreeAxis::NONE:
                    break;
            }
            return "none";
        }

        Eigen::Vector3d freeAxisVector(FreeAxis axis)
        {
            switch (axis)
            {
                case FreeAxis::X:
                    return Eigen::Vector3d::UnitX();
                case FreeAxis::Y:
                    return Eigen::Vector3d::UnitY();
                case FreeAxis::Z:
                    return Eigen::Vector3d::UnitZ();
                case FreeAxis::NONE:
                    break;
            }
            return Eigen::Vector3d::Zero();
        }

        PoseError computePoseError(const LinkPose &pose, const LinkPose &target, FreeAxis freeAxis)
        {
            PoseError error;
            error.position = (pose.position - target.position).norm();
            if (freeAxis == FreeAxis::NONE)
            {
                const Eigen::Quaterniond relative = target.orientation.conjugate() * pose.orientation;
                error.orientation = 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
            }
            else
            {
                const Eigen::Vector3d a = freeAxisVector(freeAxis);
                const Eigen::Vector3d u = pose.orientation * a;
                const Eigen::Vector3d v = target.orientation * a;
                error.orientation = std::atan2(u.cross(v).norm(), u.dot(v));
            }
            return error;
        }

        Eigen::Vector3d rotationVector(const Eigen::Matrix3d &R)
        {
            Eigen::Quaterniond q(R);
            if (q.w() < 0.0)
            {
                q.coeffs() = -q.coeffs();
            }
            const double s = q.vec().norm();
            if (s < 1e-15)
            {
                return 2.0 * q.vec();
            }
            return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
        }
    }  // namespace robots
}  // namespace ompl_kef
