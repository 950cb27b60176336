/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/ObstacleMask.h>

namespace ompl_kef
{
    namespace field
    {
        std::vector<std::uint8_t> makeObstacleMask(const Grid &grid, const ForbiddenPredicate &forbidden)
        {
            if (!forbidden)
            {
                throw Exception("obstacle mask", "empty predicate; expected a function bool(q)");
            }
            std::vector<std::uint8_t> mask(grid.size(), 0);
            Eigen::VectorXd q(grid.dimension());
            int m[Grid::MAX_DIMENSION];
            for (std::size_t i = 0; i < grid.size(); ++i)
            {
                grid.multiIndex(i, m);
                for (unsigned int k = 0; k < grid.dimension(); ++k)
                {
                    q[k] = grid.coordinate(k, m[k]);
                }
                mask[i] = forbidden(q) ? 1 : 0;
            }
            return mask;
        }
    }  // namespace field
}  // namespace ompl_kef
