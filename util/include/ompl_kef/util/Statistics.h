/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_STATISTICS_H
#define OMPL_KEF_UTIL_STATISTICS_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ompl_kef
{
    namespace util
    {
        /** \brief The q-quantile of \p values, q in [0, 1] (linear interpolation between order statistics: q = 0.5
            is the median); NaN when there are none. */
        inline double quantile(std::vector<double> values, double q)
        {
            if (values.empty())
            {
                return std::nan("");
            }
            std::sort(values.begin(), values.end());
            const double pos = q * static_cast<double>(values.size() - 1);
            const auto i = static_cast<std::size_t>(std::floor(pos));
            const std::size_t j = std::min(i + 1, values.size() - 1);
            return values[i] + (pos - static_cast<double>(i)) * (values[j] - values[i]);
        }
    }  // namespace util
}  // namespace ompl_kef

#endif
