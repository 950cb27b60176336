/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_INFORMED_TREES_H
#define OMPL_KEF_PLANNERS_INFORMED_TREES_H

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <string>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief The progress properties of OMPL 1.5.2's BIT* and ABIT* that read the planner's graph without a
            lock: "current free states INTEGER" and "current graph vertices INTEGER". ompl::tools::Benchmark reads
            progress properties from its own thread while solve() runs, and these two dereference the graph that
            solve() builds and clears, which can crash the process. Later OMPL releases removed them (ompl/ompl#779,
            #784). */
        std::vector<std::string> unsafeBitStarProgressProperties();

        /** \brief OMPL's BIT* (ABIT* when \p advanced) on \p si without unsafeBitStarProgressProperties(); the
            planner is otherwise OMPL's own, with OMPL's defaults and name. */
        ompl::base::PlannerPtr allocateBitStar(const ompl::base::SpaceInformationPtr &si, bool advanced = false);
    }  // namespace planners
}  // namespace ompl_kef

#endif
