/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/base/FieldHeuristic.h>

#include <cmath>
#include <string>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            double checkedScale(double scale)
            {
                if (!(scale > 0.0 && scale <= 1.0))
                {
                    throw Exception("field heuristic", "scale " + std::to_string(scale) + "; expected (0, 1]");
                }
                return scale;
            }
        }  // namespace

        FieldHeuristic::FieldHeuristic(field::KineticEnergyFieldConstPtr goalField, double scale)
            : goal_(std::move(goalField)), scale_(checkedScale(scale))
        {
            if (!goal_)
            {
                throw Exception("field heuristic", "null field; expected a kinetic energy field seeded at the goal");
            }
        }

        FieldHeuristic::FieldHeuristic(field::PairwiseEnergyFieldConstPtr pairwiseField, double scale)
            : pairwise_(std::move(pairwiseField)), scale_(checkedScale(scale))
        {
            if (!pairwise_)
            {
                throw Exception("field heuristic", "null field; expected a pairwise energy field");
            }
        }

        unsigned int FieldHeuristic::dimension() const
        {
            return pairwise_ ? pairwise_->dimension() : goal_->dimension();
        }

        double FieldHeuristic::estimate(const Eigen::Ref<const Eigen::VectorXd> &a,
                                        const Eigen::Ref<const Eigen::VectorXd> &b) const
        {
            double e;
            if (pairwise_)
            {
                e = pairwise_->value(a, b);
            }
            else
            {
                e = std::abs(goal_->value(a) - goal_->value(b));
            }
            return std::isfinite(e) ? scale_ * e : 0.0;
        }
    }  // namespace base
}  // namespace ompl_kef
