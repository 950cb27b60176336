/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/base/FieldHeuristic.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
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
            std::atomic<std::uint64_t> nextHeuristicId{1};
        }  // namespace

        FieldHeuristic::FieldHeuristic(field::KineticEnergyFieldConstPtr goalField, double scale)
            : FieldHeuristic(std::vector<field::KineticEnergyFieldConstPtr>{std::move(goalField)}, scale)
        {
        }

        FieldHeuristic::FieldHeuristic(std::vector<field::KineticEnergyFieldConstPtr> landmarkFields, double scale)
            : landmarks_(std::move(landmarkFields)), scale_(checkedScale(scale)), id_(nextHeuristicId++)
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

        double FieldHeuristic::landmarkValue(std::size_t i, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            // Planners ask about the start and the goal over and over (g^ from the start, h^ to the goal): a
            // small per-thread memo of recent points saves most field queries. Exact: keys are compared in full.
            constexpr std::size_t SLOTS = 4, MAX_DIM = 8;
            struct Entry
            {
                const FieldHeuristic *owner{nullptr};
                std::uint64_t id{0};
                std::size_t landmark{0};
                std::array<double, MAX_DIM> q{};
                double value{0.0};
            };
            thread_local std::array<Entry, SLOTS> memo;
            thread_local std::size_t next = 0;
            const auto n = static_cast<std::size_t>(q.size());
            if (n > MAX_DIM)
            {
                return landmarks_[i]->value(q);
            }
            for (const Entry &e : memo)
            {
                if (e.owner == this && e.id == id_ && e.landmark == i &&
                    std::equal(q.data(), q.data() + n, e.q.begin()))
                {
                    return e.value;
                }
            }
            Entry &e = memo[next];
            next = (next + 1) % SLOTS;
            e.owner = this;
            e.id = id_;
            e.landmark = i;
            std::copy(q.data(), q.data() + n, e.q.begin());
            e.value = landmarks_[i]->value(q);
            return e.value;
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
            for (std::size_t i = 0; i < landmarks_.size(); ++i)
            {
                const double e = std::abs(landmarkValue(i, a) - landmarkValue(i, b));
                if (std::isfinite(e) && e > best)
                {
                    best = e;
                }
            }
            return scale_ * best;
        }
    }  // namespace base
}  // namespace ompl_kef
