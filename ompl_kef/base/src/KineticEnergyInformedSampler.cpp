/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/GeometricEquations.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/KineticEnergyInformedSampler.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/ProblemChecks.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            const ompl::base::ProblemDefinitionPtr &checkedProblem(const ompl::base::ProblemDefinitionPtr &pdef)
            {
                checkObjectiveMatchesProblem(pdef);
                return pdef;
            }

            const JointSpaceView &servedJoints(const KineticEnergyObjective *energy,
                                               const JointPathLengthObjective *length)
            {
                if (energy == nullptr && length == nullptr)
                {
                    throw util::Exception("KineticEnergyInformedSampler",
                                          "the problem's optimization objective is neither a KineticEnergyObjective "
                                          "nor a JointPathLengthObjective; expected one of them (other objectives "
                                          "have OMPL's samplers)");
                }
                return energy != nullptr ? energy->joints() : length->joints();
            }

            /** The product of the joint box's widths. */
            double jointBoxMeasure(const JointSpaceView &joints)
            {
                const JointBounds box = joints.map()->jointBounds(*joints.robot());
                return (box.upper - box.lower).prod();
            }
        }  // namespace

        KineticEnergyInformedSampler::KineticEnergyInformedSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                   unsigned int maxNumberCalls)
            : ompl::base::InformedSampler(checkedProblem(probDefn), maxNumberCalls),
              energy_(dynamic_cast<const KineticEnergyObjective *>(opt_.get())),
              length_(dynamic_cast<const JointPathLengthObjective *>(opt_.get())),
              joints_(&servedJoints(energy_, length_))
        {
            n_ = joints_->robot()->dimension();
            centre_ = Eigen::VectorXd::Zero(n_);
            axis_ = Eigen::VectorXd::Zero(n_);
            y_ = Eigen::VectorXd::Zero(n_);
            q_ = Eigen::VectorXd::Zero(n_);
            baseSampler_ = space_->allocStateSampler();
            data_ = joints_->robot()->createData();
            llt_ = Eigen::LLT<Eigen::MatrixXd>(static_cast<Eigen::Index>(n_));
            boxMeasure_ = space_->getMeasure();
            unitBallMeasure_ = ompl::unitNBallMeasure(n_);
            const JointStateMap &map = *joints_->map();
            wholeState_ = map.jointsAreWholeState();
            if (!wholeState_)
            {
                otherMeasure_ = boxMeasure_ / jointBoxMeasure(*joints_);
            }
            const bool heuristic =
                energy_ != nullptr ? energy_->heuristicMode() != HeuristicMode::NONE : length_->usesHeuristic();
            const auto *goal = dynamic_cast<const ompl::base::GoalState *>(probDefn->getGoal().get());
            direct_ = !joints_->wrapsAnyJoint() && heuristic && map.canWriteStates() && goal != nullptr &&
                      probDefn->getStartStateCount() == 1u;
            if (direct_)
            {
                setFoci(probDefn->getStartState(0), goal->getState());
            }
        }

        KineticEnergyInformedSampler::~KineticEnergyInformedSampler() = default;

        void KineticEnergyInformedSampler::setFoci(const ompl::base::State *start, const ompl::base::State *goal)
        {
            joints_->map()->toJoints(start, y_);
            joints_->map()->toJoints(goal, q_);
            for (unsigned int i = 0; i < n_; ++i)
            {
                centre_[i] = 0.5 * (y_[i] + q_[i]);
                axis_[i] = q_[i] - y_[i];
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

        double KineticEnergyInformedSampler::scale() const
        {
            return energy_ != nullptr ? energy_->sqrtLambdaMin() : 1.0;
        }

        unsigned int KineticEnergyInformedSampler::drawLimit(unsigned int pairwiseLimit) const
        {
            const bool pairwise = energy_ != nullptr && energy_->heuristicMode() == HeuristicMode::FIELD &&
                                  energy_->fieldHeuristic() && energy_->fieldHeuristic()->isPairwise();
            return pairwise ? std::min(numIters_, pairwiseLimit) : numIters_;
        }

        const FieldHeuristic *KineticEnergyInformedSampler::guide() const
        {
            if (energy_ == nullptr || !energy_->fieldHeuristic() || !energy_->fieldHeuristic()->hasGuide() ||
                energy_->heuristicMode() != HeuristicMode::FIELD || !joints_->map()->canWriteStates())
            {
                return nullptr;
            }
            return energy_->fieldHeuristic().get();
        }

        void KineticEnergyInformedSampler::writeJoints(ompl::base::State *statePtr)
        {
            if (!wholeState_)
            {
                baseSampler_->sampleUniform(statePtr);  // the rest of the state
            }
            joints_->map()->fromJoints(q_, statePtr);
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
            for (unsigned int i = 0; i < n_; ++i)
            {
                q_[i] = centre_[i] + b * y_[i] + (a - b) * along * axis_[i];
            }
            writeJoints(statePtr);
        }

        void KineticEnergyInformedSampler::drawNearGuide(ompl::base::State *statePtr, const FieldHeuristic &guide)
        {
            // A candidate from the guide's tube (FieldHeuristic::setGuide()).
            guide.guidePoint(rng_.uniform01(), q_.data());
            if (guide.guideTube() == GuideTube::METRIC)
            {
                // q = g + r L^-T z with M(g) = L L^T: |q - g|_M = r |z|. A mass matrix that is not positive
                // definite (a broken model) falls back to the joint-unit draw.
                for (unsigned int i = 0; i < n_; ++i)
                {
                    y_[i] = rng_.gaussian01();
                }
                llt_.compute(robots::computeMassMatrix(*joints_->robot(), *data_, q_));
                if (llt_.info() == Eigen::Success)
                {
                    llt_.matrixU().solveInPlace(y_);
                }
                q_ += guide.guideRadius() * y_;
                writeJoints(statePtr);
                return;
            }
            for (unsigned int i = 0; i < n_; ++i)
            {
                q_[i] += guide.guideRadius() * rng_.gaussian01();
            }
            writeJoints(statePtr);
        }

        bool KineticEnergyInformedSampler::takeSeed(ompl::base::State *statePtr, const ompl::base::Cost &maxCost)
        {
            if (energy_ == nullptr || !energy_->fieldHeuristic() || energy_->heuristicMode() != HeuristicMode::FIELD ||
                !joints_->map()->canWriteStates())
            {
                return false;
            }
            const std::vector<Eigen::VectorXd> &seeds = energy_->fieldHeuristic()->seedStates();
            const bool finite = opt_->isFinite(maxCost);
            while (nextSeed_ < seeds.size())
            {
                q_ = seeds[nextSeed_++];  // same size: no allocation
                writeJoints(statePtr);
                if (space_->satisfiesBounds(statePtr) && probDefn_->getSpaceInformation()->isValid(statePtr) &&
                    (!finite || opt_->isCostBetterThan(heuristicSolnCost(statePtr), maxCost)))
                {
                    return true;
                }
            }
            return false;
        }

        bool KineticEnergyInformedSampler::sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &maxCost)
        {
            if (takeSeed(statePtr, maxCost))
            {
                return true;
            }
            const bool finite = opt_->isFinite(maxCost);
            const double diameter = finite ? maxCost.value() / scale() : 0.0;
            const bool useBox = !direct_ || !finite || getInformedMeasure(maxCost) >= boxMeasure_;
            if (!useBox && diameter <= focalDistance_)
            {
                return false;  // no state can lie on a path cheaper than maxCost
            }
            const FieldHeuristic *tube = guide();
            const unsigned int limit = drawLimit(PAIRWISE_FIELD_DRAW_LIMIT);
            for (unsigned int iter = 0; iter < limit; ++iter)
            {
                if (tube != nullptr && rng_.uniform01() < tube->guideFraction())
                {
                    // Under the same rejection as the other candidates.
                    drawNearGuide(statePtr, *tube);
                    if (space_->satisfiesBounds(statePtr) &&
                        (!finite || opt_->isCostBetterThan(heuristicSolnCost(statePtr), maxCost)))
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
                    if (!space_->satisfiesBounds(statePtr))
                    {
                        continue;
                    }
                }
                if (!finite || opt_->isCostBetterThan(heuristicSolnCost(statePtr), maxCost))
                {
                    return true;
                }
            }
            return false;
        }

        bool KineticEnergyInformedSampler::sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &minCost,
                                                         const ompl::base::Cost &maxCost)
        {
            if (takeSeed(statePtr, maxCost))
            {
                return true;  // seeds are returned once each: the shell's lower end does not apply
            }
            const unsigned int limit = drawLimit(PAIRWISE_FIELD_SHELL_LIMIT);
            for (unsigned int iter = 0; iter < limit; ++iter)
            {
                if (!sampleUniform(statePtr, maxCost))
                {
                    return false;
                }
                if (!opt_->isCostBetterThan(heuristicSolnCost(statePtr), minCost))
                {
                    return true;
                }
            }
            return false;
        }

        double KineticEnergyInformedSampler::getInformedMeasure(const ompl::base::Cost &currentCost) const
        {
            if (!direct_ || !opt_->isFinite(currentCost))
            {
                return boxMeasure_;
            }
            const double d = currentCost.value() / scale();
            if (d <= focalDistance_)
            {
                return 0.0;
            }
            const double a = 0.5 * d;
            const double b = 0.5 * std::sqrt(d * d - focalDistance_ * focalDistance_);
            return std::min(boxMeasure_, otherMeasure_ * (unitBallMeasure_ * a * std::pow(b, n_ - 1.0)));
        }
    }  // namespace base
}  // namespace ompl_kef
