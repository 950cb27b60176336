/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_OBSTACLE_MASK_H
#define OMPL_KEF_FIELD_OBSTACLE_MASK_H

#include <ompl_kef/field/Grid.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_kef
{
    namespace field
    {
        /** \brief A configuration predicate: true where q is forbidden (in collision, or otherwise invalid). The
            collision layer passes the planner's own validity checker here (negated). */
        using ForbiddenPredicate = std::function<bool(const Eigen::Ref<const Eigen::VectorXd> &q)>;

        /** \brief The obstacle mask of FastMarching::setObstacleMask(): 1 at every node where \p forbidden is
            true, 0 elsewhere. Calls the predicate once per node, in index order, from this thread. */
        std::vector<std::uint8_t> makeObstacleMask(const Grid &grid, const ForbiddenPredicate &forbidden);
    }  // namespace field
}  // namespace ompl_kef

#endif
