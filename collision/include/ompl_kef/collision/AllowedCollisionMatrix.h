/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_ALLOWED_COLLISION_MATRIX_H
#define OMPL_KEF_COLLISION_ALLOWED_COLLISION_MATRIX_H

#include <iosfwd>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace collision
    {
        /** \brief Which pairs of a robot's links are not checked for self-collision, and why. */
        class AllowedCollisionMatrix
        {
        public:
            /** \brief Why a pair is not checked. */
            enum class Reason
            {
                CHECKED,   ///< the pair is checked
                ADJACENT,  ///< the links share a joint
                NEVER,     ///< never in collision over the sampled configurations
                ALWAYS,    ///< always in collision over the sampled configurations
                USER       ///< disabled by the user
            };

            /** \brief Every pair checked except adjacent links (a link and its parent, by
                RobotModel::linkParents()). */
            explicit AllowedCollisionMatrix(const robots::RobotModel &model);

            /** \brief Number of links. */
            std::size_t size() const { return names_.size(); }

            /** \brief Whether links \p a and \p b are checked against each other. */
            bool isChecked(int a, int b) const { return a != b && reason(a, b) == Reason::CHECKED; }

            /** \brief Why the pair (a, b) is or is not checked. */
            Reason reason(int a, int b) const { return reasons_[index(a, b)]; }

            /** \brief Disables (or, with Reason::CHECKED, enables) the pair (a, b). */
            void set(int a, int b, Reason reason) { reasons_[index(a, b)] = reasons_[index(b, a)] = reason; }

            /** \brief Writes the matrix as an SRDF (MoveIt's format): one `<disable_collisions link1= link2=
                reason=/>` per disabled pair, with the reasons "Adjacent", "Never", "Always" and "User", under
                `<robot name=ROBOT>`.
                \throws ompl_kef::util::Exception naming the file when it cannot be written. */
            void saveSrdf(const std::string &filename, const std::string &robotName) const;

            /** \brief Writes the SRDF of saveSrdf() to \p out. */
            void writeSrdf(std::ostream &out, const std::string &robotName) const;

            /** \brief Applies an SRDF file (see parseSrdf()). \throws ompl_kef::util::Exception as parseSrdf(), or when
                the file cannot be read, is not a regular file, or is larger than 256 MiB. */
            void loadSrdf(const std::string &filename, bool skipUnknownLinks = false);

            /** \brief Applies the collision entries of SRDF text, in MoveIt's order: first every
                `<disable_default_collisions link=L/>` (L against every other link; MoveIt also lets L touch the
                scene, which this matrix of link pairs does not cover), then every `<enable_collisions link1=
                link2=/>`, then every `<disable_collisions link1= link2= reason=/>` (so a pair both enabled and
                disabled is disabled, whatever the order of its entries). Reasons
                "Adjacent", "Never" and "Always" (any case) keep their meaning, any other or none reads as USER.
                Other SRDF elements (groups, end effectors, ...) are ignored. Adjacent pairs stay disabled unless an
                `<enable_collisions>` names them. With \p skipUnknownLinks, entries naming links this robot lacks
                are ignored (the matrix of the arm with its hand, read for the arm alone).
                \throws ompl_kef::util::Exception "SOURCE:LINE", naming the element and attribute and what was expected:
                malformed XML, a root other than `<robot>` or a second root, a missing attribute, a link the robot
                does not have, a pair of one link; the matrix is then left as it was. */
            void parseSrdf(const std::string &text, const std::string &source, bool skipUnknownLinks = false);

            /** \brief The text of a reason in SRDF files ("Adjacent", "Never", "Always", "User", "Checked"). */
            static std::string reasonName(Reason reason);

            /** \brief The link names, in RobotModel::linkNames() order. */
            const std::vector<std::string> &linkNames() const { return names_; }

            /** \brief The number of pairs of distinct links that are not checked. */
            std::size_t disabledPairCount() const;

        private:
            int linkIndex(const std::string &name) const;
            void applySrdf(const std::string &text, const std::string &source, bool skipUnknownLinks);

            std::size_t index(int a, int b) const
            {
                return static_cast<std::size_t>(a) * names_.size() + static_cast<std::size_t>(b);
            }

            std::vector<std::string> names_;
            std::vector<Reason> reasons_;
        };
    }  // namespace collision
}  // namespace ompl_kef

#endif
