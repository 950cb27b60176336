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
          : FieldHeuristic(std::vector<field::KineticEnergyFieldConstPtr>{std::move(goalField)}, scale)
        {
        }

        FieldHeuristic::FieldHeuristic(std::vector<field::KineticEnergyFieldConstPtr> landmarkFields, double scale)
          : landmarks_(std::move(landmarkFields)), scale_(checkedScale(scale))
        {
            if (landmarks_.empty())
            {
                throw Exception("field heuristic", "no field; expected at least one kinetic energy field");
            }
            for (std::size_t i = 0; i < landmarks_.size(); ++i)
            {
                if (!landmarks_[i])
                {
                    throw Exception("field heuristic", "null field " + std::to_string(i) + "; expected a field");
                }
                if (landmarks_[i]->dimension() != landmarks_[0]->dimension())
                {
                    throw Exception("field heuristic", "field " + std::to_string(i) + " has dimension " +
                                                           std::to_string(landmarks_[i]->dimension()) + "; expected " +
                                                           std::to_string(landmarks_[0]->dimension()));
                }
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
            return pairwise_ ? pairwise_->dimension() : landmarks_[0]->dimension();
        }

        double FieldHeuristic::estimate(const Eigen::Ref<const Eigen::VectorXd> &a,
                                        const Eigen::Ref<const Eigen::VectorXd> &b) const
        {
            if (pairwise_)
            {
                const double e = pairwise_->value(a, b);
                return std::isfinite(e) ? scale_ * e : 0.0;
            }
            double best = 0.0;
            for (const auto &f : landmarks_)
            {
                const double e = std::abs(f->value(a) - f->value(b));
                if (std::isfinite(e) && e > best)
                {
                    best = e;
                }
            }
            return scale_ * best;
        }
    }  // namespace base
}  // namespace ompl_kef
