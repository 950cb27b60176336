/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/planners/FieldHeuristicPlanners.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace planners
    {
        void configureForFieldHeuristic(ompl::base::Planner &planner)
        {
            if (auto *bit = dynamic_cast<ompl::geometric::BITstar *>(&planner))  // ABIT* is a BIT*
            {
                bit->setSamplesPerBatch(FIELD_HEURISTIC_SAMPLES_PER_BATCH);
                bit->setPruning(false);
            }
            else if (dynamic_cast<ompl::geometric::AITstar *>(&planner) != nullptr)
            {
                throw util::Exception("planner '" + planner.getName() + "' (AIT*) with the field heuristic",
                                      "is not supported: AIT* needs an edge heuristic that never exceeds the edge's "
                                      "cost (OMPL 1.5.2 aborts otherwise) and a field's estimate is near-exact, not a "
                                      "bound; use heuristic 'admissible' with AIT*, or BIT*, ABIT* or InformedRRT* "
                                      "with the field");
            }
        }

        bool hasFieldHeuristic(const ompl::base::OptimizationObjective &objective)
        {
            const auto *energy = dynamic_cast<const base::KineticEnergyObjective *>(&objective);
            return energy != nullptr && static_cast<bool>(energy->fieldHeuristic());
        }
    }  // namespace planners
}  // namespace ompl_kef
