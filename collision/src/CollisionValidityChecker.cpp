/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>

namespace ompl_kef
{
    namespace collision
    {
        namespace
        {
            Eigen::Map<const Eigen::VectorXd> vectorOf(const ompl::base::State *s, unsigned int n)
            {
                return {s->as<ompl::base::RealVectorStateSpace::StateType>()->values, static_cast<Eigen::Index>(n)};
            }
        }  // namespace

        CollisionValidityChecker::CollisionValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                           std::shared_ptr<const CollisionChecker> checker)
            : ompl::base::StateValidityChecker(si),
              checker_(std::move(checker)),
              data_([c = checker_.get()] { return c->createData(); })
        {
            if (!checker_)
            {
                throw util::Exception("CollisionValidityChecker", "null collision checker");
            }
            if (si->getStateDimension() != checker_->robot()->dimension())
            {
                throw util::Exception("CollisionValidityChecker",
                                      "state space has dimension " + std::to_string(si->getStateDimension()) +
                                          "; expected " + std::to_string(checker_->robot()->dimension()) +
                                          " for robot '" + checker_->robot()->name() + "'");
            }
            specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state) const
        {
            return isValid(vectorOf(state, checker_->robot()->dimension()));
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state, double &dist) const
        {
            dist = clearance(state);
            return isValid(state);
        }

        double CollisionValidityChecker::clearance(const ompl::base::State *state) const
        {
            const auto q = vectorOf(state, checker_->robot()->dimension());
            return checker_->robot()->isWithinBounds(q) ? checker_->clearance(data_.local(), q) : 0.0;
        }

        bool CollisionValidityChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            return checker_->robot()->isWithinBounds(q) && !checker_->isColliding(data_.local(), q);
        }

        CollisionReport CollisionValidityChecker::report(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            CollisionReport r;
            if (!checker_->robot()->isWithinBounds(q))
            {
                r.kind = CollisionReport::Kind::INVALID;
                return r;
            }
            checker_->isColliding(data_.local(), q, &r);
            return r;
        }

        CollisionMotionValidator::CollisionMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                           CollisionValidityCheckerPtr validity, double maxStep)
            : ompl::base::MotionValidator(si), validity_(std::move(validity)), maxStep_(maxStep)
        {
            if (!validity_)
            {
                throw util::Exception("CollisionMotionValidator", "null validity checker");
            }
            if (!std::isfinite(maxStep_) || maxStep_ <= 0.0)
            {
                throw util::Exception("CollisionMotionValidator", "maxStep must be a finite distance > 0 (metres)");
            }
        }

        unsigned int CollisionMotionValidator::steps(const Eigen::Ref<const Eigen::VectorXd> &a,
                                                     const Eigen::Ref<const Eigen::VectorXd> &b) const
        {
            const robots::RobotModel &robot = *validity_->checker()->robot();
            const Eigen::VectorXd &reach = validity_->checker()->jointReach();
            double travel = 0.0;
            for (Eigen::Index k = 0; k < a.size(); ++k)
            {
                double d = std::abs(b[k] - a[k]);
                if (robot.isContinuous(static_cast<unsigned int>(k)))
                {
                    d = std::fmod(d, 2.0 * M_PI);
                    d = std::min(d, 2.0 * M_PI - d);  // the state space interpolates the short way round
                }
                travel += d * reach[k];
            }
            if (!std::isfinite(travel))
            {
                return 1;
            }
            const double n = std::ceil(travel / maxStep_);
            return n < 1.0 ? 1u : (n > 1e7 ? 10000000u : static_cast<unsigned int>(n));
        }

        namespace
        {
            /** One more motion in OMPL's counter (a plain unsigned of MotionValidator), atomically: checkMotion()
                may run on several threads at once (the validator is thread-safe). */
            inline void countMotion(unsigned int &counter)
            {
                __atomic_fetch_add(&counter, 1u, __ATOMIC_RELAXED);
            }
        }  // namespace

        bool CollisionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            // valid_ / invalid_ count the answers, as OMPL's DiscreteMotionValidator does
            // (getValidMotionFraction(), the "valid segment fraction" of ompl::tools::Benchmark).
            if (!si_->isValid(s2))
            {
                countMotion(invalid_);
                return false;
            }
            const unsigned int n = si_->getStateDimension();
            const unsigned int count = steps(vectorOf(s1, n), vectorOf(s2, n));
            ompl::base::State *tmp = si_->allocState();
            bool valid = true;
            // Bisection order (midpoint first, then quarters, ...): a collision in the middle is found early.
            for (unsigned int stride = 1u << 30; stride >= 1 && valid; stride >>= 1)
            {
                if (stride >= count && stride != 1)
                {
                    continue;
                }
                for (unsigned int i = stride; i < count && valid; i += 2 * stride)
                {
                    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / count, tmp);
                    valid = si_->isValid(tmp);
                }
            }
            si_->freeState(tmp);
            countMotion(valid ? valid_ : invalid_);
            return valid;
        }

        bool CollisionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                   std::pair<ompl::base::State *, double> &lastValid) const
        {
            const unsigned int n = si_->getStateDimension();
            const unsigned int count = steps(vectorOf(s1, n), vectorOf(s2, n));
            ompl::base::State *tmp = si_->allocState();
            for (unsigned int i = 1; i <= count; ++i)
            {
                si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / count, tmp);
                if (!si_->isValid(tmp))
                {
                    lastValid.second = static_cast<double>(i - 1) / count;
                    if (lastValid.first != nullptr)
                    {
                        si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
                    }
                    si_->freeState(tmp);
                    countMotion(invalid_);
                    return false;
                }
            }
            si_->freeState(tmp);
            countMotion(valid_);
            return true;
        }
    }  // namespace collision
}  // namespace ompl_kef
