/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_EXCEPTION_H
#define OMPL_KEF_UTIL_EXCEPTION_H

#include <ompl/util/Exception.h>

namespace ompl_kef
{
    namespace util
    {
        /** \brief The one exception type of ompl_kef. Thrown by setup code (loading a robot, reading a file,
            building a grid) whose input is wrong; its message names the thing (file and line, field, joint) and
            what was expected. Derived from ompl::Exception so that code catching OMPL's exceptions catches
            ours. */
        class Exception : public ompl::Exception
        {
        public:
            using ompl::Exception::Exception;
        };
    }  // namespace util
}  // namespace ompl_kef

#endif
