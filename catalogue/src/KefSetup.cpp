/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/goals/GoalState.h>
#include <ompl_kef/base/ProblemChecks.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            base::RiemannianStateSpacePtr makeSpace(const robots::RobotModelConstPtr &robot,
                                                    const robots::QuadratureOptions &q)
            {
                if (!robot)
                {
                    throw util::Exception("KefSetup", "null robot model; expected a robot");
                }
                return std::make_shared<base::RiemannianStateSpace>(robot, q);
            }

            void checkConfiguration(const robots::RobotModel &robot, const Eigen::VectorXd &q, const std::string &what)
            {
                if (q.size() != static_cast<Eigen::Index>(robot.dimension()))
                {
                    throw util::Exception(what, "has " + std::to_string(q.size()) + " entries; expected " +
                                                    std::to_string(robot.dimension()) + " (robot '" + robot.name() +
                                                    "')");
                }
                for (unsigned int i = 0; i < robot.dimension(); ++i)
                {
                    if (!std::isfinite(q[i]))
                    {
                        throw util::Exception(what, "joint '" + robot.jointNames()[i] + "' is not finite");
                    }
                    if (!robot.isContinuous(i) && (q[i] < robot.lowerBounds()[i] || q[i] > robot.upperBounds()[i]))
                    {
                        std::ostringstream msg;
                        msg << "joint '" << robot.jointNames()[i] << "' = " << q[i] << " is outside its bounds ["
                            << robot.lowerBounds()[i] << ", " << robot.upperBounds()[i] << "]";
                        throw util::Exception(what, msg.str());
                    }
                }
            }

            /** Throws when \p mode is FIELD and \p objective a stock objective (isStockObjective()). */
            void refuseFieldOnStockObjective(const std::string &objective, base::HeuristicMode mode)
            {
                if (mode == base::HeuristicMode::FIELD && isStockObjective(objective))
                {
                    throw util::Exception("KefSetup", "objective '" + objective +
                                                          "' keeps stock OMPL's own heuristics, so heuristic 'field' "
                                                          "does not apply; expected heuristic none");
                }
            }
        }  // namespace

        KefSetup::KefSetup(robots::RobotModelConstPtr robot, const robots::QuadratureOptions &quadrature)
            : ompl::geometric::SimpleSetup(makeSpace(robot, quadrature)), robot_(std::move(robot))
        {
            space_ = std::static_pointer_cast<base::RiemannianStateSpace>(getStateSpace());
        }

        void KefSetup::setStartAndGoal(const Eigen::VectorXd &start, const Eigen::VectorXd &goal)
        {
            checkConfiguration(*robot_, start, "start");
            checkConfiguration(*robot_, goal, "goal");
            ompl::base::ScopedState<> s(space_), g(space_);
            for (unsigned int i = 0; i < robot_->dimension(); ++i)
            {
                s[i] = start[i];
                g[i] = goal[i];
            }
            space_->enforceBounds(s.get());
            space_->enforceBounds(g.get());
            SimpleSetup::setStartAndGoalStates(s, g);
        }

        void KefSetup::checkStartAndGoalValid() const
        {
            const auto &pd = getProblemDefinition();
            for (unsigned int i = 0; i < pd->getStartStateCount(); ++i)
            {
                if (!si_->isValid(pd->getStartState(i)))
                {
                    throw util::Exception("start", "is in collision (rejected by the state validity checker)");
                }
            }
            const auto *gs = dynamic_cast<const ompl::base::GoalState *>(pd->getGoal().get());
            if (gs != nullptr && !si_->isValid(gs->getState()))
            {
                throw util::Exception("goal", "is in collision (rejected by the state validity checker)");
            }
        }

        void KefSetup::setObjectiveName(const std::string &name)
        {
            const auto names = objectiveNames();
            if (std::find(names.begin(), names.end(), name) == names.end())
            {
                allocateObjective(name, si_);  // throws the factory's message
            }
            objectiveName_ = name;
            objectiveAtNames_ = getOptimizationObjective();
            configured_ = false;
        }

        void KefSetup::setHeuristic(base::HeuristicMode mode, base::FieldHeuristicPtr field)
        {
            if (mode == base::HeuristicMode::FIELD && !field)
            {
                throw util::Exception("KefSetup", "heuristic 'field' needs a field heuristic");
            }
            refuseFieldOnStockObjective(objectiveName_, mode);
            mode_ = mode;
            field_ = std::move(field);
            objectiveAtNames_ = getOptimizationObjective();
            configured_ = false;
        }

        void KefSetup::setNeuralGuide(bool on, const planners::NeuralGuideOptions &options)
        {
            neuralGuide_ = on;
            guideOptions_ = options;
            guideStale_ = true;  // set again (or cleared) at the next setup()
        }

        void KefSetup::updateNeuralGuide()
        {
            const base::FieldHeuristicPtr guided = guided_.lock();
            const ompl::base::ProblemDefinitionPtr &pdef = getProblemDefinition();
            const auto *goal = dynamic_cast<const ompl::base::GoalState *>(pdef->getGoal().get());
            const bool applies = neuralGuide_ && heuristicMode() == base::HeuristicMode::FIELD && field_ &&
                                 field_->isPairwise() && planners::hasFieldHeuristic(*getOptimizationObjective()) &&
                                 goal != nullptr && pdef->getStartStateCount() == 1u;
            if (!applies)
            {
                if (guided && !neuralGuide_)
                {
                    guided->setGuide({guideStart_, guideGoal_}, 0.0, 0.0);  // fraction 0: no guide
                    guided->setSeedStates({});
                    guided_.reset();
                }
                return;
            }
            if ((field_->hasGuide() || !field_->seedStates().empty()) && guided != field_)
            {
                return;  // the user's own guide
            }
            const unsigned int n = robot_->dimension();
            const Eigen::VectorXd start = base::stateVector(pdef->getStartState(0), n);
            const Eigen::VectorXd target = base::stateVector(goal->getState(), n);
            if (guided == field_ && !guideStale_ && start == guideStart_ && target == guideGoal_)
            {
                return;
            }
            guideResult_ = planners::setNeuralGuide(*field_, si_, *robot_, start, target, guideOptions_);
            guided_ = field_;
            guideStart_ = start;
            guideGoal_ = target;
            guideStale_ = false;
        }

        void KefSetup::setPlannerName(const std::string &name)
        {
            const auto names = plannerNames();
            if (std::find(names.begin(), names.end(), name) == names.end())
            {
                allocatePlanner(name, si_);  // throws the factory's message
            }
            plannerName_ = name;
            planner_.reset();
            pa_ = ompl::base::PlannerAllocator();  // the name takes over from an allocator, as from a planner
            configured_ = false;
        }

        void KefSetup::setup()
        {
            // An objective given by SimpleSetup::setOptimizationObjective() after the last setObjectiveName() or
            // An objective set with setOptimizationObjective() is the user's and is kept; a new one makes the
            // planner set up again, as a new named objective does.
            const ompl::base::OptimizationObjectivePtr current = getOptimizationObjective();
            const bool usersObjective = current && current != allocatedObjective_ && current != objectiveAtNames_;
            if (usersObjective && current != objectiveAtSetup_)
            {
                configured_ = false;
            }
            if (!configured_)
            {
                if (!usersObjective)
                {
                    allocatedObjective_ = allocateObjective(objectiveName_, si_, mode_, field_);
                    setOptimizationObjective(allocatedObjective_);
                    objectiveAtNames_.reset();  // so that the user's objective set again later counts as theirs
                }
                if (planner_ && planner_ == allocatedPlanner_.lock())
                {
                    planner_.reset();  // made for the previous objective and heuristic: made again below
                }
                else if (planner_ && planner_->isSetup())
                {
                    // A user's planner: cleared and set up again, here, for the new objective (the clear() of
                    // some planners, PRM* and FMT* among them, leaves them marked set up, so SimpleSetup::setup()
                    // would not call their setup(), where they read the objective; OMPL then warns "Planner setup
                    // called multiple times").
                    planner_->clear();
                    planner_->setProblemDefinition(getProblemDefinition());
                    planner_->setup();
                }
                if (!planner_)
                {
                    ompl::base::PlannerPtr planner;
                    if (pa_)
                    {
                        planner = pa_(si_);  // SimpleSetup::setPlannerAllocator()'s, used as it is
                    }
                    else
                    {
                        planner = allocatePlanner(plannerName_, si_);
                        // Only where the objective reads the field (the length objective ignores it: BIT* kept
                        // its pruning then, and AIT* is fine).
                        if (mode_ == base::HeuristicMode::FIELD &&
                            planners::hasFieldHeuristic(*getOptimizationObjective()))
                        {
                            // Batch size measured on planar2 (bench_planar2_planners --heuristics field --times
                            // 0.1): median gap to the geodesic 1.2% with BIT*'s default 100 samples per batch, 0.6%
                            // with 20.
                            planners::configureForFieldHeuristic(*planner);  // throws for AIT*
                        }
                    }
                    if (!planner)
                    {
                        // SimpleSetup would fall back to a default planner of its own choice; said instead.
                        throw util::Exception("KefSetup", "the planner allocator returned no planner");
                    }
                    allocatedPlanner_ = planner;
                    setPlanner(planner);
                }
            }
            base::checkObjectiveMatchesProblem(getProblemDefinition());
            objectiveAtSetup_ = getOptimizationObjective();
            updateNeuralGuide();
            SimpleSetup::setup();
        }

        robots::JointPath KefSetup::solutionJointPath() const
        {
            return haveSolutionPath() ? base::jointPath(getSolutionPath(), robot_->dimension()) : robots::JointPath();
        }

        double KefSetup::metricLength(const robots::JointPath &path) const
        {
            auto data = robot_->createData();
            return robots::pathMetricLength(*robot_, *data, path);
        }

        double KefSetup::solutionMetricLength() const
        {
            if (!haveSolutionPath())
            {
                return std::numeric_limits<double>::infinity();
            }
            return metricLength(solutionJointPath());
        }
    }  // namespace catalogue
}  // namespace ompl_kef
