/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BENCHMARKS_BENCH_ARGUMENTS_H
#define OMPL_KEF_BENCHMARKS_BENCH_ARGUMENTS_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace kef_bench
{
    /** The command-line number \p text of the benchmark argument \p name: a whole decimal number in [lo, hi]
        (an integer when \p integer). Anything else (trailing characters, NaN, out of range, "-1" for a count)
        ends the program with status 2 and a line naming the argument and what was expected. */
    inline double numberArgument(const char *text, const char *name, double lo, double hi, bool integer = false)
    {
        char *end = nullptr;
        const double v = std::strtod(text, &end);
        if (end == text || *end != '\0' || !std::isfinite(v) || !(v >= lo && v <= hi) ||
            (integer && std::floor(v) != v))
        {
            std::fprintf(stderr, "%s '%s': expected %s in [%g, %g]\n", name, text, integer ? "an integer" : "a number",
                         lo, hi);
            std::exit(2);
        }
        return v;
    }
}  // namespace kef_bench

#endif
