/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BENCHMARKS_BENCH_STATISTICS_H
#define OMPL_KEF_BENCHMARKS_BENCH_STATISTICS_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace kef_bench
{
    /** The \p p-quantile of \p v, p in [0, 1], by linear interpolation between order statistics (p = 0.5: the
        median); NaN when \p v is empty. */
    inline double quantile(std::vector<double> v, double p)
    {
        if (v.empty())
        {
            return std::nan("");
        }
        std::sort(v.begin(), v.end());
        const double x = p * static_cast<double>(v.size() - 1);
        const auto i = static_cast<std::size_t>(std::floor(x));
        const std::size_t j = std::min(i + 1, v.size() - 1);
        return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
    }
}  // namespace kef_bench

#endif
