/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <sstream>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            /** \p q or -q (the same rotation), whichever has w > 0, or for w = 0 the first nonzero of x, y, z
                positive; no component -0. */
            Eigen::Quaterniond canonical(const Eigen::Quaterniond &q)
            {
                double sign = 1.0;
                for (const double c : {q.w(), q.x(), q.y(), q.z()})
                {
                    if (c != 0.0)
                    {
                        sign = c < 0.0 ? -1.0 : 1.0;
                        break;
                    }
                }
                // + 0.0 turns -0 into +0.
                return Eigen::Quaterniond(sign * q.w() + 0.0, sign * q.x() + 0.0, sign * q.y() + 0.0,
                                          sign * q.z() + 0.0);
            }
        }  // namespace

        LinkPose makeLinkPose(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation,
                              const std::string &what)
        {
            if (!position.allFinite() || !orientation.coeffs().allFinite())
            {
                std::ostringstream msg;
                msg << "position (" << position.x() << ", " << position.y() << ", " << position.z()
                    << ") and quaternion (w, x, y, z) (" << orientation.w() << ", " << orientation.x() << ", "
                    << orientation.y() << ", " << orientation.z() << ") must be finite";
                throw util::Exception(what, msg.str());
            }
            if (!(position.lpNorm<Eigen::Infinity>() <= MAX_POSITION_COORDINATE))
            {
                std::ostringstream msg;
                msg << "position (" << position.x() << ", " << position.y() << ", " << position.z()
                    << ") m; expected coordinates within " << MAX_POSITION_COORDINATE << " m of the origin";
                throw util::Exception(what, msg.str());
            }
            const double norm = orientation.norm();
            if (!(std::abs(norm - 1.0) <= QUATERNION_NORM_TOLERANCE))
            {
                std::ostringstream msg;
                msg << "quaternion (w, x, y, z) (" << orientation.w() << ", " << orientation.x() << ", "
                    << orientation.y() << ", " << orientation.z() << ") has norm " << norm
                    << "; expected a unit quaternion (norm within " << QUATERNION_NORM_TOLERANCE << " of 1)";
                throw util::Exception(what, msg.str());
            }
            LinkPose pose;
            pose.position = position;
            pose.orientation = canonical(orientation.normalized());
            return pose;
        }

        LinkPose linkPoseFromFrame(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &position)
        {
            LinkPose pose;
            pose.position = position;
            pose.orientation = canonical(Eigen::Quaterniond(rotation).normalized());
            return pose;
        }

        int linkIndexOrThrow(const RobotModel &model, const std::string &name)
        {
            const int index = model.findLink(name);
            if (index >= 0)
            {
                return index;
            }
            std::string names;
            for (const std::string &l : model.linkNames())
            {
                names += (names.empty() ? "" : ", ") + l;
            }
            throw util::Exception("robot '" + model.name() + "'",
                                  "has no link '" + name + "'; expected one of: " + (names.empty() ? "(none)" : names));
        }

        LinkPose computeLinkPose(const RobotModel &model, RobotData &data, int link,
                                 const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            const std::size_t links = model.linkNames().size();
            if (link < 0 || static_cast<std::size_t>(link) >= links)
            {
                throw util::Exception("robot '" + model.name() + "'", "link index " + std::to_string(link) +
                                                                          " out of range; expected 0 to " +
                                                                          std::to_string(static_cast<long>(links) - 1));
            }
            const auto &frames = computeLinkFrames(model, data, q);
            const Eigen::Isometry3d &frame = frames[static_cast<std::size_t>(link)];
            return linkPoseFromFrame(frame.linear(), frame.translation());
        }

        LinkPose computeLinkPose(const RobotModel &model, RobotData &data, const std::string &link,
                                 const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            return computeLinkPose(model, data, linkIndexOrThrow(model, link), q);
        }
    }  // namespace robots
}  // namespace ompl_kef
