/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/StockKineticEnergyObjective.h>
#include <ompl_kef/base/StockPathLengthObjective.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/planners/InformedTrees.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>

namespace ompl_kef
{
    namespace catalogue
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
            if (name == "BITstar" || name == "ABITstar")
            {
                // Without the progress properties that race with solve() under ompl::tools::Benchmark.
                return planners::allocateBitStar(si, name == "ABITstar");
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
                auto kef = std::make_shared<planners::KEF>(si);
                kef->setPlannerByName(allocatePlanner);  // for its fallback parameter
                return kef;
            }
            throw util::Exception("planner '" + name + "'", "unknown; expected one of: " + joinedNames(plannerNames()));
        }

        bool acceptsFieldHeuristic(const std::string &name)
        {
            return name != "AITstar";
        }

        std::vector<std::string> objectiveNames()
        {
            return {"energy", "length", "stock-energy", "stock-length"};
        }

        bool isStockObjective(const std::string &name)
        {
            return name == "stock-energy" || name == "stock-length";
        }

        namespace
        {
            void requireObjectiveName(const std::string &name)
            {
                const std::vector<std::string> names = objectiveNames();
                if (std::find(names.begin(), names.end(), name) == names.end())
                {
                    throw util::Exception("objective '" + name + "'",
                                          "unknown; expected one of: " + joinedNames(objectiveNames()));
                }
            }

            /** The stock objective \p name (isStockObjective()): OMPL's heuristics, so \p mode FIELD and a map are
                refused, NONE and ADMISSIBLE ignored. */
            ompl::base::OptimizationObjectivePtr allocateStockObjective(const std::string &name,
                                                                        const ompl::base::SpaceInformationPtr &si,
                                                                        const robots::RobotModelConstPtr &robot,
                                                                        const base::JointStateMapPtr &map,
                                                                        base::HeuristicMode mode)
            {
                if (mode == base::HeuristicMode::FIELD)
                {
                    throw util::Exception("objective '" + name + "'",
                                          "keeps stock OMPL's own heuristics, so heuristic 'field' does not apply; "
                                          "expected heuristic none");
                }
                if (map)
                {
                    throw util::Exception("objective '" + name + "'",
                                          "reads a RealVectorStateSpace of the joints, so a joint state map does "
                                          "not apply; expected none");
                }
                if (name == "stock-length")
                {
                    if (robot && si->getStateDimension() != robot->dimension())
                    {
                        throw util::Exception("objective 'stock-length'",
                                              "the state space has " + std::to_string(si->getStateDimension()) +
                                                  " dimensions; expected the robot's " +
                                                  std::to_string(robot->dimension()) + " joints");
                    }
                    return std::make_shared<base::StockPathLengthObjective>(si);
                }
                return std::make_shared<base::StockKineticEnergyObjective>(si, robot);
            }
        }  // namespace

        ompl::base::OptimizationObjectivePtr allocateObjective(const std::string &name,
                                                               const ompl::base::SpaceInformationPtr &si,
                                                               base::HeuristicMode mode,
                                                               const base::FieldHeuristicPtr &field)
        {
            requireObjectiveName(name);
            return allocateObjective(name, si, base::riemannianSpaceRobot(si, "objective '" + name + "'"), nullptr,
                                     mode, field);
        }

        ompl::base::OptimizationObjectivePtr allocateObjective(
            const std::string &name, const ompl::base::SpaceInformationPtr &si, const robots::RobotModelConstPtr &robot,
            const base::JointStateMapPtr &map, base::HeuristicMode mode, const base::FieldHeuristicPtr &field)
        {
            requireObjectiveName(name);
            if (isStockObjective(name))
            {
                return allocateStockObjective(name, si, robot, map, mode);
            }
            if (name == "length")
            {
                return std::make_shared<base::JointPathLengthObjective>(si, robot, map,
                                                                        mode != base::HeuristicMode::NONE);
            }
            if (mode == base::HeuristicMode::FIELD)
            {
                if (!field)
                {
                    throw util::Exception("objective 'energy'", "heuristic 'field' needs a field heuristic");
                }
                auto o =
                    std::make_shared<base::KineticEnergyObjective>(si, robot, map, base::HeuristicMode::ADMISSIBLE);
                o->setFieldHeuristic(field);
                return o;
            }
            return std::make_shared<base::KineticEnergyObjective>(si, robot, map, mode);
        }
    }  // namespace catalogue
}  // namespace ompl_kef
