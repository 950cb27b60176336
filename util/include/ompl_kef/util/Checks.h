/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_CHECKS_H
#define OMPL_KEF_UTIL_CHECKS_H

#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <string>

namespace ompl_kef
{
    namespace util
    {
        /** \brief Checks an option that must be a finite number above 0 (at least 0 with \p allowZero).
            \throws Exception "what: VALUE; expected <expected>" otherwise (NaN and infinities included). */
        inline void requirePositiveFinite(double value, const std::string &what, const std::string &expected,
                                          bool allowZero = false)
        {
            const bool ok = std::isfinite(value) && (allowZero ? value >= 0.0 : value > 0.0);
            if (!ok)
            {
                throw Exception(what, std::to_string(value) + "; expected " + expected);
            }
        }
    }  // namespace util
}  // namespace ompl_kef

#endif
