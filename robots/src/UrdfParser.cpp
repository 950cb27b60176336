/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <console_bridge/console.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/DataFiles.h>
#include <ompl_kef/robots/UrdfParser.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "UrdfDomParser.h"

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            /** \brief Collects the messages urdfdom logs through console_bridge while it parses, so that its
                reason for rejecting a file ends up in our exception instead of on stderr. */
            class MessageCollector : public console_bridge::OutputHandler
            {
            public:
                void log(const std::string &text, console_bridge::LogLevel level, const char * /*filename*/,
                         int /*line*/) override
                {
                    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                    {
                        errors.push_back(text);
                    }
                }
                std::vector<std::string> errors;
            };

            /** \brief urdfdom reports through a process-wide console_bridge handler: one parse at a time. */
            std::mutex &parserMutex()
            {
                static std::mutex mutex;
                return mutex;
            }

            Eigen::Vector3d toEigen(const urdf::Vector3 &v)
            {
                return {v.x, v.y, v.z};
            }

            Eigen::Matrix3d toEigen(const urdf::Rotation &r)
            {
                return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
            }

            std::string formatNumber(double v)
            {
                std::ostringstream s;
                s << v;
                return s.str();
            }

            LinkDescription convertLink(const urdf::Link &link, const std::string &source)
            {
                LinkDescription out;
                out.name = link.name;
                if (!link.inertial)
                {
                    return out;  // no <inertial>: zero mass, zero inertia
                }
                const urdf::Inertial &in = *link.inertial;
                const std::string where = source + ": <link name=\"" + link.name + "\"> <inertial>";
                if (!std::isfinite(in.mass) || in.mass < 0.0)
                {
                    throw Exception(where,
                                    "<mass value=\"" + formatNumber(in.mass) + "\">; expected a finite mass >= 0");
                }
                Eigen::Matrix3d inertia;
                inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
                const Eigen::Vector3d com = toEigen(in.origin.position);
                if (!inertia.allFinite() || !com.allFinite())
                {
                    throw Exception(where, "non-finite <origin> or <inertia>; expected finite numbers");
                }
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
                const double scale = std::max(1.0, inertia.cwiseAbs().maxCoeff());
                if (eig.eigenvalues()[0] < -1e-12 * scale)
                {
                    std::ostringstream msg;
                    msg << "<inertia> has eigenvalues " << eig.eigenvalues().transpose()
                        << "; expected a symmetric positive semi-definite inertia tensor";
                    throw Exception(where, msg.str());
                }
                const Eigen::Matrix3d rotation = toEigen(in.origin.rotation);
                out.mass = in.mass;
                out.com = com;
                out.inertia = rotation * inertia * rotation.transpose();
                return out;
            }

            JointDescription convertJoint(const urdf::Joint &joint, const std::map<std::string, int> &linkIndex,
                                          const std::string &source)
            {
                JointDescription out;
                out.name = joint.name;
                const std::string where = source + ": <joint name=\"" + joint.name + "\">";
                switch (joint.type)
                {
                    case urdf::Joint::FIXED:
                        out.type = JointType::FIXED;
                        break;
                    case urdf::Joint::REVOLUTE:
                        out.type = JointType::REVOLUTE;
                        break;
                    case urdf::Joint::CONTINUOUS:
                        out.type = JointType::CONTINUOUS;
                        break;
                    case urdf::Joint::PRISMATIC:
                        out.type = JointType::PRISMATIC;
                        break;
                    default:
                        throw Exception(where,
                                        "unsupported joint type; expected fixed, revolute, continuous or "
                                        "prismatic");
                }
                auto parent = linkIndex.find(joint.parent_link_name);
                if (parent == linkIndex.end())
                {
                    throw Exception(where, "<parent link=\"" + joint.parent_link_name +
                                               "\"> names no link; expected an existing link");
                }
                auto child = linkIndex.find(joint.child_link_name);
                if (child == linkIndex.end())
                {
                    throw Exception(where, "<child link=\"" + joint.child_link_name +
                                               "\"> names no link; expected an existing link");
                }
                out.parent = parent->second;
                out.child = child->second;
                out.rotation = toEigen(joint.parent_to_joint_origin_transform.rotation);
                out.translation = toEigen(joint.parent_to_joint_origin_transform.position);
                if (!out.translation.allFinite() || !out.rotation.allFinite())
                {
                    throw Exception(where, "non-finite <origin>; expected finite xyz and rpy");
                }
                if (out.type != JointType::FIXED)
                {
                    const Eigen::Vector3d axis = toEigen(joint.axis);
                    if (!axis.allFinite() || axis.norm() < 1e-12)
                    {
                        throw Exception(where, "<axis> is zero or not finite; expected a non-zero direction");
                    }
                    out.axis = axis.normalized();
                }
                if (out.type == JointType::REVOLUTE || out.type == JointType::PRISMATIC)
                {
                    if (!joint.limits)
                    {
                        throw Exception(where,
                                        "has no <limit>; expected lower and upper limits for a revolute or "
                                        "prismatic joint");
                    }
                    out.lower = joint.limits->lower;
                    out.upper = joint.limits->upper;
                    if (!std::isfinite(out.lower) || !std::isfinite(out.upper) || out.lower > out.upper)
                    {
                        throw Exception(where, "<limit lower=\"" + formatNumber(out.lower) + "\" upper=\"" +
                                                   formatNumber(out.upper) +
                                                   "\">; expected finite limits with lower <= upper");
                    }
                }
                if (joint.mimic)
                {
                    out.mimicJoint = joint.mimic->joint_name;
                    out.mimicMultiplier = joint.mimic->multiplier;
                    out.mimicOffset = joint.mimic->offset;
                    if (!std::isfinite(out.mimicMultiplier) || !std::isfinite(out.mimicOffset))
                    {
                        throw Exception(where, "<mimic> multiplier or offset is not finite; expected finite numbers");
                    }
                }
                return out;
            }

            RobotDescription convert(const urdf::ModelInterface &model, const std::string &source)
            {
                RobotDescription out;
                out.name = model.getName();
                out.source = source;
                std::map<std::string, int> linkIndex;
                for (const auto &entry : model.links_)
                {
                    linkIndex[entry.first] = static_cast<int>(out.links.size());
                    out.links.push_back(convertLink(*entry.second, source));
                }
                for (const auto &entry : model.joints_)
                {
                    out.joints.push_back(convertJoint(*entry.second, linkIndex, source));
                }
                const auto root = model.getRoot();
                if (!root)
                {
                    throw Exception(source, "has no root link; expected one link that is no joint's child");
                }
                out.root = linkIndex.at(root->name);
                return out;
            }

        }  // namespace

        namespace detail
        {
            ParsedUrdf::~ParsedUrdf()
            {
                if (model_)
                {
                    for (auto &entry : model_->links_)
                    {
                        if (entry.second)
                        {
                            entry.second->child_links.clear();
                            entry.second->child_joints.clear();
                            entry.second->parent_joint.reset();
                        }
                    }
                }
            }

            std::unique_ptr<ParsedUrdf> parseUrdfDom(const std::string &xml, const std::string &source)
            {
                urdf::ModelInterfaceSharedPtr model;
                MessageCollector collector;
                {
                    std::lock_guard<std::mutex> lock(parserMutex());
                    console_bridge::useOutputHandler(&collector);
                    try
                    {
                        model = urdf::parseURDF(xml);
                    }
                    catch (const std::exception &e)
                    {
                        collector.errors.emplace_back(e.what());
                    }
                    console_bridge::restorePreviousOutputHandler();
                }
                auto parsed = std::make_unique<ParsedUrdf>(model);  // releases the links on every path
                if (!model || !collector.errors.empty())
                {
                    std::string reason =
                        collector.errors.empty() ? "not a valid URDF document" : collector.errors.front();
                    for (std::size_t i = 1; i < collector.errors.size(); ++i)
                    {
                        reason += "; " + collector.errors[i];
                    }
                    throw Exception(source, "URDF rejected by urdfdom: " + reason);
                }
                return parsed;
            }
        }  // namespace detail

        RobotDescription parseUrdfString(const std::string &xml, const std::string &source)
        {
            const std::unique_ptr<detail::ParsedUrdf> model = detail::parseUrdfDom(xml, source);
            return convert(**model, source);
        }

        RobotDescription parseUrdfFile(const std::string &path)
        {
            refuseDirectory(path, path, "a readable .urdf file");
            std::ifstream in(path, std::ios::binary);
            if (!in)
            {
                throw Exception(path, "cannot open the URDF file for reading; expected a readable .urdf file");
            }
            std::ostringstream text;
            text << in.rdbuf();
            if (in.bad())
            {
                throw Exception(path, "read error; expected a readable .urdf file");
            }
            return parseUrdfString(text.str(), path);
        }

        RobotDescription removeSubtree(const RobotDescription &description, const std::string &link)
        {
            int target = -1;
            for (std::size_t i = 0; i < description.links.size(); ++i)
            {
                if (description.links[i].name == link)
                {
                    target = static_cast<int>(i);
                }
            }
            if (target < 0)
            {
                throw Exception(description.source, "link '" + link + "' not found; expected an existing link");
            }
            if (target == description.root)
            {
                throw Exception(description.source, "link '" + link + "' is the root; cannot remove the whole robot");
            }
            // Mark the subtree: repeat until no joint adds a removed child.
            std::vector<bool> removed(description.links.size(), false);
            removed[static_cast<std::size_t>(target)] = true;
            for (bool grew = true; grew;)
            {
                grew = false;
                for (const JointDescription &j : description.joints)
                {
                    if (removed[static_cast<std::size_t>(j.parent)] && !removed[static_cast<std::size_t>(j.child)])
                    {
                        removed[static_cast<std::size_t>(j.child)] = true;
                        grew = true;
                    }
                }
            }
            RobotDescription out;
            out.name = description.name;
            out.source = description.source;
            std::vector<int> newIndex(description.links.size(), -1);
            for (std::size_t i = 0; i < description.links.size(); ++i)
            {
                if (!removed[i])
                {
                    newIndex[i] = static_cast<int>(out.links.size());
                    out.links.push_back(description.links[i]);
                }
            }
            for (const JointDescription &j : description.joints)
            {
                if (!removed[static_cast<std::size_t>(j.child)])
                {
                    JointDescription copy = j;
                    copy.parent = newIndex[static_cast<std::size_t>(j.parent)];
                    copy.child = newIndex[static_cast<std::size_t>(j.child)];
                    out.joints.push_back(copy);
                }
            }
            out.root = newIndex[static_cast<std::size_t>(description.root)];
            return out;
        }
    }  // namespace robots
}  // namespace ompl_kef
