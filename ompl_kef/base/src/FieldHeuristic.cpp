/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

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
                    throw util::Exception("field heuristic", "scale " + std::to_string(scale) + "; expected (0, 1]");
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
                throw util::Exception("field heuristic", "no field; expected at least one kinetic energy field");
            }
            for (std::size_t i = 0; i < landmarks_.size(); ++i)
            {
                if (!landmarks_[i])
                {
                    throw util::Exception("field heuristic", "null field " + std::to_string(i) + "; expected a field");
                }
                if (landmarks_[i]->dimension() != landmarks_[0]->dimension())
                {
                    throw util::Exception("field heuristic", "field " + std::to_string(i) + " has dimension " +
                                                                 std::to_string(landmarks_[i]->dimension()) +
                                                                 "; expected " +
                                                                 std::to_string(landmarks_[0]->dimension()));
                }
            }
        }

        FieldHeuristic::FieldHeuristic(field::PairwiseEnergyFieldConstPtr pairwiseField, double scale)
            : pairwise_(std::move(pairwiseField)), scale_(checkedScale(scale))
        {
            if (!pairwise_)
            {
                throw util::Exception("field heuristic", "null field; expected a pairwise energy field");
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
        void FieldHeuristic::setGuide(std::vector<Eigen::VectorXd> path, double radius, double fraction)
        {
            setGuide(std::move(path), radius, fraction, GuideTube::JOINT);
        }

        void FieldHeuristic::setSeedStates(std::vector<Eigen::VectorXd> seeds)
        {
            checkSeeds(seeds);
            seeds_ = std::move(seeds);
        }

        void FieldHeuristic::addSeedStates(const std::vector<Eigen::VectorXd> &seeds)
        {
            checkSeeds(seeds);
            seeds_.insert(seeds_.end(), seeds.begin(), seeds.end());
        }

        void FieldHeuristic::checkSeeds(const std::vector<Eigen::VectorXd> &seeds) const
        {
            for (std::size_t i = 0; i < seeds.size(); ++i)
            {
                if (static_cast<unsigned int>(seeds[i].size()) != dimension() || !seeds[i].allFinite())
                {
                    throw util::Exception("field heuristic seed states",
                                          "state " + std::to_string(i) + " has " + std::to_string(seeds[i].size()) +
                                              " entries or is not finite; expected " + std::to_string(dimension()) +
                                              " finite joints");
                }
            }
        }

        void FieldHeuristic::setGuide(std::vector<Eigen::VectorXd> path, double radius, double fraction, GuideTube tube)
        {
            if (path.size() < 2)
            {
                throw util::Exception("field heuristic guide",
                                      std::to_string(path.size()) + " points; expected a path of at least two");
            }
            for (std::size_t i = 0; i < path.size(); ++i)
            {
                if (static_cast<unsigned int>(path[i].size()) != dimension() || !path[i].allFinite())
                {
                    throw util::Exception("field heuristic guide", "point " + std::to_string(i) + " has " +
                                                                       std::to_string(path[i].size()) +
                                                                       " entries or is not finite; expected " +
                                                                       std::to_string(dimension()) + " finite joints");
                }
            }
            if (!(radius >= 0.0 && std::isfinite(radius)))
            {
                throw util::Exception("field heuristic guide",
                                      "tube radius " + std::to_string(radius) + "; expected a finite value >= 0");
            }
            if (!(fraction >= 0.0 && fraction < 1.0))
            {
                throw util::Exception("field heuristic guide",
                                      "fraction " + std::to_string(fraction) + "; expected [0, 1)");
            }
            guideArc_.assign(path.size(), 0.0);
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                guideArc_[i] = guideArc_[i - 1] + (path[i] - path[i - 1]).norm();
            }
            guide_ = std::move(path);
            guideRadius_ = radius;
            guideFraction_ = fraction;
            guideTube_ = tube;
        }

        void FieldHeuristic::guidePoint(double t, double *out) const
        {
            if (guide_.size() < 2)
            {
                return;
            }
            const double total = guideArc_.back();
            const double s = std::min(std::max(t, 0.0), 1.0) * total;
            // The segment [i - 1, i] holding arc length s.
            std::size_t i =
                static_cast<std::size_t>(std::upper_bound(guideArc_.begin(), guideArc_.end(), s) - guideArc_.begin());
            i = std::min(std::max<std::size_t>(i, 1), guide_.size() - 1);
            const double len = guideArc_[i] - guideArc_[i - 1];
            const double f = len > 0.0 ? (s - guideArc_[i - 1]) / len : 0.0;
            const Eigen::VectorXd &a = guide_[i - 1], &b = guide_[i];
            for (Eigen::Index k = 0; k < a.size(); ++k)
            {
                out[k] = a[k] + f * (b[k] - a[k]);
            }
        }
    }  // namespace base
}  // namespace ompl_kef
