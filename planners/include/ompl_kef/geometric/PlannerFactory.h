/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_GEOMETRIC_PLANNER_FACTORY_H
#define OMPL_KEF_GEOMETRIC_PLANNER_FACTORY_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/KineticEnergyObjective.h>

#include <string>
#include <vector>

namespace ompl_kef
{
    namespace geometric
    {
        /** \brief \p names separated by ", " (the accepted names in error messages and help texts). */
        std::string joinedNames(const std::vector<std::string> &names);

        /** \brief The planners allocatePlanner() knows: RRTstar, InformedRRTstar, BITstar, ABITstar, AITstar, KEF
           (ours), PRMstar, LazyPRMstar, FMTstar (OMPL's asymptotically optimal geometric planners). */
        std::vector<std::string> plannerNames();

        /** \brief A new planner by name (see plannerNames()), on \p si. FMT* gets its heuristics switched on.
            \throws ompl_kef::Exception naming \p name and the accepted names when it is unknown. */
        ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

        /** \brief BIT*'s and ABIT*'s samples per batch under a field heuristic (OMPL's default is 100). */
        constexpr unsigned int FIELD_HEURISTIC_SAMPLES_PER_BATCH = 20;

        /** \brief Readies \p planner for an objective whose heuristic is read from a field (HeuristicMode::FIELD,
            KineticEnergyObjective::setFieldHeuristic()). A field is near-exact, not a proven lower bound (fast
            marching's discretisation error, the neural field's training error), and OMPL 1.5.2's informed trees
            crash on an estimate above the true cost:
            - BIT* and ABIT*: FIELD_HEURISTIC_SAMPLES_PER_BATCH samples per batch (a near-exact heuristic leaves a
              thin informed set; smaller batches refine it sooner) and graph pruning off. They prune a vertex whose
              g^ + h^ reaches the solution cost, even one on that solution, then follow it in
              bestPathFromGoalToStart() and segfault (kef bench planar2_free, shipped neural planar2 model, 0.2 s
              BIT* runs: 4 crashes in 60 with pruning, none in 80 without; OMPL fixed the start/goal case after
              1.5.2, ompl/ompl#1070). Pruning only bounds the graph's memory; the queues still follow the field.
            - AIT*: refused. Its forward search needs an edge heuristic that never exceeds the edge's cost and
              aborts on an assertion otherwise (AITstar.cpp:810; same bench with AIT*: 2 aborts in 8 five-run
              processes, pruning on or off).
            Other planners are left as they are. Call it before the planner's setup().
            \throws ompl_kef::Exception naming the planner for AIT*. */
        void configureForFieldHeuristic(ompl::base::Planner &planner);

        /** \brief Whether the planner named \p name (plannerNames()) accepts a field heuristic: all but AIT*
            (see configureForFieldHeuristic()). */
        bool acceptsFieldHeuristic(const std::string &name);

        /** \brief Whether \p objective reads its heuristic from a field: a KineticEnergyObjective with a field
            heuristic set (then configureForFieldHeuristic() applies). */
        bool hasFieldHeuristic(const ompl::base::OptimizationObjective &objective);

        /** \brief The objectives allocateObjective() knows: "energy" (KineticEnergyObjective) and "length"
            (JointPathLengthObjective, the Euclidean joint-space length). */
        std::vector<std::string> objectiveNames();

        /** \brief A new objective by name on \p si (a RiemannianStateSpace).
            \param[in] name "energy" or "length"
            \param[in] mode the heuristic; for "length", NONE switches its heuristic off and any other mode uses
                the exact segment length |dq|
            \param[in] field the field heuristic, required when \p mode is FIELD and \p name is "energy"
            \throws ompl_kef::Exception on an unknown name, or FIELD without a field. */
        ompl::base::OptimizationObjectivePtr allocateObjective(
            const std::string &name, const ompl::base::SpaceInformationPtr &si,
            base::HeuristicMode mode = base::HeuristicMode::ADMISSIBLE, const base::FieldHeuristicPtr &field = nullptr);
    }  // namespace geometric
}  // namespace ompl_kef

#endif
