/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/util/DataFiles.h> instead. */

#ifndef OMPL_KEF_COMPAT_ROBOTS_DATAFILES_H
#define OMPL_KEF_COMPAT_ROBOTS_DATAFILES_H

#include <ompl_kef/util/DataFiles.h>

namespace ompl_kef
{
    namespace robots
    {
        using ompl_kef::util::dataSearchPath;
        using ompl_kef::util::findDataFile;
        using ompl_kef::util::readTextFile;
        using ompl_kef::util::refuseDirectory;
    }  // namespace robots
}  // namespace ompl_kef

#endif
