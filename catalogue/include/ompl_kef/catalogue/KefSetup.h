/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_KEF_SETUP_H
#define OMPL_KEF_CATALOGUE_KEF_SETUP_H

#include <ompl/geometric/SimpleSetup.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/planners/InLoopRefinement.h>
#include <ompl_kef/planners/NeuralGuide.h>
#include <ompl_kef/robots/MetricLength.h>

#include <memory>
#include <string>

namespace ompl_kef
{
    namespace catalogue
    {
        OMPL_CLASS_FORWARD(KefSetup);

        /** \brief og::SimpleSetup for minimal-kinetic-energy planning: it owns a RiemannianStateSpace of the
            robot and wires objective (by name, see objectiveNames()), heuristic (none, admissible, field) and
            planner (by name, see plannerNames()) at setup(). The stock-OMPL objectives ("stock-energy",
            "stock-length", isStockObjective()) keep OMPL's own heuristics and informed samplers: the heuristic mode
            does not apply to them (heuristicMode() is NONE, FIELD is refused), and neither the neural guide nor the
            suites' in-loop refinement (which follow the field heuristic) is put on them. Obstacles come through
           SimpleSetup's setStateValidityChecker(), so any checker works (FCL scenes, a user's own).

            \code
            KefSetup ks(catalogue::loadRobot("planar2"));
            ks.setStartAndGoal(start, goal);
            ks.setObjectiveName("energy");
            ks.setHeuristic(base::HeuristicMode::ADMISSIBLE);
            ks.setPlannerName("BITstar");
            ks.solve(1.0);
            double len = ks.solutionMetricLength();
            \endcode */
        class KefSetup : public ompl::geometric::SimpleSetup
        {
        public:
            /** \brief BIT*'s and ABIT*'s samples per batch under the field heuristic (OMPL's default is 100). */
            static constexpr unsigned int FIELD_SAMPLES_PER_BATCH = planners::FIELD_HEURISTIC_SAMPLES_PER_BATCH;

            /** \brief A setup for \p robot; distances and energy costs use \p quadrature.
                \throws ompl_kef::util::Exception on a null robot. */
            explicit KefSetup(robots::RobotModelConstPtr robot, const robots::QuadratureOptions &quadrature =
                                                                    base::RiemannianStateSpace::defaultQuadrature());

            /** \brief Sets start and goal configurations.
                \throws ompl_kef::util::Exception naming "start" or "goal" on a wrong dimension, a non-finite entry or
                a joint outside its bounds. Validity (collisions) is checked by checkStartAndGoalValid(). */
            void setStartAndGoal(const Eigen::VectorXd &start, const Eigen::VectorXd &goal);

            /** \brief \throws ompl_kef::util::Exception naming "start" or "goal" when the validity checker rejects it.
             */
            void checkStartAndGoalValid() const;

            /** \brief One of objectiveNames() (default "energy"). A stock objective (isStockObjective()) with the
                heuristic mode FIELD is refused by setup(), so set the heuristic after the objective.
                \throws ompl_kef::util::Exception on another name. */
            void setObjectiveName(const std::string &name);

            /** \brief The heuristic mode (default ADMISSIBLE); FIELD needs \p field. NONE and ADMISSIBLE are kept but
                do not apply while the objective is a stock one (isStockObjective()).
                \throws ompl_kef::util::Exception for FIELD without \p field, or while the objective is a stock one. */
            void setHeuristic(base::HeuristicMode mode, base::FieldHeuristicPtr field = nullptr);

            /** \brief Whether setup() guides a pairwise (neural) field heuristic (default on): where the heuristic
                mode is FIELD, the field is pairwise, the objective reads it and there is one start and one goal
                state, setup() sets the field's guide and seed states with planners::setNeuralGuide() and
                \p options, once per field, start and goal (a guide or seed states the user set on the field before are
               kept); off, a guide setup() set is cleared at the next setup(). */
            void setNeuralGuide(bool on, const planners::NeuralGuideOptions &options = {});

            /** \brief Whether setup() guides a pairwise field heuristic (setNeuralGuide()). */
            bool usesNeuralGuide() const { return neuralGuide_; }

            /** \brief The options of the neural guide (setNeuralGuide()). */
            const planners::NeuralGuideOptions &neuralGuideOptions() const { return guideOptions_; }

            /** \brief Whether the benchmark suites' runs (catalogue::runBenchmarkSuite()) with a field heuristic refine
                each new best solution inside the run (planners::InLoopRefinement with \p options; default off).
                KefSetup's own solve() does not. */
            void setInLoopRefinement(bool on, const planners::InLoopRefinementOptions &options = {})
            {
                inLoopRefinement_ = on;
                inLoopOptions_ = options;
            }

            /** \brief Whether suite runs refine inside the run (setInLoopRefinement()). */
            bool usesInLoopRefinement() const { return inLoopRefinement_; }

            /** \brief The options of the in-loop refinement (setInLoopRefinement()). */
            const planners::InLoopRefinementOptions &inLoopRefinementOptions() const { return inLoopOptions_; }

            /** \brief What the last guide setup() set reported (NeuralGuideResult::set false when none). */
            const planners::NeuralGuideResult &neuralGuideResult() const { return guideResult_; }

            /** \brief The planner by name (default BITstar). \throws ompl_kef::util::Exception on an unknown name. */
            void setPlannerName(const std::string &name);

            /** \brief Builds objective and planner from the names, then SimpleSetup::setup(). Where the objective
                reads a field heuristic (energy with HeuristicMode::FIELD) the planner it allocates gets
                configureForFieldHeuristic(): smaller batches and no graph pruning for BIT* and ABIT*, AIT* refused.
                A planner given by setPlanner() is used as it is, and so is one made by an allocator given to
                setPlannerAllocator() (until setPlannerName() is called again), and an objective given to
                setOptimizationObjective() after the last setObjectiveName() or setHeuristic() (then the names do
                not apply; a later setObjectiveName() or setHeuristic() takes over again). After a change of
                objective, heuristic or planner name the next setup() (and so solve()) rebuilds the planner it
                allocated, or clears a planner given by setPlanner() so that it is set up again for the new
                objective (planners such as BIT* read the objective only in their own setup()).
                \throws ompl_kef::util::Exception for AIT* under the field heuristic (see configureForFieldHeuristic()),
                when a planner allocator returns no planner, or for an objective made on another SpaceInformation than
                getSpaceInformation() (base::checkObjectiveMatchesProblem()). */
            void setup() override;

            /** \brief The Riemannian state space. */
            const base::RiemannianStateSpacePtr &riemannianSpace() const { return space_; }

            /** \brief The robot. */
            const robots::RobotModelConstPtr &robot() const { return robot_; }

            /** \brief The solution path as joint configurations (empty without a solution). */
            robots::JointPath solutionJointPath() const;

            /** \brief The metric length of a joint path at the foundation's default (tight) quadrature. */
            double metricLength(const robots::JointPath &path) const;

            /** \brief The metric length of the solution path (+infinity without a solution). */
            double solutionMetricLength() const;

            /** \brief The objective name. */
            const std::string &objectiveName() const { return objectiveName_; }

            /** \brief The planner name. */
            const std::string &plannerName() const { return plannerName_; }

            /** \brief The heuristic mode in effect: NONE for a stock objective (isStockObjective(): OMPL's own
                heuristics), else the one set. */
            base::HeuristicMode heuristicMode() const
            {
                return isStockObjective(objectiveName_) ? base::HeuristicMode::NONE : mode_;
            }

        private:
            /** \brief Sets, keeps or clears the neural guide (setNeuralGuide()) for the current problem. */
            void updateNeuralGuide();

            robots::RobotModelConstPtr robot_;
            base::RiemannianStateSpacePtr space_;
            std::string objectiveName_{"energy"};
            std::string plannerName_{"BITstar"};
            base::HeuristicMode mode_{base::HeuristicMode::ADMISSIBLE};
            base::FieldHeuristicPtr field_;
            std::weak_ptr<ompl::base::Planner> allocatedPlanner_;      // the planner setup() made, if still in use
            ompl::base::OptimizationObjectivePtr allocatedObjective_;  // the objective setup() made from the names
            ompl::base::OptimizationObjectivePtr objectiveAtSetup_;    // the objective of the last setup()
            ompl::base::OptimizationObjectivePtr objectiveAtNames_;    // the objective at the last name change
            bool neuralGuide_{true};
            bool inLoopRefinement_{false};
            planners::InLoopRefinementOptions inLoopOptions_;
            planners::NeuralGuideOptions guideOptions_;
            planners::NeuralGuideResult guideResult_;
            std::weak_ptr<base::FieldHeuristic> guided_;  // the field whose guide setup() set
            Eigen::VectorXd guideStart_, guideGoal_;      // ... for this start and goal
            bool guideStale_{false};                      // the options changed since
        };
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
