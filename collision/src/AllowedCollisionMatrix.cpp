/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/robots/RobotModel.h>

#include <yaml-cpp/yaml.h>

#include <fstream>

namespace ompl_kef
{
    namespace collision
    {
        AllowedCollisionMatrix::AllowedCollisionMatrix(const robots::RobotModel &model)
          : names_(model.linkNames()), reasons_(names_.size() * names_.size(), Reason::CHECKED)
        {
            for (std::size_t i = 0; i < names_.size(); ++i)
            {
                const int parent = model.linkParents()[i];
                if (parent >= 0)
                {
                    set(static_cast<int>(i), parent, Reason::ADJACENT);
                }
            }
        }

        std::string AllowedCollisionMatrix::reasonName(Reason reason)
        {
            switch (reason)
            {
                case Reason::ADJACENT:
                    return "adjacent";
                case Reason::NEVER:
                    return "never";
                case Reason::ALWAYS:
                    return "always";
                case Reason::USER:
                    return "user";
                case Reason::CHECKED:
                    break;
            }
            return "checked";
        }

        void AllowedCollisionMatrix::save(const std::string &filename) const
        {
            std::ofstream out(filename);
            if (!out)
            {
                throw Exception(filename, "cannot write the allowed-collision matrix");
            }
            out << "# Link pairs that are not checked for self-collision, and why (ompl_kef).\n"
                << "disabled_collisions:\n";
            for (std::size_t a = 0; a < names_.size(); ++a)
            {
                for (std::size_t b = a + 1; b < names_.size(); ++b)
                {
                    const Reason r = reason(static_cast<int>(a), static_cast<int>(b));
                    if (r != Reason::CHECKED)
                    {
                        out << "  - [" << names_[a] << ", " << names_[b] << ", " << reasonName(r) << "]\n";
                    }
                }
            }
        }

        void AllowedCollisionMatrix::load(const std::string &filename, bool skipUnknownLinks)
        {
            YAML::Node root;
            try
            {
                root = YAML::LoadFile(filename);
            }
            catch (const YAML::BadFile &)
            {
                throw Exception(filename, "cannot read the allowed-collision matrix file");
            }
            catch (const YAML::Exception &e)
            {
                throw Exception(filename + ":" + std::to_string(e.mark.line + 1), "invalid YAML (" + e.msg + ")");
            }
            // IsMap() before any operator[]: on a scalar, yaml-cpp (0.7, const or not) throws YAML::BadSubscript,
            // and the non-const one turns a null or sequence node into a map.
            const YAML::Node &document = root;
            if (!document.IsMap())
            {
                throw Exception(filename, "expected a mapping with a list 'disabled_collisions'");
            }
            const YAML::Node list = document["disabled_collisions"];
            if (!list || !list.IsSequence())
            {
                throw Exception(filename, "expected a mapping with a list 'disabled_collisions'");
            }
            auto linkIndex = [&](const YAML::Node &n, const std::string &where) {
                for (std::size_t i = 0; i < names_.size(); ++i)
                {
                    if (n.IsScalar() && names_[i] == n.Scalar())
                    {
                        return static_cast<int>(i);
                    }
                }
                if (skipUnknownLinks && n.IsScalar())
                {
                    return -1;
                }
                throw Exception(filename + ":" + std::to_string(n.Mark().line + 1),
                                where + ": unknown link '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
            };
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const YAML::Node e = list[i];
                const std::string where = "disabled_collisions[" + std::to_string(i) + "]";
                if (!e.IsSequence() || e.size() != 3)
                {
                    throw Exception(filename + ":" + std::to_string(e.Mark().line + 1),
                                    where + ": expected [link_a, link_b, reason]");
                }
                const int a = linkIndex(e[0], where), b = linkIndex(e[1], where);
                if (a < 0 || b < 0)
                {
                    continue;
                }
                const std::string name = e[2].IsScalar() ? e[2].Scalar() : "";
                Reason r;
                if (name == "adjacent")
                {
                    r = Reason::ADJACENT;
                }
                else if (name == "never")
                {
                    r = Reason::NEVER;
                }
                else if (name == "always")
                {
                    r = Reason::ALWAYS;
                }
                else if (name == "user")
                {
                    r = Reason::USER;
                }
                else
                {
                    throw Exception(filename + ":" + std::to_string(e.Mark().line + 1),
                                    where + ": unknown reason '" + name +
                                        "'; expected adjacent, never, always or user");
                }
                if (reason(a, b) != Reason::ADJACENT)
                {
                    set(a, b, r);
                }
            }
        }
    }  // namespace collision
}  // namespace ompl_kef
