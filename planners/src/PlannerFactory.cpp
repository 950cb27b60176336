/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl_kef/Exception.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/geometric/KEF.h>
#include <ompl_kef/geometric/PlannerFactory.h>

namespace ompl_kef
{
    namespace geometric
    {
        std::string joinedNames(const std::vector<std::string> &names)
        {
            std::string s;
            for (const std::string &n : names)
            {
                s += (s.empty() ? "" : ", ") + n;
            }
            return s;
        }

        std::vector<std::string> plannerNames()
        {
            return {"RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "AITstar",
                    "PRMstar", "LazyPRMstar",     "FMTstar", "KEF"};
        }

        ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
        {
            namespace og = ompl::geometric;
            if (name == "RRTstar")
            {
                return std::make_shared<og::RRTstar>(si);
            }
            if (name == "InformedRRTstar")
            {
                return std::make_shared<og::InformedRRTstar>(si);
            }
            if (name == "BITstar")
            {
                return std::make_shared<og::BITstar>(si);
            }
            if (name == "ABITstar")
            {
                return std::make_shared<og::ABITstar>(si);
            }
            if (name == "AITstar")
            {
                return std::make_shared<og::AITstar>(si);
            }
            if (name == "PRMstar")
            {
                return std::make_shared<og::PRMstar>(si);
            }
            if (name == "LazyPRMstar")
            {
                return std::make_shared<og::LazyPRMstar>(si);
            }
            if (name == "FMTstar")
            {
                auto fmt = std::make_shared<og::FMT>(si);
                fmt->setHeuristics(true);
                return fmt;
            }
            if (name == "KEF")
            {
                return std::make_shared<KEF>(si);
            }
            throw Exception("planner '" + name + "'", "unknown; expected one of: " + joinedNames(plannerNames()));
        }

        void configureForFieldHeuristic(ompl::base::Planner &planner)
        {
            if (auto *bit = dynamic_cast<ompl::geometric::BITstar *>(&planner))  // ABIT* is a BIT*
            {
                bit->setSamplesPerBatch(FIELD_HEURISTIC_SAMPLES_PER_BATCH);
                bit->setPruning(false);
            }
            else if (dynamic_cast<ompl::geometric::AITstar *>(&planner) != nullptr)
            {
                throw Exception("planner '" + planner.getName() + "' (AIT*) with the field heuristic",
                                "is not supported: AIT* needs an edge heuristic that never exceeds the edge's cost "
                                "(OMPL 1.5.2 aborts otherwise) and a field's estimate is near-exact, not a bound; "
                                "use heuristic 'admissible' with AIT*, or BIT*, ABIT* or InformedRRT* with the field");
            }
        }

        bool acceptsFieldHeuristic(const std::string &name)
        {
            return name != "AITstar";
        }

        bool hasFieldHeuristic(const ompl::base::OptimizationObjective &objective)
        {
            const auto *energy = dynamic_cast<const base::KineticEnergyObjective *>(&objective);
            return energy != nullptr && static_cast<bool>(energy->fieldHeuristic());
        }

        std::vector<std::string> objectiveNames()
        {
            return {"energy", "length"};
        }

        ompl::base::OptimizationObjectivePtr allocateObjective(const std::string &name,
                                                               const ompl::base::SpaceInformationPtr &si,
                                                               base::HeuristicMode mode,
                                                               const base::FieldHeuristicPtr &field)
        {
            if (name == "energy")
            {
                if (mode == base::HeuristicMode::FIELD)
                {
                    if (!field)
                    {
                        throw Exception("objective 'energy'", "heuristic 'field' needs a field heuristic");
                    }
                    auto o = std::make_shared<base::KineticEnergyObjective>(si, base::HeuristicMode::ADMISSIBLE);
                    o->setFieldHeuristic(field);
                    return o;
                }
                return std::make_shared<base::KineticEnergyObjective>(si, mode);
            }
            if (name == "length")
            {
                return std::make_shared<base::JointPathLengthObjective>(si, mode != base::HeuristicMode::NONE);
            }
            throw Exception("objective '" + name + "'", "unknown; expected one of: " + joinedNames(objectiveNames()));
        }
    }  // namespace geometric
}  // namespace ompl_kef
