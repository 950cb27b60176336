/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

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
                    return "Adjacent";
                case Reason::NEVER:
                    return "Never";
                case Reason::ALWAYS:
                    return "Always";
                case Reason::USER:
                    return "User";
                case Reason::CHECKED:
                    break;
            }
            return "Checked";
        }

        std::size_t AllowedCollisionMatrix::disabledPairCount() const
        {
            std::size_t n = 0;
            for (std::size_t a = 0; a < names_.size(); ++a)
            {
                for (std::size_t b = a + 1; b < names_.size(); ++b)
                {
                    n += isChecked(static_cast<int>(a), static_cast<int>(b)) ? 0 : 1;
                }
            }
            return n;
        }

        int AllowedCollisionMatrix::linkIndex(const std::string &name) const
        {
            const auto it = std::find(names_.begin(), names_.end(), name);
            return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
        }

        void AllowedCollisionMatrix::saveSrdf(const std::string &filename, const std::string &robotName) const
        {
            std::ofstream out(filename);
            writeSrdf(out, robotName);
            if (!out.flush())
            {
                throw util::Exception(filename, std::string("cannot be written (") + std::strerror(errno) +
                                                    "); expected a writable SRDF file");
            }
        }

        namespace
        {
            /** \brief \p text as an XML attribute value (the five special characters escaped). */
            std::string xmlAttribute(const std::string &text)
            {
                std::string out;
                for (const char c : text)
                {
                    switch (c)
                    {
                        case '&':
                            out += "&amp;";
                            break;
                        case '<':
                            out += "&lt;";
                            break;
                        case '>':
                            out += "&gt;";
                            break;
                        case '"':
                            out += "&quot;";
                            break;
                        case '\'':
                            out += "&apos;";
                            break;
                        case '\n':
                            out += "&#10;";
                            break;
                        case '\r':
                            out += "&#13;";
                            break;
                        case '\t':
                            out += "&#9;";
                            break;
                        default:
                            out += c;
                    }
                }
                return out;
            }
        }  // namespace

        void AllowedCollisionMatrix::writeSrdf(std::ostream &out, const std::string &robotName) const
        {
            out << "<?xml version=\"1.0\"?>\n"
                << "<!-- Link pairs that are not checked for self-collision, and why (MoveIt's SRDF format). -->\n"
                << "<robot name=\"" << xmlAttribute(robotName) << "\">\n";
            for (std::size_t a = 0; a < names_.size(); ++a)
            {
                for (std::size_t b = a + 1; b < names_.size(); ++b)
                {
                    const Reason r = reason(static_cast<int>(a), static_cast<int>(b));
                    if (r != Reason::CHECKED)
                    {
                        out << "  <disable_collisions link1=\"" << xmlAttribute(names_[a]) << "\" link2=\""
                            << xmlAttribute(names_[b]) << "\" reason=\"" << reasonName(r) << "\"/>\n";
                    }
                }
            }
            out << "</robot>\n";
        }

        void AllowedCollisionMatrix::loadSrdf(const std::string &filename, bool skipUnknownLinks)
        {
            constexpr std::size_t MAX_SRDF_BYTES = 256u << 20;
            parseSrdf(util::readTextFile(filename, "SRDF file", MAX_SRDF_BYTES), filename, skipUnknownLinks);
        }

        namespace
        {
            std::string lowercase(std::string s)
            {
                std::transform(s.begin(), s.end(), s.begin(),
                               [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
                return s;
            }

            std::string at(const std::string &source, const tinyxml2::XMLElement &e)
            {
                return source + ":" + std::to_string(e.GetLineNum());
            }

            /** \brief The value of attribute \p name of \p e. \throws ompl_kef::util::Exception when it is missing or
                empty. */
            std::string attribute(const tinyxml2::XMLElement &e, const char *name, const std::string &source)
            {
                const char *v = e.Attribute(name);
                if (v == nullptr || *v == '\0')
                {
                    throw util::Exception(at(source, e), std::string("<") + e.Name() + ">: missing attribute '" + name +
                                                             "'; expected a link name");
                }
                return v;
            }

            /** \brief The <robot> root element of the SRDF \p text parsed into \p doc. \throws
                ompl_kef::util::Exception for malformed XML, another root element or a second root. */
            const tinyxml2::XMLElement &srdfRoot(tinyxml2::XMLDocument &doc, const std::string &text,
                                                 const std::string &source)
            {
                if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
                {
                    throw util::Exception(
                        doc.ErrorLineNum() > 0 ? source + ":" + std::to_string(doc.ErrorLineNum()) : source,
                        std::string("malformed XML (") + doc.ErrorName() + "); expected an SRDF document");
                }
                const tinyxml2::XMLElement *root = doc.RootElement();
                if (root == nullptr || std::strcmp(root->Name(), "robot") != 0)
                {
                    throw util::Exception(root ? at(source, *root) : source,
                                          std::string("root element <") + (root ? root->Name() : "") +
                                              ">; expected <robot> (an SRDF document)");
                }
                if (const tinyxml2::XMLElement *second = root->NextSiblingElement())
                {
                    throw util::Exception(at(source, *second), std::string("a second root element <") + second->Name() +
                                                                   ">; expected one <robot>");
                }
                return *root;
            }

            /** \brief The reason of a <disable_collisions reason> (case-insensitive; USER for one MoveIt does not
                define). */
            AllowedCollisionMatrix::Reason disableReason(const char *text)
            {
                using Reason = AllowedCollisionMatrix::Reason;
                const std::string r = lowercase(text ? text : "");
                return r == "adjacent" ? Reason::ADJACENT
                       : r == "never"  ? Reason::NEVER
                       : r == "always" ? Reason::ALWAYS
                                       : Reason::USER;
            }

            /** \brief <disable_default_collisions link>: every checked pair of that link becomes USER.
                \p linkOf(element, attribute) is the link an attribute names (-1: skipped). */
            template <typename LinkOf>
            void applyDefaultDisables(AllowedCollisionMatrix &m, const tinyxml2::XMLElement &root, LinkOf &linkOf)
            {
                using Reason = AllowedCollisionMatrix::Reason;
                for (const auto *e = root.FirstChildElement("disable_default_collisions"); e;
                     e = e->NextSiblingElement("disable_default_collisions"))
                {
                    const int a = linkOf(*e, "link");
                    for (std::size_t b = 0; a >= 0 && b < m.linkNames().size(); ++b)
                    {
                        if (static_cast<int>(b) != a && m.reason(a, static_cast<int>(b)) == Reason::CHECKED)
                        {
                            m.set(a, static_cast<int>(b), Reason::USER);
                        }
                    }
                }
            }

            /** \brief The <enable_collisions> pairs, then the <disable_collisions> ones (an adjacent pair stays
                adjacent). \p linkOf as for applyDefaultDisables(). */
            template <typename LinkOf>
            void applyPairs(AllowedCollisionMatrix &m, const tinyxml2::XMLElement &root, const std::string &source,
                            LinkOf &linkOf)
            {
                using Reason = AllowedCollisionMatrix::Reason;
                for (const char *element : {"enable_collisions", "disable_collisions"})
                {
                    const bool disable = std::strcmp(element, "disable_collisions") == 0;
                    for (const auto *e = root.FirstChildElement(element); e; e = e->NextSiblingElement(element))
                    {
                        const int a = linkOf(*e, "link1"), b = linkOf(*e, "link2");
                        if (a < 0 || b < 0)
                        {
                            continue;
                        }
                        if (a == b)
                        {
                            throw util::Exception(at(source, *e), std::string("<") + element +
                                                                      ">: link1 and link2 are both '" +
                                                                      m.linkNames()[static_cast<std::size_t>(a)] +
                                                                      "'; expected two different links");
                        }
                        if (!disable)
                        {
                            m.set(a, b, Reason::CHECKED);
                            continue;
                        }
                        const Reason r = disableReason(e->Attribute("reason"));
                        if (m.reason(a, b) != Reason::ADJACENT)
                        {
                            m.set(a, b, r);
                        }
                    }
                }
            }
        }  // namespace

        void AllowedCollisionMatrix::parseSrdf(const std::string &text, const std::string &source,
                                               bool skipUnknownLinks)
        {
            const std::vector<Reason> before = reasons_;
            try
            {
                applySrdf(text, source, skipUnknownLinks);
            }
            catch (...)
            {
                reasons_ = before;  // a bad file changes nothing
                throw;
            }
        }

        void AllowedCollisionMatrix::applySrdf(const std::string &text, const std::string &source,
                                               bool skipUnknownLinks)
        {
            tinyxml2::XMLDocument doc;
            const tinyxml2::XMLElement &root = srdfRoot(doc, text, source);
            // A link by name: -1 for a name this robot lacks when those are skipped.
            auto link = [&](const tinyxml2::XMLElement &e, const char *name)
            {
                const std::string value = attribute(e, name, source);
                const int i = linkIndex(value);
                if (i < 0 && !skipUnknownLinks)
                {
                    throw util::Exception(at(source, e), std::string("<") + e.Name() + " " + name + "='" + value +
                                                             "'>: the robot has no link '" + value +
                                                             "'; expected one of its " + std::to_string(names_.size()) +
                                                             " links");
                }
                return i;
            };
            // MoveIt's order: links without default collisions, then the enabled pairs, then the disabled ones
            // (a pair both enabled and disabled is disabled, wherever its entries stand).
            applyDefaultDisables(*this, root, link);
            applyPairs(*this, root, source, link);
        }
    }  // namespace collision
}  // namespace ompl_kef
