/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_RIEMANNIAN_STATE_SPACE_H
#define OMPL_KEF_BASE_RIEMANNIAN_STATE_SPACE_H

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/ClassForward.h>
#include <ompl_kef/base/MetricBounds.h>
#include <ompl_kef/base/RobotDataPool.h>
#include <ompl_kef/robots/MetricLength.h>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(RiemannianStateSpace);

        /** \brief A robot's joint space with the kinetic-energy metric: a RealVectorStateSpace over the joint
            bounds whose distance() is the metric length of the straight joint-space segment (Eq. (1) of the KEF
            paper evaluated on the segment, not minimised), so that nearest-neighbour queries and rewiring radii
            are measured on the manifold.

            The straight-segment length is symmetric and zero exactly on equal states, but it is not a true
            metric: it can exceed the length through an intermediate state, so the triangle inequality fails
            (tests/base/test_state_space.cpp finds such triples). What isMetricSpace() reports picks OMPL's
            nearest-neighbour structure (tools::SelfConfig):
            - exact mode (setExactNearestNeighbors(true)): false, so OMPL uses NearestNeighborsSqrtApprox, whose
              nearestK/nearestR scan every element (exact, no triangle inequality) at O(N) quadratures a query;
            - fast mode (the default): true, so OMPL uses GNAT, which prunes with the triangle inequality and may
              miss a neighbour whose segment bends the inequality. The violations are second order in the
              segment length (a short segment is nearly a geodesic), and neighbourhoods are short: the measured
              k-nearest recall against the exact scan is in tests/base/test_state_space.cpp. The linear scan
              makes BIT* spend 95% of its time in nearestK on planar2 and stall at 1.3% above the geodesic
              after 5 s, against 0.7% with GNAT (bench_planar2_planners), hence the default.
            sanityChecks() runs every OMPL check except the triangle inequality.

            Continuous joints wrap: their difference is taken modulo 2 pi into [-pi, pi), interpolation follows
            the short way round and enforceBounds() maps them into [lower, lower + 2 pi).

            Distances are thread-safe: each thread evaluates the metric in its own RobotData (RobotDataPool).

            The objectives, heuristics and informed sampler also work on a space the application owns (a plain
            RealVectorStateSpace, a compound space: JointStateMap, docs/any-state-space.md). This space is still the
            better choice where it can be used: nearest neighbours and rewiring radii are then measured by the metric
            rather than by |dq|, and the direct informed sampler and the metric bounds follow its box. */
        class RiemannianStateSpace : public ompl::base::RealVectorStateSpace
        {
        public:
            /** \brief The joint space of \p robot; distances use the metric-length quadrature with \p quadrature
                (relative tolerance 1e-4 by default: distances need no more, and it is several times faster
                than the foundation's 1e-9 default). Computes the metric's eigenvalue bounds over the robot's joint
               limits. \throws ompl_kef::util::Exception on a null robot. */
            explicit RiemannianStateSpace(robots::RobotModelConstPtr robot,
                                          const robots::QuadratureOptions &quadrature = defaultQuadrature(),
                                          const MetricBoundsOptions &boundsOptions = {});

            /** \brief Quadrature options with relative tolerance 1e-4 (the planning default). */
            static robots::QuadratureOptions defaultQuadrature();

            /** \brief The metric length of the straight segment from \p state1 to \p state2 (continuous joints
                the short way round); +infinity for non-finite states. Never throws or allocates. */
            double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

            /** \brief Linear interpolation, continuous joints the short way round. */
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;

            /** \brief Clamps bounded joints, wraps continuous joints into [lower, lower + 2 pi). */
            void enforceBounds(ompl::base::State *state) const override;

            /** \brief Whether every bounded joint lies in its bounds and every value is finite. */
            bool satisfiesBounds(const ompl::base::State *state) const override;

            /** \brief sqrt(lambda_max) times the Euclidean extent: an upper bound of distance() where the metric
                bounds' estimate of lambda_max holds (MetricBounds over the current box). */
            double getMaximumExtent() const override;

            /** \brief Sets the joint box and computes the metric bounds over it when it changed (metricBounds(),
                and with them the admissible heuristic and getMaximumExtent()). Not thread-safe: call before
                planning. \throws ompl::Exception as RealVectorStateSpace::setBounds(), or
                ompl_kef::util::Exception from computeMetricBounds(). */
            void setBounds(const ompl::base::RealVectorBounds &bounds);

            /** \brief setBounds() with every joint in [\p low, \p high]. */
            void setBounds(double low, double high);

            /** \brief RealVectorStateSpace::setup(), after computing the metric bounds again where the box was
                changed through RealVectorStateSpace::setBounds() (not virtual in OMPL, so a call through a
                RealVectorStateSpace pointer bypasses the setBounds() above; SpaceInformation::setup() calls this). */
            void setup() override;

            /** \brief The number of segments a motion is checked in, counted in joint space as
                RealVectorStateSpace counts them: OMPL's factor times ceil(|dq| / (the longest valid segment
                fraction times the Euclidean extent)), continuous joints the short way round; the factor alone for
                non-finite states. OMPL's default counts distance(), the metric length, against the metric
                extent getMaximumExtent(): along the metric's light directions that spaced the checks up to
                sqrt(lambda_max / lambda_min) times wider in joint space (about 33 on the Franka: at resolution
                0.002 a 2-rad move of joint 7 alone was checked in 3 segments, 0.67 rad apart; now 77). */
            unsigned int validSegmentCount(const ompl::base::State *state1,
                                           const ompl::base::State *state2) const override;

            /** \brief The joint-space length of the segments validSegmentCount() counts: the longest valid segment
                fraction times the Euclidean extent (what OMPL's settings print and its multilevel planners read;
                OMPL's own is that fraction of the metric extent). */
            double getLongestValidSegmentLength() const override;

            /** \brief False in exact mode, true in fast mode (see the class description). */
            bool isMetricSpace() const override { return !exactNearestNeighbors_; }

            /** \brief Exact (linear-scan) nearest neighbours instead of GNAT; call before the planner's setup. */
            void setExactNearestNeighbors(bool exact) { exactNearestNeighbors_ = exact; }

            /** \brief Whether exact nearest neighbours are requested. */
            bool exactNearestNeighbors() const { return exactNearestNeighbors_; }

            /** \brief State pairs of sanityChecks(): OMPL's own draw 1,000, which costs 0.13 s on the Franka (each
                distance a quadrature of M(q)) at every ompl::tools::Benchmark::benchmark() call. */
            static constexpr unsigned int SANITY_CHECK_PAIRS = 100;

            /** \brief OMPL's state-space checks of \p flags (checkStateSpace()) on SANITY_CHECK_PAIRS pairs. */
            void sanityChecks(double zero, double eps, unsigned int flags) const override;

            /** \brief The checks without STATESPACE_TRIANGLE_INEQUALITY (see the class), zero = machine epsilon,
                eps = 1e-6. */
            void sanityChecks() const override;

            /** \brief The robot. */
            const robots::RobotModel &robot() const { return pool_.model(); }

            /** \brief The robot as a shared pointer. */
            const robots::RobotModelConstPtr &robotPtr() const { return pool_.modelPtr(); }

            /** \brief The per-thread workspaces used by distance() (shared with the objective). */
            const RobotDataPool &dataPool() const { return pool_; }

            /** \brief Eigenvalue bounds of M over the joint box (the robot's limits, or the box of the last
                setBounds() or setup()). */
            const MetricBounds &metricBounds() const { return metricBounds_; }

            /** \brief The quadrature options of distance(). */
            const robots::QuadratureOptions &quadrature() const { return quadrature_; }

            /** \brief \p to - \p from into \p out (dimension entries), continuous joints wrapped into [-pi, pi). */
            void difference(const ompl::base::State *from, const ompl::base::State *to, double *out) const;

            /** \brief The Euclidean norm of difference(from, to); +infinity for non-finite states. */
            double euclideanDistance(const ompl::base::State *from, const ompl::base::State *to) const;

        private:
            /** \brief distance() without the memo. */
            double computeDistance(const ompl::base::State *state1, const ompl::base::State *state2,
                                   RobotWorkspace &w) const;

            /** \brief Computes the metric bounds over the current box when it is not the one they were computed
                for. */
            void updateMetricBounds();

            RobotDataPool pool_;
            robots::QuadratureOptions quadrature_;
            MetricBoundsOptions boundsOptions_;
            MetricBounds metricBounds_;
            std::vector<double> metricBoxLow_;  // the box metricBounds_ was computed for
            std::vector<double> metricBoxHigh_;
            std::vector<bool> continuous_;
            bool exactNearestNeighbors_{false};
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
