/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_PLANNER_FACTORY_H
#define OMPL_KEF_CATALOGUE_PLANNER_FACTORY_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/JointStateMap.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/planners/FieldHeuristicPlanners.h>

#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief \p names separated by ", " (the accepted names in error messages and help texts). */
        std::string joinedNames(const std::vector<std::string> &names);

        /** \brief The planners allocatePlanner() knows: RRTstar, InformedRRTstar, BITstar, ABITstar, AITstar, KEF
           (ours), PRMstar, LazyPRMstar, FMTstar (OMPL's asymptotically optimal geometric planners). */
        std::vector<std::string> plannerNames();

        /** \brief A new planner by name (see plannerNames()), on \p si. FMT* gets its heuristics switched on.
            \throws ompl_kef::util::Exception naming \p name and the accepted names when it is unknown. */
        ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

        /** \brief Whether the planner named \p name (plannerNames()) accepts a field heuristic: all but AIT*
            (see planners::configureForFieldHeuristic()). */
        bool acceptsFieldHeuristic(const std::string &name);

        /** \brief The objectives allocateObjective() knows: "energy" (KineticEnergyObjective), "length"
            (JointPathLengthObjective, the Euclidean joint-space length), and the stock-OMPL baselines
            "stock-energy" (base::StockKineticEnergyObjective) and "stock-length" (base::StockPathLengthObjective,
            OMPL's PathLengthOptimizationObjective on the joints). */
        std::vector<std::string> objectiveNames();

        /** \brief Whether \p name is one of the stock-OMPL objectives ("stock-energy", "stock-length"): they keep
            OMPL's own heuristics and informed samplers, so no heuristic mode applies to them (logged "none"). */
        bool isStockObjective(const std::string &name);

        /** \brief A new objective by name on \p si, whose state space is a RiemannianStateSpace (the objective
            takes the robot from it).
            \param[in] name one of objectiveNames()
            \param[in] mode the heuristic; for "length", NONE switches its heuristic off and any other mode uses
                the exact segment length |dq|; for the stock objectives (isStockObjective()) NONE and ADMISSIBLE
                are accepted and ignored (OMPL's own heuristics), FIELD is refused
            \param[in] field the field heuristic, required when \p mode is FIELD and \p name is "energy"
            \throws ompl_kef::util::Exception on an unknown name, FIELD without a field or on a stock objective, or a
                state space that is not a RiemannianStateSpace (then the overload below, with the robot, applies). */
        ompl::base::OptimizationObjectivePtr allocateObjective(
            const std::string &name, const ompl::base::SpaceInformationPtr &si,
            base::HeuristicMode mode = base::HeuristicMode::ADMISSIBLE, const base::FieldHeuristicPtr &field = nullptr);

        /** \brief A new objective by name on any state space of \p si: that of \p robot, whose joints \p map reads
            from the states (null: base::defaultJointStateMap(), for a RealVectorStateSpace or RiemannianStateSpace
            of the robot's joints). On a RiemannianStateSpace of \p robot without a map, the same objective as the
            overload above. Parameters as above; the stock objectives read a RealVectorStateSpace of the joints and
            take no map.
            \throws ompl_kef::util::Exception as above, on a map given for a stock objective, or from the objectives'
            constructors (a null robot, a space that needs a map, a map of another dimension). */
        ompl::base::OptimizationObjectivePtr allocateObjective(
            const std::string &name, const ompl::base::SpaceInformationPtr &si, const robots::RobotModelConstPtr &robot,
            const base::JointStateMapPtr &map = nullptr, base::HeuristicMode mode = base::HeuristicMode::ADMISSIBLE,
            const base::FieldHeuristicPtr &field = nullptr);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
