/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace ompl_kef
{
    namespace collision
    {
        namespace
        {
            constexpr double MAX_SCENE_NUMBER = 1e6;

            /** \brief "SOURCE:LINE" of \p mark, or SOURCE where yaml-cpp knows no line. */
            std::string lineOf(const std::string &source, const YAML::Mark &mark)
            {
                return mark.is_null() ? source : source + ":" + std::to_string(mark.line + 1);
            }

            std::string lineOf(const std::string &source, const YAML::Node &node)
            {
                return lineOf(source, node.Mark());
            }

            /** \brief Refuses a mapping with a key twice (yaml-cpp keeps the first and drops the other silently). */
            void refuseDuplicateKeys(const YAML::Node &map, const std::string &source, const std::string &prefix)
            {
                std::set<std::string> seen;
                for (auto it = map.begin(); it != map.end(); ++it)
                {
                    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
                    if (!seen.insert(key).second)
                    {
                        throw util::Exception(lineOf(source, it->first),
                                              prefix + key + ": duplicate key; expected each key once");
                    }
                }
            }

            /** \brief Scans a YAML text's lines: refuses a document after the first (a line "---" or "...", alone or
                followed by a blank, once a line of content has been seen; a "---" before any content starts the
                first), and returns whether there is content at all (a line that is not blank, a comment, a
                directive (%) or such a marker). */
            bool scanDocumentLines(const std::string &text, const std::string &source)
            {
                bool content = false;
                std::size_t lineNo = 0, begin = 0;
                while (begin <= text.size())
                {
                    const std::size_t end = std::min(text.find('\n', begin), text.size());
                    const std::string line = text.substr(begin, end - begin);
                    ++lineNo;
                    begin = end + 1;
                    const bool marker = (line.compare(0, 3, "---") == 0 || line.compare(0, 3, "...") == 0) &&
                                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
                    if (marker && content)
                    {
                        throw util::Exception(source + ":" + std::to_string(lineNo),
                                              "a second YAML document; expected one scene mapping");
                    }
                    const std::size_t first = line.find_first_not_of(" \t\r");
                    content =
                        content || (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%');
                }
                return content;
            }

            /** \brief Reads one obstacle entry, with error messages "FILE:LINE: obstacles[i].key: ...". */
            class EntryReader
            {
            public:
                EntryReader(const YAML::Node &node, std::string source, std::string name)
                    : node_(node), source_(std::move(source)), name_(std::move(name))
                {
                    if (!node_.IsMap())
                    {
                        fail(node_, name_, "expected a mapping such as {type: ..., ...}");
                    }
                    refuseDuplicateKeys(node_, source_, name_ + ".");
                }

                [[noreturn]] void fail(const YAML::Node &at, const std::string &what, const std::string &message) const
                {
                    throw util::Exception(lineOf(source_, at), what + ": " + message);
                }

                /** \brief Rejects keys outside \p allowed, naming the first unknown one. */
                void allowOnly(const std::set<std::string> &allowed) const
                {
                    for (auto it = node_.begin(); it != node_.end(); ++it)
                    {
                        const std::string key = it->first.Scalar();
                        if (!allowed.count(key))
                        {
                            std::string list;
                            for (const std::string &k : allowed)
                            {
                                list += (list.empty() ? "" : ", ") + k;
                            }
                            fail(it->first, name_ + "." + key, "unknown key; expected one of: " + list);
                        }
                    }
                }

                bool has(const std::string &key) const { return static_cast<bool>(node_[key]); }

                std::string string(const std::string &key) const
                {
                    const YAML::Node v = required(key);
                    if (!v.IsScalar())
                    {
                        fail(v, name_ + "." + key, "expected a string");
                    }
                    return v.Scalar();
                }

                double number(const std::string &key, bool positive) const
                {
                    const YAML::Node v = required(key);
                    const double x = toNumber(v, name_ + "." + key);
                    if (positive && !(x > 0.0))
                    {
                        fail(v, name_ + "." + key, "expected a number > 0, got " + v.Scalar());
                    }
                    return x;
                }

                /** \brief A list of numbers; \p size 0 accepts any non-empty length. */
                Eigen::VectorXd vector(const std::string &key, std::size_t size, bool positive = false) const
                {
                    const YAML::Node v = required(key);
                    const std::string what = name_ + "." + key;
                    if (!v.IsSequence() || v.size() == 0 || (size != 0 && v.size() != size))
                    {
                        fail(v, what,
                             size ? "expected a list of " + std::to_string(size) + " numbers" +
                                        (v.IsSequence() ? ", got " + std::to_string(v.size()) : "")
                                  : "expected a non-empty list of numbers");
                    }
                    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
                    for (std::size_t i = 0; i < v.size(); ++i)
                    {
                        out[static_cast<Eigen::Index>(i)] = toNumber(v[i], what + "[" + std::to_string(i) + "]");
                        if (positive && !(out[static_cast<Eigen::Index>(i)] > 0.0))
                        {
                            fail(v[i], what + "[" + std::to_string(i) + "]", "expected a number > 0");
                        }
                    }
                    return out;
                }

                /** \brief A non-empty list of non-empty strings. */
                std::vector<std::string> strings(const std::string &key) const
                {
                    const YAML::Node v = required(key);
                    const std::string what = name_ + "." + key;
                    if (!v.IsSequence() || v.size() == 0)
                    {
                        fail(v, what, "expected a non-empty list of link names");
                    }
                    std::vector<std::string> out;
                    for (std::size_t i = 0; i < v.size(); ++i)
                    {
                        if (!v[i].IsScalar() || v[i].Scalar().empty())
                        {
                            fail(v[i], what + "[" + std::to_string(i) + "]", "expected a link name");
                        }
                        out.push_back(v[i].Scalar());
                    }
                    return out;
                }

                Eigen::Vector3d optionalVector3(const std::string &key, const Eigen::Vector3d &fallback,
                                                bool positive = false) const
                {
                    return has(key) ? Eigen::Vector3d(vector(key, 3, positive)) : fallback;
                }

                const YAML::Node &node() const { return node_; }
                const std::string &name() const { return name_; }

            private:
                YAML::Node required(const std::string &key) const
                {
                    const YAML::Node v = node_[key];
                    if (!v)
                    {
                        fail(node_, name_, "missing key '" + key + "'");
                    }
                    return v;
                }

                double toNumber(const YAML::Node &v, const std::string &what) const
                {
                    // At most 10^6 in magnitude (metres, radians, scale factors): FCL's bounding volumes overflow
                    // on sizes near 1e300 and such an obstacle collided with nothing.
                    double x = 0.0;
                    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !(std::abs(x) <= MAX_SCENE_NUMBER))
                    {
                        fail(v, what,
                             "expected a finite number of magnitude at most 1e6" +
                                 (v.IsScalar() ? ", got '" + v.Scalar() + "'" : ""));
                    }
                    return x;
                }

                YAML::Node node_;
                std::string source_;
                std::string name_;
            };

            Eigen::Isometry3d poseOf(const EntryReader &e)
            {
                const Eigen::Vector3d position = e.optionalVector3("position", Eigen::Vector3d::Zero());
                const Eigen::Vector3d rpy = e.optionalVector3("rpy", Eigen::Vector3d::Zero());
                Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
                pose.translation() = position;
                // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
                pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
                return pose;
            }

            WorkspaceObstacle readObstacle(const EntryReader &e, const std::string &baseDirectory)
            {
                WorkspaceObstacle o;
                const std::string type = e.string("type");
                if (type == "box")
                {
                    e.allowOnly({"type", "size", "position", "rpy", "name", "touch_links"});
                    o.type = WorkspaceObstacle::Type::BOX;
                    o.size = e.vector("size", 3, true);
                }
                else if (type == "sphere")
                {
                    e.allowOnly({"type", "radius", "position", "name", "touch_links"});
                    o.type = WorkspaceObstacle::Type::SPHERE;
                    o.radius = e.number("radius", true);
                }
                else if (type == "cylinder")
                {
                    e.allowOnly({"type", "radius", "length", "position", "rpy", "name", "touch_links"});
                    o.type = WorkspaceObstacle::Type::CYLINDER;
                    o.radius = e.number("radius", true);
                    o.length = e.number("length", true);
                }
                else if (type == "mesh")
                {
                    e.allowOnly({"type", "file", "scale", "position", "rpy", "name", "touch_links"});
                    o.type = WorkspaceObstacle::Type::MESH;
                    const std::string file = e.string("file");
                    o.meshFile =
                        (!file.empty() && file[0] == '/') || baseDirectory.empty() ? file : baseDirectory + "/" + file;
                    o.scale = e.optionalVector3("scale", Eigen::Vector3d::Ones(), true);
                    if (!std::ifstream(o.meshFile))
                    {
                        e.fail(e.node()["file"], e.name() + ".file",
                               "cannot read mesh '" + o.meshFile + "' (" + std::strerror(errno) + ")");
                    }
                }
                else
                {
                    e.fail(e.node()["type"], e.name() + ".type",
                           "unknown obstacle type '" + type + "'; expected box, sphere, cylinder or mesh");
                }
                o.pose = poseOf(e);
                if (e.has("name"))
                {
                    o.name = e.string("name");
                    if (o.name.empty())
                    {
                        e.fail(e.node()["name"], e.name() + ".name", "expected a non-empty name");
                    }
                }
                if (e.has("touch_links"))
                {
                    o.touchLinks = e.strings("touch_links");
                }
                return o;
            }

            void readCSpaceObstacle(const EntryReader &e, CSpaceObstacles &out)
            {
                const std::string type = e.string("type");
                try
                {
                    if (type == "ball")
                    {
                        e.allowOnly({"type", "center", "radius"});
                        out.addBall(e.vector("center", 0), e.number("radius", true));
                    }
                    else if (type == "box")
                    {
                        e.allowOnly({"type", "lower", "upper"});
                        out.addBox(e.vector("lower", 0), e.vector("upper", 0));
                    }
                    else
                    {
                        e.fail(e.node()["type"], e.name() + ".type",
                               "unknown C-space obstacle type '" + type + "'; expected ball or box");
                    }
                }
                catch (const util::Exception &ex)
                {
                    // Re-throw errors of CSpaceObstacles (dimension, lower < upper) with the file and index.
                    const std::string what = ex.what();
                    if (what.rfind("C-space", 0) == 0)
                    {
                        e.fail(e.node(), e.name(), what);
                    }
                    throw;
                }
            }

            /** \brief `allowed_contacts: [[link, obstacle], ...]`. */
            std::vector<AllowedContact> readAllowedContacts(const YAML::Node &list, const std::string &source)
            {
                std::vector<AllowedContact> out;
                for (std::size_t i = 0; list && i < list.size(); ++i)
                {
                    const YAML::Node e = list[i];
                    const std::string where = lineOf(source, e);
                    if (!e.IsSequence() || e.size() != 2 || !e[0].IsScalar() || !e[1].IsScalar() ||
                        e[0].Scalar().empty() || e[1].Scalar().empty())
                    {
                        throw util::Exception(
                            where, "allowed_contacts[" + std::to_string(i) + "]: expected [link_name, obstacle_name]");
                    }
                    out.push_back(AllowedContact{e[0].Scalar(), e[1].Scalar(),
                                                 where + ": allowed_contacts[" + std::to_string(i) + "]"});
                }
                return out;
            }

            void refuseDuplicateNames(const YAML::Node &obstacles, const Scene &scene)
            {
                std::set<std::string> names;
                for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
                {
                    const std::string &name = scene.obstacles[i].name;
                    if (!name.empty() && !names.insert(name).second)
                    {
                        throw util::Exception(lineOf(scene.source, obstacles[i]),
                                              "obstacles[" + std::to_string(i) + "].name: '" + name +
                                                  "' is given to another obstacle too; expected unique names");
                    }
                }
            }

            YAML::Node sequenceOrEmpty(const YAML::Node &root, const std::string &key, const std::string &source)
            {
                const YAML::Node list = root[key];
                if (list && !list.IsNull() && !list.IsSequence())
                {
                    const YAML::Mark m = list.Mark();
                    throw util::Exception(lineOf(source, m), key + ": expected a list");
                }
                return list;
            }
        }  // namespace

        Scene parseScene(const std::string &text, const std::string &source, const std::string &baseDirectory)
        {
            // A second document (after a --- or ... line) is refused. Found by the lines, not by YAML::LoadAll,
            // which takes unbounded time and memory on malformed input (found by fuzz_scene_yaml).
            const bool hasContent = scanDocumentLines(text, source);
            YAML::Node root;
            try
            {
                root = YAML::Load(text);
            }
            catch (const YAML::Exception &e)
            {
                const std::string where = lineOf(source, e.mark);
                throw util::Exception(where, "invalid YAML (" + e.msg + "); expected a scene mapping");
            }
            Scene scene;
            scene.source = source;
            if (!root || root.IsNull())
            {
                // An empty file (blank and comment lines only) is an empty scene. Content that reads as null is
                // not: yaml-cpp reads a text that starts with a ',' as an empty document and drops the rest.
                if (hasContent)
                {
                    throw util::Exception(source,
                                          "no scene could be read from its content (YAML reads it as null); "
                                          "expected a mapping with keys 'obstacles' and/or 'cspace_obstacles'");
                }
                return scene;
            }
            if (!root.IsMap())
            {
                throw util::Exception(source, "expected a mapping with keys 'obstacles' and/or 'cspace_obstacles'");
            }
            refuseDuplicateKeys(root, source, "");
            for (auto it = root.begin(); it != root.end(); ++it)
            {
                const std::string key = it->first.Scalar();
                if (key != "obstacles" && key != "cspace_obstacles" && key != "allowed_contacts")
                {
                    throw util::Exception(lineOf(source, it->first),
                                          key +
                                              ": unknown key; expected 'obstacles', 'allowed_contacts' or "
                                              "'cspace_obstacles'");
                }
            }
            const YAML::Node obstacles = sequenceOrEmpty(root, "obstacles", source);
            for (std::size_t i = 0; obstacles && i < obstacles.size(); ++i)
            {
                const EntryReader e(obstacles[i], source, "obstacles[" + std::to_string(i) + "]");
                scene.obstacles.push_back(readObstacle(e, baseDirectory));
            }
            refuseDuplicateNames(obstacles, scene);
            scene.allowedContacts = readAllowedContacts(sequenceOrEmpty(root, "allowed_contacts", source), source);
            const YAML::Node cspace = sequenceOrEmpty(root, "cspace_obstacles", source);
            for (std::size_t i = 0; cspace && i < cspace.size(); ++i)
            {
                const EntryReader e(cspace[i], source, "cspace_obstacles[" + std::to_string(i) + "]");
                readCSpaceObstacle(e, scene.cspaceObstacles);
            }
            return scene;
        }

        Scene loadScene(const std::string &filename)
        {
            constexpr std::size_t MAX_SCENE_BYTES = 256u << 20;
            const std::string text = util::readTextFile(filename, "YAML scene file", MAX_SCENE_BYTES);
            const auto slash = filename.find_last_of('/');
            const std::string base = slash == std::string::npos ? "." : filename.substr(0, slash);
            return parseScene(text, filename, slash == 0 ? "/" : base);
        }

        void checkSceneForRobot(const Scene &scene, const robots::RobotModel &robot)
        {
            const CSpaceObstacles &c = scene.cspaceObstacles;
            if (!c.empty() && c.dimension() != robot.dimension())
            {
                throw util::Exception(scene.source.empty() ? "scene" : scene.source,
                                      "cspace_obstacles have " + std::to_string(c.dimension()) +
                                          " joint coordinates; expected " + std::to_string(robot.dimension()) +
                                          " for robot '" + robot.name() + "'");
            }
        }
    }  // namespace collision
}  // namespace ompl_kef
