/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/robots/PathCsv.h> instead. */

#ifndef OMPL_KEF_COMPAT_IO_PATHCSV_H
#define OMPL_KEF_COMPAT_IO_PATHCSV_H

#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/robots/MetricLength.h>  // as in 0.1

namespace ompl_kef
{
    namespace io
    {
        using ompl_kef::robots::checkPathForRobot;
        using ompl_kef::robots::formatDouble;
        using ompl_kef::robots::parsePathCsv;
        using ompl_kef::robots::PathFile;
        using ompl_kef::robots::readPathCsv;
        using ompl_kef::robots::writePathCsv;
    }  // namespace io
}  // namespace ompl_kef

#endif
