/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_ALLOWED_COLLISION_MATRIX_H
#define OMPL_KEF_COLLISION_ALLOWED_COLLISION_MATRIX_H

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

            /** \brief Writes the disabled pairs as YAML: `disabled_collisions: [[link_a, link_b, reason], ...]`. */
            void save(const std::string &filename) const;

            /** \brief Reads the disabled pairs that save() wrote (adjacent pairs stay disabled whatever the file
                says). \throws ompl_kef::Exception naming the file, the entry and what was expected: unknown
                link names, unknown reasons, malformed YAML. */
            void load(const std::string &filename);

            /** \brief The text of a reason in files ("adjacent", "never", "always", "user", "checked"). */
            static std::string reasonName(Reason reason);

        private:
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
