/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_LINK_POSE_H
#define OMPL_KEF_ROBOTS_LINK_POSE_H

#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Geometry>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief The pose of a link frame in the world frame: its origin and its orientation as a unit
            quaternion in the canonical hemisphere (makeLinkPose()), so that one rotation has one representation. */
        struct LinkPose
        {
            /** \brief Origin of the frame in world coordinates (m). */
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};
            /** \brief Rotation from the frame to the world, unit, canonical (w >= 0). */
            Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};

            EIGEN_MAKE_ALIGNED_OPERATOR_NEW
        };

        /** \brief How far a quaternion's norm may be from 1 for makeLinkPose() to normalise it: values typed to
            four decimals (0.7071) are accepted, anything further off (a zero quaternion, a typo) is refused. */
        constexpr double QUATERNION_NORM_TOLERANCE = 1e-3;

        /** \brief The largest magnitude of a target position's coordinate makeLinkPose() accepts (m): far beyond
            any robot's reach, and small enough that pose errors and their squares stay finite. */
        constexpr double MAX_POSITION_COORDINATE = 1e6;

        /** \brief A checked pose: \p position and \p orientation (Eigen order: w, x, y, z), the quaternion
            normalised and put into the canonical hemisphere (w > 0, or for w = 0 the first nonzero of x, y, z
            positive).
            \throws ompl_kef::util::Exception naming \p what when a coordinate is not finite or a position
            coordinate exceeds MAX_POSITION_COORDINATE in magnitude, or when the quaternion's norm differs from 1
            by more than QUATERNION_NORM_TOLERANCE. */
        LinkPose makeLinkPose(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation,
                              const std::string &what = "pose");

        /** \brief The pose of the rotation \p rotation (orthonormal) and the origin \p position, canonical. */
        LinkPose linkPoseFromFrame(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &position);

        /** \brief Index in model.linkNames() of the link \p name. Every link of a KinematicTree's description is a
            link of the model, links fixed to their parent included (a tool frame such as the Franka's
            panda_hand_tcp), each with its own frame.
            \throws ompl_kef::util::Exception naming the robot, \p name and the model's links when there is none. */
        int linkIndexOrThrow(const RobotModel &model, const std::string &name);

        /** \brief The world pose of link \p link (an index of model.linkNames()) at \p q, by computeLinkFrames()
            (which it leaves in data.linkFrames). Allocation-free.
            \throws ompl_kef::util::Exception for a link index out of range, a q of the wrong size, \p data of
            another model, or a model without links. */
        LinkPose computeLinkPose(const RobotModel &model, RobotData &data, int link,
                                 const Eigen::Ref<const Eigen::VectorXd> &q);

        /** \brief computeLinkPose() of the link named \p link (linkIndexOrThrow()). */
        LinkPose computeLinkPose(const RobotModel &model, RobotData &data, const std::string &link,
                                 const Eigen::Ref<const Eigen::VectorXd> &q);
    }  // namespace robots
}  // namespace ompl_kef

#endif
