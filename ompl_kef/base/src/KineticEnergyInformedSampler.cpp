/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/GeometricEquations.h>
#include <ompl_kef/base/KineticEnergyInformedSampler.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            const KineticEnergyObjective *kineticObjective(const ompl::base::ProblemDefinitionPtr &pdef)
            {
                const auto *o = dynamic_cast<const KineticEnergyObjective *>(pdef->getOptimizationObjective().get());
                if (o == nullptr)
                {
                    throw util::Exception("KineticEnergyInformedSampler",
                                          "the problem's optimization objective is not a KineticEnergyObjective");
                }
                return o;
            }
        }  // namespace

        KineticEnergyInformedSampler::KineticEnergyInformedSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                   unsigned int maxNumberCalls)
            : ompl::base::InformedSampler(probDefn, maxNumberCalls), objective_(kineticObjective(probDefn))
        {
            const RiemannianStateSpace &space = objective_->space();
            n_ = space.getDimension();
            centre_ = Eigen::VectorXd::Zero(n_);
            axis_ = Eigen::VectorXd::Zero(n_);
            y_ = Eigen::VectorXd::Zero(n_);
            baseSampler_ = space.allocDefaultStateSampler();
            boxMeasure_ = space.getMeasure();
            unitBallMeasure_ = ompl::unitNBallMeasure(n_);
            bool continuous = false;
            for (unsigned int i = 0; i < n_; ++i)
            {
                continuous = continuous || space.robot().isContinuous(i);
            }
            const auto *goal = dynamic_cast<const ompl::base::GoalState *>(probDefn->getGoal().get());
            direct_ = !continuous && objective_->heuristicMode() != HeuristicMode::NONE && goal != nullptr &&
                      probDefn->getStartStateCount() == 1u;
            if (direct_)
            {
                const double *s = probDefn->getStartState(0)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                const double *g = goal->getState()->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                for (unsigned int i = 0; i < n_; ++i)
                {
                    centre_[i] = 0.5 * (s[i] + g[i]);
                    axis_[i] = g[i] - s[i];
                }
                focalDistance_ = axis_.norm();
                if (focalDistance_ > 0.0)
                {
                    axis_ /= focalDistance_;
                }
                else
                {
                    axis_[0] = 1.0;
                }
            }
        }

        void KineticEnergyInformedSampler::drawInHyperspheroid(ompl::base::State *statePtr, double diameter)
        {
            // y uniform in the unit n-ball: a Gaussian direction and radius u^(1/n).
            double norm2 = 0.0;
            do
            {
                for (unsigned int i = 0; i < n_; ++i)
                {
                    y_[i] = rng_.gaussian01();
                }
                norm2 = y_.squaredNorm();
            } while (norm2 == 0.0);
            y_ *= std::pow(rng_.uniform01(), 1.0 / n_) / std::sqrt(norm2);
            // x = centre + R diag(a, b, ..., b) y with R's first column the focal axis; y's distribution is
            // rotation invariant, so x = centre + b y + (a - b)(axis . y) axis.
            const double a = 0.5 * diameter;
            const double b = 0.5 * std::sqrt(std::max(0.0, diameter * diameter - focalDistance_ * focalDistance_));
            const double along = axis_.dot(y_);
            double *x = statePtr->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            for (unsigned int i = 0; i < n_; ++i)
            {
                x[i] = centre_[i] + b * y_[i] + (a - b) * along * axis_[i];
            }
        }

        bool KineticEnergyInformedSampler::sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &maxCost)
        {
            const RiemannianStateSpace &space = objective_->space();
            const bool finite = objective_->isFinite(maxCost);
            const double diameter = finite ? maxCost.value() / objective_->sqrtLambdaMin() : 0.0;
            const bool useBox = !direct_ || !finite || getInformedMeasure(maxCost) >= boxMeasure_;
            if (!useBox && diameter <= focalDistance_)
            {
                return false;  // no state can lie on a path cheaper than maxCost
            }
            const FieldHeuristic *guide = objective_->fieldHeuristic() && objective_->fieldHeuristic()->hasGuide() &&
                                                  objective_->heuristicMode() == HeuristicMode::FIELD
                                              ? objective_->fieldHeuristic().get()
                                              : nullptr;
            for (unsigned int iter = 0; iter < numIters_; ++iter)
            {
                if (guide != nullptr && rng_.uniform01() < guide->guideFraction())
                {
                    // A candidate from the guide's tube (FieldHeuristic::setGuide()), under the same rejection.
                    double *x = statePtr->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    guide->guidePoint(rng_.uniform01(), x);
                    for (unsigned int i = 0; i < n_; ++i)
                    {
                        x[i] += guide->guideRadius() * rng_.gaussian01();
                    }
                    if (space.satisfiesBounds(statePtr) &&
                        (!finite || objective_->isCostBetterThan(heuristicSolnCost(statePtr), maxCost)))
                    {
                        return true;
                    }
                    continue;
                }
                if (useBox)
                {
                    baseSampler_->sampleUniform(statePtr);
                }
                else
                {
                    drawInHyperspheroid(statePtr, diameter);
                    if (!space.satisfiesBounds(statePtr))
                    {
                        continue;
                    }
                }
                if (!finite || objective_->isCostBetterThan(heuristicSolnCost(statePtr), maxCost))
                {
                    return true;
                }
            }
            return false;
        }

        bool KineticEnergyInformedSampler::sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &minCost,
                                                         const ompl::base::Cost &maxCost)
        {
            for (unsigned int iter = 0; iter < numIters_; ++iter)
            {
                if (!sampleUniform(statePtr, maxCost))
                {
                    return false;
                }
                if (!objective_->isCostBetterThan(heuristicSolnCost(statePtr), minCost))
                {
                    return true;
                }
            }
            return false;
        }

        double KineticEnergyInformedSampler::getInformedMeasure(const ompl::base::Cost &currentCost) const
        {
            if (!direct_ || !objective_->isFinite(currentCost))
            {
                return boxMeasure_;
            }
            const double d = currentCost.value() / objective_->sqrtLambdaMin();
            if (d <= focalDistance_)
            {
                return 0.0;
            }
            const double a = 0.5 * d;
            const double b = 0.5 * std::sqrt(d * d - focalDistance_ * focalDistance_);
            return std::min(boxMeasure_, unitBallMeasure_ * a * std::pow(b, n_ - 1.0));
        }
    }  // namespace base
}  // namespace ompl_kef
