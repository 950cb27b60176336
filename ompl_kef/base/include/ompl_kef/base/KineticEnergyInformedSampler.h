/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_KINETIC_ENERGY_INFORMED_SAMPLER_H
#define OMPL_KEF_BASE_KINETIC_ENERGY_INFORMED_SAMPLER_H

#include <ompl/base/StateSampler.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstddef>
#include <memory>

namespace ompl_kef
{
    namespace base
    {
        class FieldHeuristic;
    }  // namespace base
    namespace robots
    {
        class RobotData;
    }  // namespace robots
    namespace base
    {
        class JointPathLengthObjective;
        class JointSpaceView;
        class KineticEnergyObjective;

        /** \brief Informed sampling for the kinetic-energy objective.

            A path of metric cost c through x has c >= sqrt(lambda_min) (|x - s| + |x - g|), so the states that can
            improve a solution of cost c lie in the prolate hyperspheroid with foci s and g and transverse
            diameter c / sqrt(lambda_min) (in joint coordinates). The sampler draws uniformly from it directly
            (or from the joint box when the box is the smaller set), rejects states outside the joint bounds,
            then rejects states whose heuristic solution cost g^(x) + h^(x) (heuristicSolnCost(), i.e. the
            objective's motionCostHeuristic from the start plus its cost-to-go) is not below c: with a field
            heuristic this cuts the hyperspheroid down to the field's far tighter informed set.
            OMPL's default for a custom objective, RejectionInfSampler, samples the whole space.

            Why BIT* stalls with OMPL's defaults (issue 4, item 5). BIT* (and ABIT*, derived from it) draws each
            batch in the cost shell [minCost_, solutionCost): ImplicitGraph::addNewSamples() sets sampledCost_ =
            minCost_, and updateSamples() calls sampleUniform(state, sampledCost_, requiredCost), where minCost_ is
            BIT*'s estimate of the best possible solution, the cost-to-go of the start computed from
            motionCostHeuristic(start, goal). The sampler measures a state by InformedSampler::heuristicSolnCost()
            = motionCostHeuristic(start, x) + costToGo(x, goal), and OptimizationObjective::costToGo() is 0
            unless setCostToGoHeuristic() was called. With motionCostHeuristic = sqrt(lambda_min)|dq| and no
            cost-to-go, every state with sqrt(lambda_min)|x - s| < sqrt(lambda_min)|g - s| counts as cheaper than
            the best possible solution and RejectionInfSampler::sampleUniform(min, max) rejects it: BIT* never
            samples the Euclidean ball of radius |g - s| around the start, which holds the straight line and the
            geodesic, so its paths must detour outside the ball (metric length ~15 on planar2 against
            g = 12.88). With a zero motionCostHeuristic, minCost_ = 0 and nothing is rejected, hence the
            convergence. The fix, without patching OMPL: the kinetic-energy objective always sets its cost-to-go
            to motionCostHeuristic(x, goal), which makes heuristicSolnCost(x) >= minCost_ for every x (the
            heuristic is consistent: it obeys the triangle inequality), and this sampler applies the [min, max)
            shell with that same consistent estimate. tests/planners/test_bitstar_regression.cpp holds the case.

            Any state space: the hyperspheroid lies in the joints the objective's JointStateMap reads; where the
            joints are not the whole state, each draw first samples the whole state with the space's sampler, then
            writes the joints (a map that cannot write states makes the sampler reject over the whole space).

            Objectives served: KineticEnergyObjective (above) and JointPathLengthObjective, whose cost is |dq| itself:
            the same hyperspheroid with sqrt(lambda_min) = 1, exact for that objective (as OMPL's
            PathLengthDirectInfSampler on a RealVectorStateSpace), and no field guide.

            Field guide and seeds (energy objective with HeuristicMode::FIELD, a map that can write states): a share
            FieldHeuristic::guideFraction() of the candidates is drawn from the guide's tube (in joint units, or in
            the metric at the guide point: FieldHeuristic::GuideTube), under the same rejection as the others; and
            the heuristic's seed states (FieldHeuristic::setSeedStates()) are returned first, once each, those
            valid, inside the bounds and with a heuristic solution cost below the call's maximum (the lower end
            of a cost shell does not apply to them). */
        class KineticEnergyInformedSampler : public ompl::base::InformedSampler
        {
        public:
            /** \brief The most draws one call makes under a pairwise (neural) field heuristic, whatever
                maxNumberCalls: each draw costs a network evaluation, and once the field's guide has led the planner
                to a near-optimal cost the shell [minCost, maxCost) of BIT* is a thin set that rejection rarely hits
                (franka_free, seeds without a tube: one call ran for minutes under BIT*'s maxNumberCalls of
                UINT_MAX). BIT* ignores the result of a call, so a failed call costs it one useless sample. */
            static constexpr unsigned int PAIRWISE_FIELD_DRAW_LIMIT = 1000;

            /** \brief The most calls of the maximum-cost draw that the shell draw [minCost, maxCost) makes under a
                pairwise field heuristic (so at most PAIRWISE_FIELD_SHELL_LIMIT * PAIRWISE_FIELD_DRAW_LIMIT draws). */
            static constexpr unsigned int PAIRWISE_FIELD_SHELL_LIMIT = 10;

            /** \brief A sampler for \p probDefn, whose objective must be a KineticEnergyObjective or a
                JointPathLengthObjective made on the problem's SpaceInformation; at most \p maxNumberCalls draws per
                call. \throws ompl_kef::util::Exception when the objective is of another kind, or from
                checkObjectiveMatchesProblem(). */
            KineticEnergyInformedSampler(const ompl::base::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls);
            ~KineticEnergyInformedSampler() override;

            /** \brief A state with heuristic solution cost below \p maxCost; false when none was found in the
                allowed number of draws. Allocation-free. */
            bool sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &maxCost) override;

            /** \brief A state with heuristic solution cost in [minCost, maxCost); false when none was found. */
            bool sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &minCost,
                               const ompl::base::Cost &maxCost) override;

            /** \brief True when the direct hyperspheroid is used (one start, one goal state, no continuous joint
                wrapped, a heuristic (for the energy objective a mode other than NONE), a map that can write states);
                otherwise the sampler rejects over the whole space. */
            bool hasInformedMeasure() const override { return direct_; }

            /** \brief The measure of the states whose joints lie in the hyperspheroid of cost \p currentCost, at
                most the space's. */
            double getInformedMeasure(const ompl::base::Cost &currentCost) const override;

        private:
            /** \brief The hyperspheroid's foci (centre_, axis_, focalDistance_) from the start and goal states. */
            void setFoci(const ompl::base::State *start, const ompl::base::State *goal);

            /** \brief One draw from the hyperspheroid of transverse diameter \p diameter into statePtr. */
            void drawInHyperspheroid(ompl::base::State *statePtr, double diameter);

            /** \brief One draw from \p guide's tube into statePtr. */
            void drawNearGuide(ompl::base::State *statePtr, const FieldHeuristic &guide);

            /** \brief The next of the field heuristic's seed states that is valid, inside the bounds and of heuristic
                solution cost below \p maxCost, into statePtr; false when none is left. */
            bool takeSeed(ompl::base::State *statePtr, const ompl::base::Cost &maxCost);

            /** \brief Writes q_ into the joints of statePtr (the rest of the state drawn first when the joints are
                not all of it). */
            void writeJoints(ompl::base::State *statePtr);

            /** \brief numIters_, at most \p pairwiseLimit under a pairwise field heuristic. */
            unsigned int drawLimit(unsigned int pairwiseLimit) const;

            /** \brief The field heuristic's guide when the sampler follows one, else null. */
            const FieldHeuristic *guide() const;

            /** \brief c >= scale() (|x - s| + |x - g|) for a path of cost c through x: sqrt(lambda_min) for the
                energy objective, 1 for the length objective. */
            double scale() const;

            const KineticEnergyObjective *energy_;
            const JointPathLengthObjective *length_;
            const JointSpaceView *joints_;
            ompl::RNG rng_;
            ompl::base::StateSamplerPtr baseSampler_;
            bool direct_{false};
            bool wholeState_{false};
            unsigned int n_;
            Eigen::VectorXd centre_;
            Eigen::VectorXd axis_;
            Eigen::VectorXd y_;
            Eigen::VectorXd q_;
            double focalDistance_{0.0};
            double boxMeasure_{0.0};
            double otherMeasure_{1.0};  // the measure of the rest of the state per unit joint-box measure
            double unitBallMeasure_{0.0};
            std::unique_ptr<robots::RobotData> data_;  // M(q) at guide points (GuideTube::METRIC)
            Eigen::LLT<Eigen::MatrixXd> llt_;
            std::size_t nextSeed_{0};
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
