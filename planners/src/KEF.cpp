/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_kef/base/ProblemChecks.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/Geodesic.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/planners/FieldHeuristicPlanners.h>
#include <ompl_kef/planners/GeodesicRepair.h>
#include <ompl_kef/planners/KEF.h>
#include <ompl_kef/util/Exception.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        namespace ob = ompl::base;

        KEF::KEF(const ob::SpaceInformationPtr &si) : ob::Planner(si, "KEF")
        {
            specs_.approximateSolutions = true;
            declareParam<unsigned int>("grid", this, &KEF::setGridNodes, &KEF::getGridNodes, "3:1:2001");
            declareParam<std::string>("fallback", this, &KEF::setFallback, &KEF::getFallback);
            declareParam<bool>("two_way_flow", this, &KEF::setTwoWayFlow, &KEF::getTwoWayFlow, "0,1");
            declareParam<bool>("repair", this, &KEF::setRepair, &KEF::getRepair, "0,1");
            declareParam<double>("repair_time", this, &KEF::setRepairTime, &KEF::getRepairTime, "0.01:0.01:10.0");
        }

        void KEF::setRepairTime(double seconds)
        {
            if (!(seconds > 0.0 && seconds <= 1e6))
            {
                throw util::Exception("KEF repair_time", std::to_string(seconds) + "; expected seconds in (0, 1e6]");
            }
            repairTime_ = seconds;
        }

        void KEF::setPairwiseField(field::PairwiseEnergyFieldConstPtr field)
        {
            if (field && field->dimension() != si_->getStateDimension())
            {
                throw util::Exception("KEF pairwise field", std::to_string(field->dimension()) + " joints; expected " +
                                                                std::to_string(si_->getStateDimension()));
            }
            pairwiseField_ = std::move(field);
        }

        std::string KEF::getFieldKind() const
        {
            return pairwiseField_ ? "pairwise" : "fast-marching";
        }

        KEF::~KEF() = default;

        void KEF::clear()
        {
            Planner::clear();
            if (!userField_)
            {
                field_.reset();
            }
        }

        void KEF::setField(field::GridFieldPtr field)
        {
            field_ = std::move(field);
            userField_ = field_ != nullptr;
        }

        void KEF::setGridNodes(unsigned int nodes)
        {
            gridNodes_ = nodes;
            if (!userField_)
            {
                field_.reset();
            }
        }

        void KEF::setPlannerByName(PlannerByName allocate)
        {
            plannerByName_ = std::move(allocate);
            if (!plannerByName_)
            {
                fallback_.clear();
            }
        }

        void KEF::setFallback(const std::string &planner)
        {
            if (planner == getName())
            {
                throw util::Exception("KEF fallback", "cannot be KEF itself; expected another planner name");
            }
            if (!planner.empty())
            {
                if (!plannerByName_)
                {
                    throw util::Exception(
                        "KEF fallback '" + planner + "'",
                        "needs a planner factory; allocate KEF with catalogue::allocatePlanner(\"KEF\", "
                        "si) or call setPlannerByName() first");
                }
                plannerByName_(planner, si_);  // throws the factory's message for an unknown name
            }
            fallback_ = planner;
        }

        std::vector<field::GeodesicPath> KEF::flowGeodesics(const robots::RobotModel &robot,
                                                            const Eigen::VectorXd &start,
                                                            const Eigen::VectorXd &target) const
        {
            // Gradient flow (Sec. III-B): no grid, any dimension; two-way, both flows are candidates.
            std::vector<field::GeodesicPath> candidates;
            try
            {
                candidates = pairwiseFlowCandidates(*pairwiseField_, robot, start, target, twoWayFlow_);
            }
            catch (const util::Exception &e)
            {
                OMPL_WARN("%s: no gradient flow (%s)", getName().c_str(), e.what());
                return {};
            }
            if (!candidates.front().reached)
            {
                OMPL_WARN("%s: the gradient flow stalled after %u steps", getName().c_str(),
                          candidates.front().acceptedSteps);
            }
            return candidates;
        }

        bool KEF::solveField(const robots::RobotModel &robot, const Eigen::VectorXd &target,
                             const ob::PlannerTerminationCondition &ptc)
        {
            const field::Grid grid = jointGrid(robot, gridNodes_);
            // The solver's checks (dimension 2 or 3, node count, memory) before the mask's validity checks.
            field::checkFastMarching(robot, grid);
            struct Terminated
            {
            };
            std::vector<std::uint8_t> mask;
            try
            {
                // One validity check per node (8 million on a 3-joint robot's default grid): the planner's time
                // limit is checked as the mask fills.
                mask = validityMask(si_, grid,
                                    [&ptc](std::size_t done, std::size_t total)
                                    {
                                        // The last call (done == total) reports a finished mask: keep it.
                                        if (done < total && ptc)
                                        {
                                            throw Terminated();
                                        }
                                    });
            }
            catch (const Terminated &)
            {
                OMPL_WARN("%s: the time limit ended the planning while the obstacle mask of its field was being filled",
                          getName().c_str());
                return false;
            }
            field_ = field::fastMarch(robot, grid, {target}, {}, std::move(mask));
            fieldGoal_ = target;
            return true;
        }

        std::vector<field::GeodesicPath> KEF::geodesics(const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                                        const Eigen::VectorXd &target,
                                                        const ob::PlannerTerminationCondition &ptc)
        {
            if (pairwiseField_)
            {
                return flowGeodesics(robot, start, target);
            }
            std::vector<field::GeodesicPath> candidates(1);
            try
            {
                if (!field_ || (!userField_ && (fieldGoal_ - target).norm() > 0.0))
                {
                    if (!solveField(robot, target, ptc))
                    {
                        return {};
                    }
                }
                field::GeodesicOptions options;
                options.stopRadius = field::gridStopRadius(*field_);
                candidates[0] = field::backtrackGeodesic(*field_, robot, start, options);
            }
            catch (const util::Exception &e)
            {
                OMPL_WARN("%s: no geodesic (%s)", getName().c_str(), e.what());
            }
            return candidates;
        }

        std::optional<ob::PlannerStatus> KEF::solveWithFallback(const ob::PlannerTerminationCondition &ptc)
        {
            OMPL_INFORM("%s: the geodesic is blocked; handing the problem to %s", getName().c_str(), fallback_.c_str());
            ob::PlannerPtr planner = plannerByName_(fallback_, si_);
            if (pdef_->hasOptimizationObjective() && hasFieldHeuristic(*pdef_->getOptimizationObjective()))
            {
                try
                {
                    configureForFieldHeuristic(*planner);
                }
                catch (const util::Exception &e)
                {
                    OMPL_ERROR("%s: fallback not run: %s", getName().c_str(), e.what());
                    return std::nullopt;
                }
            }
            planner->setProblemDefinition(pdef_);
            planner->setup();
            return planner->solve(ptc);
        }

        ob::PlannerStatus KEF::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            base::checkObjectiveMatchesProblem(pdef_);
            const auto *space = dynamic_cast<const base::RiemannianStateSpace *>(si_->getStateSpace().get());
            const auto *goal = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
            if (space == nullptr || goal == nullptr)
            {
                OMPL_ERROR("%s: needs a RiemannianStateSpace and a single goal state", getName().c_str());
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            }
            const unsigned int n = si_->getStateDimension();
            // KEF keeps no tree: every solve() plans from the first valid start again (nextStart() alone would
            // hand each start out once, and a second solve() would find none).
            pis_.restart();
            const ob::State *startState = pis_.nextStart();
            if (startState == nullptr)
            {
                return ob::PlannerStatus::INVALID_START;
            }
            const Eigen::VectorXd start = base::stateVector(startState, n);
            const Eigen::VectorXd target = base::stateVector(goal->getState(), n);
            const robots::RobotModel &robot = space->robot();

            const std::vector<field::GeodesicPath> candidates = geodesics(robot, start, target, ptc);
            if (candidates.empty())
            {
                return ob::PlannerStatus::TIMEOUT;
            }
            // The shortest complete candidate wins, else the first's valid prefix.
            const FollowedGeodesic followed =
                followGeodesics(si_, robot, startState, *goal, candidates, ptc, repair_, repairTime_);
            if (followed.repaired)
            {
                OMPL_INFORM("%s: the geodesic was blocked; its blocked stretches were bridged by RRT-Connect",
                            getName().c_str());
            }
            const std::shared_ptr<ompl::geometric::PathGeometric> &path = followed.path;
            if (followed.exact)
            {
                pdef_->addSolutionPath(path, false, 0.0, getName());
                return ob::PlannerStatus::EXACT_SOLUTION;
            }
            if (!fallback_.empty() && !ptc)
            {
                if (const std::optional<ob::PlannerStatus> status = solveWithFallback(ptc))
                {
                    return *status;
                }
            }
            double distance = 0.0;
            goal->isSatisfied(path->getState(path->getStateCount() - 1), &distance);
            pdef_->addSolutionPath(path, true, distance, getName());
            return ob::PlannerStatus::APPROXIMATE_SOLUTION;
        }
    }  // namespace planners
}  // namespace ompl_kef
