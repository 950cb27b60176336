/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/util/Exception.h> instead. */

#ifndef OMPL_KEF_COMPAT_EXCEPTION_H
#define OMPL_KEF_COMPAT_EXCEPTION_H

#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    using util::Exception;
}  // namespace ompl_kef

#endif
