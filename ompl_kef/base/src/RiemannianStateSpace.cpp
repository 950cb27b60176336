/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/JointSegment.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StateSpaceChecks.h>
#include <ompl_kef/robots/JointAngles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            const robots::RobotModelConstPtr &checked(const robots::RobotModelConstPtr &robot)
            {
                if (!robot)
                {
                    throw util::Exception("RiemannianStateSpace", "null robot model; expected a robot");
                }
                return robot;
            }
        }  // namespace

        robots::QuadratureOptions RiemannianStateSpace::defaultQuadrature()
        {
            robots::QuadratureOptions q;
            q.relativeTolerance = 1e-4;
            q.absoluteTolerance = 1e-12;
            return q;
        }

        RiemannianStateSpace::RiemannianStateSpace(robots::RobotModelConstPtr robot,
                                                   const robots::QuadratureOptions &quadrature,
                                                   const MetricBoundsOptions &boundsOptions)
            : ompl::base::RealVectorStateSpace(checked(robot)->dimension()),
              pool_(robot),
              quadrature_(quadrature),
              boundsOptions_(boundsOptions),
              metricBounds_(computeMetricBounds(*robot, boundsOptions)),
              metricBoxLow_(robot->lowerBounds().data(), robot->lowerBounds().data() + robot->dimension()),
              metricBoxHigh_(robot->upperBounds().data(), robot->upperBounds().data() + robot->dimension())
        {
            setName("Riemannian" + robot->name() + getName());
            const unsigned int n = robot->dimension();
            ompl::base::RealVectorBounds b(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                b.setLow(i, robot->lowerBounds()[i]);
                b.setHigh(i, robot->upperBounds()[i]);
                continuous_.push_back(robot->isContinuous(i));
                setDimensionName(i, robot->jointNames()[i]);
            }
            setBounds(b);
        }

        void RiemannianStateSpace::difference(const ompl::base::State *from, const ompl::base::State *to,
                                              double *out) const
        {
            const double *a = from->as<StateType>()->values;
            const double *b = to->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                out[i] = continuous_[i] ? robots::wrapToPi(b[i] - a[i]) : b[i] - a[i];
            }
        }

        double RiemannianStateSpace::euclideanDistance(const ompl::base::State *from, const ompl::base::State *to) const
        {
            return jointSegmentNorm(from->as<StateType>()->values, to->as<StateType>()->values, dimension_,
                                    continuous_);
        }

        void RiemannianStateSpace::setBounds(const ompl::base::RealVectorBounds &bounds)
        {
            RealVectorStateSpace::setBounds(bounds);
            updateMetricBounds();
        }

        void RiemannianStateSpace::setBounds(double low, double high)
        {
            RealVectorStateSpace::setBounds(low, high);
            updateMetricBounds();
        }

        void RiemannianStateSpace::setup()
        {
            updateMetricBounds();
            RealVectorStateSpace::setup();
        }

        void RiemannianStateSpace::updateMetricBounds()
        {
            if (bounds_.low == metricBoxLow_ && bounds_.high == metricBoxHigh_)
            {
                return;
            }
            const Eigen::Map<const Eigen::VectorXd> low(bounds_.low.data(), dimension_);
            const Eigen::Map<const Eigen::VectorXd> high(bounds_.high.data(), dimension_);
            metricBounds_ = computeMetricBounds(pool_.model(), low, high, boundsOptions_);
            metricBoxLow_ = bounds_.low;
            metricBoxHigh_ = bounds_.high;
        }

        namespace
        {
            std::uint64_t mix(std::uint64_t h, double x)
            {
                std::uint64_t bits;
                std::memcpy(&bits, &x, sizeof bits);
                h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
                return h;
            }
        }  // namespace

        double RiemannianStateSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
        {
            RobotWorkspace &w = pool_.local();
            const double *a = state1->as<StateType>()->values;
            const double *bv = state2->as<StateType>()->values;
            // Exact memo: OMPL's linear nearest-neighbour scan (NearestNeighborsLinear::nearestK, used through
            // NearestNeighborsSqrtApprox for non-metric spaces) partially sorts with a comparator that recomputes
            // both distances on every comparison, O(N log k) quadratures per query; the memo makes that O(N).
            // Keys are the coordinates themselves (planners reuse state objects), compared in full on a hit.
            std::uint64_t h = 0;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                h = mix(h, a[i]);
            }
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                h = mix(h, bv[i]);
            }
            h ^= h >> 29;
            h *= 0xbf58476d1ce4e5b9ULL;
            h ^= h >> 32;
            const std::size_t slot = static_cast<std::size_t>(h) & (RobotDataPool::MEMO_SLOTS - 1);
            double *key = w.memoKeys.data() + slot * 2 * dimension_;
            bool hit = true;
            for (unsigned int i = 0; i < dimension_ && hit; ++i)
            {
                hit = key[i] == a[i] && key[dimension_ + i] == bv[i];
            }
            if (hit)
            {
                return w.memoValues[slot];
            }
            const double d = computeDistance(state1, state2, w);
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                key[i] = a[i];
                key[dimension_ + i] = bv[i];
            }
            w.memoValues[slot] = d;
            return d;
        }

        double RiemannianStateSpace::computeDistance(const ompl::base::State *state1, const ompl::base::State *state2,
                                                     RobotWorkspace &w) const
        {
            const double *a = state1->as<StateType>()->values;
            const double *b = state2->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                w.a[i] = a[i];
                w.b[i] = b[i];
            }
            return straightSegmentLength(pool_.model(), *w.data, w.a, w.b, continuous_, quadrature_);
        }

        void RiemannianStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                               ompl::base::State *state) const
        {
            const double *a = from->as<StateType>()->values;
            const double *b = to->as<StateType>()->values;
            double *out = state->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                if (continuous_[i])
                {
                    out[i] = robots::wrapIntoPeriod(a[i] + t * robots::wrapToPi(b[i] - a[i]), bounds_.low[i]);
                }
                else
                {
                    out[i] = a[i] + t * (b[i] - a[i]);
                }
            }
        }

        void RiemannianStateSpace::enforceBounds(ompl::base::State *state) const
        {
            double *v = state->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                const double lo = bounds_.low[i];
                if (continuous_[i])
                {
                    v[i] = robots::wrapIntoPeriod(v[i], lo);
                }
                else if (v[i] < lo)
                {
                    v[i] = lo;
                }
                else if (v[i] > bounds_.high[i])
                {
                    v[i] = bounds_.high[i];
                }
            }
        }

        bool RiemannianStateSpace::satisfiesBounds(const ompl::base::State *state) const
        {
            const double *v = state->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                if (!std::isfinite(v[i]))
                {
                    return false;
                }
                if (!continuous_[i] && (v[i] < bounds_.low[i] - std::numeric_limits<double>::epsilon() ||
                                        v[i] > bounds_.high[i] + std::numeric_limits<double>::epsilon()))
                {
                    return false;
                }
            }
            return true;
        }

        double RiemannianStateSpace::getMaximumExtent() const
        {
            return std::sqrt(metricBounds_.lambdaMax) * RealVectorStateSpace::getMaximumExtent();
        }

        unsigned int RiemannianStateSpace::validSegmentCount(const ompl::base::State *state1,
                                                             const ompl::base::State *state2) const
        {
            const double d = euclideanDistance(state1, state2);
            const double segment = getLongestValidSegmentLength();
            if (!std::isfinite(d) || !(segment > 0.0))
            {
                return longestValidSegmentCountFactor_;  // a non-finite state: the check of its end refuses it
            }
            // At most 10^7 segments (a motion far outside the bounds, which the end check refuses too).
            const double count = std::min(std::ceil(d / segment), 1e7);
            return longestValidSegmentCountFactor_ * std::max(1u, static_cast<unsigned int>(count));
        }

        double RiemannianStateSpace::getLongestValidSegmentLength() const
        {
            return longestValidSegmentFraction_ * RealVectorStateSpace::getMaximumExtent();
        }

        void RiemannianStateSpace::sanityChecks(double zero, double eps, unsigned int flags) const
        {
            checkStateSpace(*this, zero, eps, flags, SANITY_CHECK_PAIRS);
        }

        void RiemannianStateSpace::sanityChecks() const
        {
            sanityChecks(std::numeric_limits<double>::epsilon(), 1e-6, ~0u & ~STATESPACE_TRIANGLE_INEQUALITY);
        }
    }  // namespace base
}  // namespace ompl_kef
