/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/KinematicTree.h>
#include <ompl_kef/robots/KinematicTreeAlgorithms.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace ompl_kef
{
    namespace robots
    {
        struct KinematicTree::Built
        {
            std::vector<std::string> jointNames;
            Eigen::VectorXd lower;
            Eigen::VectorXd upper;
            std::vector<bool> continuous;
            std::vector<TreeBody> bodies;
            std::vector<TreeLink> links;
            Eigen::VectorXd armature;
            std::vector<int> linkParents;  // per link: the link on the other side of its joint, -1 for the root
            std::vector<int> jointLinks;   // per planned joint: its child link
        };

        namespace
        {
            std::string number(double v)
            {
                std::ostringstream s;
                s << v;
                return s.str();
            }

            bool movable(const JointDescription &j)
            {
                return j.type != JointType::FIXED;
            }

            /** \brief Rotation about unit axis \p a by \p angle (Rodrigues). */
            Eigen::Matrix3d axisRotation(const Eigen::Vector3d &a, double angle)
            {
                return Eigen::AngleAxisd(angle, a).toRotationMatrix();
            }

            /** \brief How a joint's value is set: by a planned coordinate (value = multiplier * q + offset) or
                locked at a constant (coordinate -1, value = offset). */
            struct JointValue
            {
                int coordinate{-1};
                double multiplier{0.0};
                double offset{0.0};
            };
        }  // namespace

        KinematicTree::Built KinematicTree::build(const RobotDescription &d, const KinematicTreeOptions &options)
        {
            const std::string &src = d.source.empty() ? d.name : d.source;
            const std::size_t nLinks = d.links.size();
            if (nLinks == 0 || d.root < 0 || static_cast<std::size_t>(d.root) >= nLinks)
            {
                throw Exception(src, "has no links or an invalid root; expected a kinematic tree");
            }
            std::map<std::string, int> jointByName;
            std::vector<int> parentJoint(nLinks, -1);
            std::vector<std::vector<int>> childJoints(nLinks);
            for (std::size_t i = 0; i < d.joints.size(); ++i)
            {
                const JointDescription &j = d.joints[i];
                if (j.parent < 0 || j.child < 0 || static_cast<std::size_t>(j.parent) >= nLinks ||
                    static_cast<std::size_t>(j.child) >= nLinks)
                {
                    throw Exception(src, "joint '" + j.name + "' has an invalid parent or child link index");
                }
                if (!jointByName.emplace(j.name, static_cast<int>(i)).second)
                {
                    throw Exception(src, "joint '" + j.name + "' appears twice; expected unique joint names");
                }
                if (parentJoint[static_cast<std::size_t>(j.child)] >= 0 || j.child == d.root)
                {
                    throw Exception(src, "link '" + d.links[static_cast<std::size_t>(j.child)].name +
                                             "' is the child of more than one joint or the root; expected a tree");
                }
                parentJoint[static_cast<std::size_t>(j.child)] = static_cast<int>(i);
                childJoints[static_cast<std::size_t>(j.parent)].push_back(static_cast<int>(i));
            }
            // Siblings in name order, so that the depth-first order does not depend on the input's order.
            for (auto &children : childJoints)
            {
                std::sort(children.begin(), children.end(),
                          [&](int a, int b) {
                              return d.joints[static_cast<std::size_t>(a)].name <
                                     d.joints[static_cast<std::size_t>(b)].name;
                          });
            }
            // Depth first, each joint before its child's subtree, with a stack of its own (a recursion overflowed
            // the call stack on a chain of 20,000 links): an entry >= 0 is a link to enter, -1 - j joint j.
            std::vector<int> depthFirstJoints;
            std::vector<bool> reached(nLinks, false);
            std::vector<int> pending{d.root};
            while (!pending.empty())
            {
                const int top = pending.back();
                pending.pop_back();
                if (top < 0)
                {
                    const int j = -1 - top;
                    depthFirstJoints.push_back(j);
                    pending.push_back(d.joints[static_cast<std::size_t>(j)].child);
                    continue;
                }
                if (reached[static_cast<std::size_t>(top)])
                {
                    continue;
                }
                reached[static_cast<std::size_t>(top)] = true;
                const std::vector<int> &children = childJoints[static_cast<std::size_t>(top)];
                for (auto it = children.rbegin(); it != children.rend(); ++it)
                {
                    pending.push_back(-1 - *it);
                }
            }
            for (std::size_t l = 0; l < nLinks; ++l)
            {
                if (!reached[l])
                {
                    throw Exception(src, "link '" + d.links[l].name + "' is not connected to the root link '" +
                                             d.links[static_cast<std::size_t>(d.root)].name + "'; expected a tree");
                }
            }

            // ---- Planned joints ----
            std::vector<int> planned;
            auto movableNames = [&]()
            {
                std::string names;
                for (int j : depthFirstJoints)
                {
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                    if (movable(jd) && jd.mimicJoint.empty())
                    {
                        names += (names.empty() ? "" : ", ") + jd.name;
                    }
                }
                return names.empty() ? std::string("(none)") : names;
            };
            if (!options.plannedJoints.empty())
            {
                for (const std::string &name : options.plannedJoints)
                {
                    auto it = jointByName.find(name);
                    if (it == jointByName.end())
                    {
                        throw Exception(src,
                                        "planned joint '" + name + "' not found; expected one of: " + movableNames());
                    }
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(it->second)];
                    if (!movable(jd))
                    {
                        throw Exception(src,
                                        "planned joint '" + name + "' is fixed; expected one of: " + movableNames());
                    }
                    if (!jd.mimicJoint.empty())
                    {
                        throw Exception(src, "planned joint '" + name + "' mimics '" + jd.mimicJoint +
                                                 "'; plan that joint instead");
                    }
                    if (std::find(planned.begin(), planned.end(), it->second) != planned.end())
                    {
                        throw Exception(src, "planned joint '" + name + "' is listed twice");
                    }
                    planned.push_back(it->second);
                }
            }
            else if (!options.tipLink.empty())
            {
                int tip = -1;
                for (std::size_t l = 0; l < nLinks; ++l)
                {
                    if (d.links[l].name == options.tipLink)
                    {
                        tip = static_cast<int>(l);
                    }
                }
                if (tip < 0)
                {
                    throw Exception(src, "tip link '" + options.tipLink + "' not found; expected an existing link");
                }
                for (int l = tip; parentJoint[static_cast<std::size_t>(l)] >= 0;
                     l = d.joints[static_cast<std::size_t>(parentJoint[static_cast<std::size_t>(l)])].parent)
                {
                    const int j = parentJoint[static_cast<std::size_t>(l)];
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                    if (movable(jd) && jd.mimicJoint.empty())
                    {
                        planned.push_back(j);
                    }
                }
                std::reverse(planned.begin(), planned.end());
                if (planned.empty())
                {
                    throw Exception(src, "the chain from the root to tip link '" + options.tipLink +
                                             "' has no movable joint; expected at least one");
                }
            }
            else
            {
                for (int j : depthFirstJoints)
                {
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                    if (movable(jd) && jd.mimicJoint.empty())
                    {
                        planned.push_back(j);
                    }
                }
            }
            if (planned.empty())
            {
                throw Exception(src,
                                "has no movable joint to plan; expected at least one revolute, continuous or "
                                "prismatic joint");
            }

            // ---- Joint space of the planned joints ----
            Built out;
            const double pi = boost::math::constants::pi<double>();
            const auto n = static_cast<Eigen::Index>(planned.size());
            out.lower.resize(n);
            out.upper.resize(n);
            for (Eigen::Index c = 0; c < n; ++c)
            {
                const JointDescription &jd = d.joints[static_cast<std::size_t>(planned[static_cast<std::size_t>(c)])];
                out.jointNames.push_back(jd.name);
                const bool cont = jd.type == JointType::CONTINUOUS;
                out.continuous.push_back(cont);
                out.lower[c] = cont ? -pi : jd.lower;
                out.upper[c] = cont ? pi : jd.upper;
                if (!cont && !(jd.lower < jd.upper))
                {
                    throw Exception(src, "planned joint '" + jd.name + "' has limits [" + number(jd.lower) + ", " +
                                             number(jd.upper) + "]; expected <limit> with lower < upper");
                }
            }

            // ---- Value of every joint: planned, mimic or locked ----
            for (const auto &entry : options.lockedValues)
            {
                auto it = jointByName.find(entry.first);
                if (it == jointByName.end())
                {
                    throw Exception(src, "locked joint '" + entry.first + "' not found");
                }
                const JointDescription &jd = d.joints[static_cast<std::size_t>(it->second)];
                if (!movable(jd) || !jd.mimicJoint.empty() ||
                    std::find(planned.begin(), planned.end(), it->second) != planned.end())
                {
                    throw Exception(
                        src, "joint '" + entry.first + "' cannot be locked: it is fixed, a mimic joint or planned");
                }
                const bool limited = jd.type == JointType::REVOLUTE || jd.type == JointType::PRISMATIC;
                if (!std::isfinite(entry.second) || (limited && (entry.second < jd.lower || entry.second > jd.upper)))
                {
                    throw Exception(src, "locked value " + number(entry.second) + " of joint '" + entry.first +
                                             "' is outside its limits [" + number(jd.lower) + ", " + number(jd.upper) +
                                             "]");
                }
            }
            std::vector<JointValue> value(d.joints.size());
            std::vector<int> state(d.joints.size(), 0);  // 0 unresolved, 1 in progress, 2 done
            // Each joint's value; a mimic joint takes its leader's, resolved first along the mimic chain (a loop,
            // not a recursion: a long chain must not overflow the call stack).
            auto ownValue = [&](int j)
            {
                const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                JointValue v;
                const auto p = std::find(planned.begin(), planned.end(), j);
                if (!movable(jd))
                {
                    v.offset = 0.0;
                }
                else if (p != planned.end())
                {
                    v.coordinate = static_cast<int>(p - planned.begin());
                    v.multiplier = 1.0;
                }
                else
                {
                    auto locked = options.lockedValues.find(jd.name);
                    if (locked != options.lockedValues.end())
                    {
                        v.offset = locked->second;
                    }
                    else if (jd.type == JointType::REVOLUTE || jd.type == JointType::PRISMATIC)
                    {
                        v.offset = std::min(std::max(0.0, jd.lower), jd.upper);
                    }
                }
                return v;
            };
            auto isMimic = [&](int j)
            {
                const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                return movable(jd) && std::find(planned.begin(), planned.end(), j) == planned.end() &&
                       !jd.mimicJoint.empty();
            };
            auto finish = [&](int j, JointValue v)
            {
                if (v.coordinate >= 0 && v.multiplier == 0.0)
                {
                    v.coordinate = -1;
                }
                value[static_cast<std::size_t>(j)] = v;
                state[static_cast<std::size_t>(j)] = 2;
            };
            for (std::size_t first = 0; first < d.joints.size(); ++first)
            {
                std::vector<int> chain;  // mimic joints waiting for their leader, the first one first
                int j = static_cast<int>(first);
                while (state[static_cast<std::size_t>(j)] != 2)
                {
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                    if (state[static_cast<std::size_t>(j)] == 1)
                    {
                        throw Exception(src, "mimic joints form a cycle through '" + jd.name + "'; expected a chain");
                    }
                    state[static_cast<std::size_t>(j)] = 1;
                    if (!isMimic(j))
                    {
                        finish(j, ownValue(j));
                        break;
                    }
                    auto it = jointByName.find(jd.mimicJoint);
                    if (it == jointByName.end())
                    {
                        throw Exception(src, "joint '" + jd.name + "' mimics '" + jd.mimicJoint +
                                                 "', which does not exist; expected an existing joint");
                    }
                    chain.push_back(j);
                    j = it->second;
                }
                for (auto c = chain.rbegin(); c != chain.rend(); ++c)
                {
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(*c)];
                    const JointValue &s = value[static_cast<std::size_t>(jointByName.at(jd.mimicJoint))];
                    JointValue v;
                    v.coordinate = s.coordinate;
                    v.multiplier = jd.mimicMultiplier * s.multiplier;
                    v.offset = jd.mimicMultiplier * s.offset + jd.mimicOffset;
                    finish(*c, v);
                }
            }

            // ---- Bodies and links, depth first; fixed and locked joints lump links into one body ----
            out.links.resize(nLinks);
            std::vector<Eigen::Vector3d> moment;           // per body: sum m c (body frame)
            std::vector<Eigen::Matrix3d> inertiaAtOrigin;  // per body: inertia about the body origin
            // Depth first as above, each joint's body made before its child's subtree is placed, with a stack of
            // its own (the order of the bodies and of every sum is that of the recursion it replaced).
            struct Placement
            {
                int link;  // a link to place, or -1 - j: joint j, from a link placed in body with R, p
                int body;
                Eigen::Matrix3d R;
                Eigen::Vector3d p;
            };
            std::vector<Placement> toPlace{{d.root, -1, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}};
            while (!toPlace.empty())
            {
                const Placement top = toPlace.back();
                toPlace.pop_back();
                const Eigen::Matrix3d &R = top.R;
                const Eigen::Vector3d &p = top.p;
                const int body = top.body;
                if (top.link < 0)
                {
                    const int j = -1 - top.link;
                    const JointDescription &jd = d.joints[static_cast<std::size_t>(j)];
                    const JointValue &v = value[static_cast<std::size_t>(j)];
                    const Eigen::Matrix3d Rj = R * jd.rotation;
                    const Eigen::Vector3d pj = p + R * jd.translation;
                    if (v.coordinate < 0)
                    {
                        // Rigid: fixed, locked, or a mimic of a locked joint.
                        if (jd.type == JointType::PRISMATIC)
                        {
                            toPlace.push_back({jd.child, body, Rj, pj + Rj * jd.axis * v.offset});
                        }
                        else if (movable(jd))
                        {
                            toPlace.push_back({jd.child, body, Rj * axisRotation(jd.axis, v.offset), pj});
                        }
                        else
                        {
                            toPlace.push_back({jd.child, body, Rj, pj});
                        }
                        continue;
                    }
                    TreeBody tb;
                    tb.joint = jd.name;
                    tb.parent = body;
                    tb.prismatic = jd.type == JointType::PRISMATIC;
                    tb.rotation = Rj;
                    tb.translation = pj;
                    tb.axis = jd.axis;
                    tb.coordinate = v.coordinate;
                    tb.multiplier = v.multiplier;
                    tb.offset = v.offset;
                    out.bodies.push_back(tb);
                    moment.emplace_back(Eigen::Vector3d::Zero());
                    inertiaAtOrigin.emplace_back(Eigen::Matrix3d::Zero());
                    toPlace.push_back({jd.child, static_cast<int>(out.bodies.size()) - 1, Eigen::Matrix3d::Identity(),
                                       Eigen::Vector3d::Zero()});
                    continue;
                }
                const int link = top.link;
                const LinkDescription &ld = d.links[static_cast<std::size_t>(link)];
                TreeLink &tl = out.links[static_cast<std::size_t>(link)];
                tl.name = ld.name;
                tl.body = body;
                tl.rotation = R;
                tl.translation = p;
                tl.mass = ld.mass;
                tl.com = ld.com;
                tl.inertia = ld.inertia;
                if (body >= 0)
                {
                    const auto b = static_cast<std::size_t>(body);
                    const Eigen::Vector3d c = p + R * ld.com;
                    out.bodies[b].mass += ld.mass;
                    moment[b] += ld.mass * c;
                    inertiaAtOrigin[b] += R * ld.inertia * R.transpose() +
                                          ld.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
                }
                const std::vector<int> &children = childJoints[static_cast<std::size_t>(link)];
                for (auto it = children.rbegin(); it != children.rend(); ++it)
                {
                    toPlace.push_back({-1 - *it, body, R, p});
                }
            }
            for (std::size_t b = 0; b < out.bodies.size(); ++b)
            {
                TreeBody &tb = out.bodies[b];
                tb.com = tb.mass > 0.0 ? Eigen::Vector3d(moment[b] / tb.mass) : Eigen::Vector3d::Zero();
                tb.inertia = inertiaAtOrigin[b] - tb.mass * (tb.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                             tb.com * tb.com.transpose());
            }

            // ---- Link adjacency and the link each planned joint moves ----
            out.linkParents.assign(nLinks, -1);
            for (const JointDescription &jd : d.joints)
            {
                out.linkParents[static_cast<std::size_t>(jd.child)] = jd.parent;
            }
            // The link a planned joint moves is its own child link (not guessed from link frames: a link fixed
            // to that child with an identity origin has the same frame).
            out.jointLinks.assign(static_cast<std::size_t>(n), -1);
            for (Eigen::Index c = 0; c < n; ++c)
            {
                out.jointLinks[static_cast<std::size_t>(c)] =
                    d.joints[static_cast<std::size_t>(planned[static_cast<std::size_t>(c)])].child;
            }

            // ---- Armature ----
            out.armature = Eigen::VectorXd::Zero(n);
            if (options.armature.size() == 1)
            {
                out.armature.setConstant(options.armature[0]);
            }
            else if (options.armature.size() == static_cast<std::size_t>(n))
            {
                for (Eigen::Index c = 0; c < n; ++c)
                {
                    out.armature[c] = options.armature[static_cast<std::size_t>(c)];
                }
            }
            else if (!options.armature.empty())
            {
                throw Exception(src, "armature has " + std::to_string(options.armature.size()) +
                                         " values; expected 1 or one per planned joint (" + std::to_string(n) + ")");
            }
            for (Eigen::Index c = 0; c < n; ++c)
            {
                if (!std::isfinite(out.armature[c]) || out.armature[c] < 0.0)
                {
                    throw Exception(src, "armature of joint '" + out.jointNames[static_cast<std::size_t>(c)] + "' is " +
                                             number(out.armature[c]) + "; expected a finite value >= 0");
                }
            }
            return out;
        }

        KinematicTree::KinematicTree(const RobotDescription &description, const KinematicTreeOptions &options,
                                     const std::string &name)
            : KinematicTree(build(description, options), name.empty() ? description.name : name)
        {
        }

        KinematicTree::KinematicTree(Built built, const std::string &name)
            : RobotModel(name, std::move(built.jointNames), std::move(built.lower), std::move(built.upper),
                         std::move(built.continuous)),
              bodies_(std::move(built.bodies)),
              links_(std::move(built.links)),
              armature_(std::move(built.armature))
        {
            std::vector<std::string> names;
            for (const TreeLink &l : links_)
            {
                names.push_back(l.name);
            }
            setLinks(std::move(names), std::move(built.linkParents), std::move(built.jointLinks));
            identityProjection_ = bodies_.size() == dimension();
            for (std::size_t b = 0; b < bodies_.size() && identityProjection_; ++b)
            {
                identityProjection_ = bodies_[b].coordinate == static_cast<int>(b) && bodies_[b].multiplier == 1.0 &&
                                      bodies_[b].offset == 0.0;
            }
        }

        int KinematicTree::linkIndex(const std::string &name) const
        {
            for (std::size_t l = 0; l < links_.size(); ++l)
            {
                if (links_[l].name == name)
                {
                    return static_cast<int>(l);
                }
            }
            throw Exception("robot '" + this->name() + "'", "link '" + name + "' not found");
        }

        KinematicTreeData::KinematicTreeData(const KinematicTree &model)
            : RobotData(model, model.dimension()),
              bodyRotation(model.bodies().size(), Eigen::Matrix3d::Identity()),
              bodyTranslation(model.bodies().size(), Eigen::Vector3d::Zero()),
              motion(model.bodies().size(), Vector6d::Zero()),
              linkRotation(model.links().size(), Eigen::Matrix3d::Identity()),
              linkTranslation(model.links().size(), Eigen::Vector3d::Zero()),
              compositeMass(model.bodies().size(), 0.0),
              compositeMoment(model.bodies().size(), Eigen::Vector3d::Zero()),
              compositeInertia(model.bodies().size(), Eigen::Matrix3d::Zero()),
              force(model.bodies().size(), Vector6d::Zero()),
              velocity(model.bodies().size(), Vector6d::Zero()),
              subtreeMomentum(model.bodies().size(), Vector6d::Zero()),
              H(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(model.bodies().size()),
                                      static_cast<Eigen::Index>(model.bodies().size()))),
              dH(model.bodies().size(), H)
        {
        }

        std::unique_ptr<RobotData> KinematicTree::createData() const
        {
            return std::make_unique<KinematicTreeData>(*this);
        }

        void KinematicTree::massMatrix(RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            computeCompositeRigidBodyMassMatrix(*this, static_cast<KinematicTreeData &>(data), q);
        }

        void KinematicTree::massMatrixDerivatives(RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            computeCompositeRigidBodyMassMatrixDerivatives(*this, static_cast<KinematicTreeData &>(data), q);
        }

        double KinematicTree::kineticEnergyDerivatives(RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                       const Eigen::Ref<const Eigen::VectorXd> &v) const
        {
            return computeKineticEnergyRecursive(*this, static_cast<KinematicTreeData &>(data), q, v);
        }

        void KinematicTree::linkFrames(RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            auto &d = static_cast<KinematicTreeData &>(data);
            computeForwardKinematics(*this, d, q);
            for (std::size_t l = 0; l < links_.size(); ++l)
            {
                d.linkFrames[l].linear() = d.linkRotation[l];
                d.linkFrames[l].translation() = d.linkTranslation[l];
            }
        }
    }  // namespace robots
}  // namespace ompl_kef
