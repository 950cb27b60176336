/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_FIELD_HEURISTIC_PLANNERS_H
#define OMPL_KEF_PLANNERS_FIELD_HEURISTIC_PLANNERS_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief BIT*'s and ABIT*'s samples per batch under a field heuristic (OMPL's default is 100). */
        constexpr unsigned int FIELD_HEURISTIC_SAMPLES_PER_BATCH = 20;

        /** \brief Readies \p planner for an objective whose heuristic is read from a field (HeuristicMode::FIELD,
            KineticEnergyObjective::setFieldHeuristic()). A field is near-exact, not a proven lower bound, and
            OMPL 1.5.2's informed trees fail on an estimate above the true cost (docs/design.md, "OMPL plugin"):
            - BIT* and ABIT*: FIELD_HEURISTIC_SAMPLES_PER_BATCH samples per batch (a near-exact heuristic leaves a
              thin informed set; smaller batches refine it sooner) and graph pruning off (pruning can remove a
              vertex of the current solution). Pruning only bounds the graph's memory; the queues still follow
              the field.
            - AIT*: refused (its forward search needs an edge heuristic that never exceeds the edge's cost).
            Other planners are left as they are. Call it before the planner's setup().
            \throws ompl_kef::util::Exception naming the planner for AIT*. */
        void configureForFieldHeuristic(ompl::base::Planner &planner);

        /** \brief Whether \p objective reads its heuristic from a field: a KineticEnergyObjective with a field
            heuristic set (then configureForFieldHeuristic() applies). */
        bool hasFieldHeuristic(const ompl::base::OptimizationObjective &objective);
    }  // namespace planners
}  // namespace ompl_kef

#endif
