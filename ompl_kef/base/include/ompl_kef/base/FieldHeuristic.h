/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_FIELD_HEURISTIC_H
#define OMPL_KEF_BASE_FIELD_HEURISTIC_H

#include <ompl/util/ClassForward.h>
#include <ompl_kef/field/KineticEnergyField.h>

#include <cstdint>
#include <vector>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(FieldHeuristic);

        /** \brief How the radius of a field heuristic's guide tube is measured (FieldHeuristic::setGuide()). */
        enum class GuideTube
        {
            /** \brief In joint units: a draw is g(t) + r z, z standard normal (covariance r^2 I). */
            JOINT,
            /** \brief In the robot's metric at the guide point: a draw is g(t) + r L^-T z with M(g(t)) = L L^T,
                so that |q - g(t)|_M = r |z| (covariance r^2 M(g(t))^-1): the tube is wide along the light joints
                and narrow along the heavy ones, as the metric's own neighbourhoods are. */
            METRIC
        };

        /** \brief An estimate of the metric distance d(a, b) between any two configurations, read from a
            kinetic energy field; the kinetic-energy objective uses it as motionCostHeuristic() and cost-to-go.

            Both field kinds give a pairwise estimate, so that every planner sees the field whatever pair of
            states it asks about:
            - a field U seeded at the goal (fast marching): est(a, b) = scale |U(a) - U(b)|. U is the geodesic
              distance to the goal, hence 1-Lipschitz in the geodesic distance, so |U(a) - U(b)| <= d(a, b) for
              an exact U (the "differential heuristic" of landmark-based search). With b the goal (U = 0) this
              is scale U(a): the field's cost-to-go, near-exact and obstacle-aware. Costs-to-come from the start
              become scale (U(start) - U(x)), which keeps the informed-set estimate g^ + h^ consistent.
            - a pairwise field U(q1, q2) (the neural solver, Eq. (6) of the KEF paper): est(a, b) = scale U(a, b).

            \p scale <= 1 absorbs the field's discretisation (or training) error; with scale 1 and an exact
            field the estimate is a lower bound. Where the field is not finite (outside its domain, inside an
            obstacle, NaN input) the estimate is 0, which leaves the objective's lambda_min bound in charge.
            Queries are const, thread-safe and allocation-free. */
        class FieldHeuristic
        {
        public:
            /** \brief Default field scale. A fast-marching field overestimates the true distance by up to its
                discretisation error, and with the start and goal fields g^ + h^ then exceeds the cost of
                BIT*'s own near-optimal path: BIT* prunes vertices of that path and OMPL 1.5.2 crashes in
                BITstar::bestPathFromGoalToStart() (planar2, 201^2 grid, scale 1: 7 of 10 three-seed 0.1 s runs;
                scale 0.99: none of 24). No scale makes a field a bound (the neural planar2 model still crashed
                BIT* at 0.99), so planners for a field objective also need
                ompl_kef::planners::configureForFieldHeuristic() (pruning off; AIT* refused). */
            static constexpr double DEFAULT_SCALE = 0.99;

            /** \brief From a field seeded at the goal.
                \throws ompl_kef::util::Exception on a null field or a scale outside (0, 1]. */
            FieldHeuristic(field::KineticEnergyFieldConstPtr goalField, double scale = DEFAULT_SCALE);

            /** \brief From several single-seed fields ("landmarks"), the first normally seeded at the goal and
                another at the start: est(a, b) = scale max_i |U_i(a) - U_i(b)|, a lower bound for exact fields by
                the same Lipschitz argument. A start-seeded field makes the cost-to-come from the start exact as
                well, so the informed set g^ + h^ < c shrinks to a tube around the optimal path.
                \throws ompl_kef::util::Exception on an empty list, a null field, fields of different dimensions or a
                scale outside (0, 1]. */
            FieldHeuristic(std::vector<field::KineticEnergyFieldConstPtr> landmarkFields, double scale = DEFAULT_SCALE);

            /** \brief From a pairwise field.
                \throws ompl_kef::util::Exception on a null field or a scale outside (0, 1]. */
            FieldHeuristic(field::PairwiseEnergyFieldConstPtr pairwiseField, double scale = DEFAULT_SCALE);

            /** \brief The estimate of d(a, b) described in the class; 0 where the field is not finite. */
            double estimate(const Eigen::Ref<const Eigen::VectorXd> &a,
                            const Eigen::Ref<const Eigen::VectorXd> &b) const;

            /** \brief The scale factor. */
            double scale() const { return scale_; }

            /** \brief The joint dimension of the field. */
            unsigned int dimension() const;

            /** \brief Whether this heuristic reads a pairwise field. */
            bool isPairwise() const { return static_cast<bool>(pairwise_); }

            /** \brief Sets a guide for informed sampling: \p path (joint configurations, at least two, all of
                this field's dimension), normally the field's own backtracked geodesic from the start to the goal
                (field::backtrackGeodesic()), with a tube of Gaussian radius \p radius (joint units, >= 0) around it;
               the kinetic-energy informed sampler draws the fraction \p fraction (in [0, 1)) of its candidates from
                that tube and the rest from its usual informed set, and applies its cost-shell rejection to both.
                The uniform share keeps the samples dense in the informed set (asymptotic optimality); the tube
                puts BIT*'s batches where the near-optimal path is, so that its straight edges can follow the
                curved geodesic early (planar2, 0.1 s: see FastMarchingHeuristicOptions::guideFraction). Set
                before planning (not thread-safe against concurrent queries).
                \throws ompl_kef::util::Exception on fewer than two points, a wrong dimension, a non-finite point, a
                negative radius or a fraction outside [0, 1). */
            void setGuide(std::vector<Eigen::VectorXd> path, double radius, double fraction);

            /** \brief setGuide() with the tube's radius measured as \p tube says (GuideTube; the three-argument
                form is GuideTube::JOINT). \throws as setGuide(). */
            void setGuide(std::vector<Eigen::VectorXd> path, double radius, double fraction, GuideTube tube);

            /** \brief How the guide's tube radius is measured. */
            GuideTube guideTube() const { return guideTube_; }

            /** \brief Sets the seed states of informed sampling: the kinetic-energy informed sampler returns them,
                in this order, from its first calls (each sampler once each), skipping those outside the bounds,
                rejected by the validity checker or whose heuristic solution cost is not below the call's maximum,
                before it draws anything; normally a valid path from the start to the goal densified so that the
                planner's graph can connect consecutive seeds, so that its first solution is at that path's cost.
                An empty list clears them. Set before planning (not thread-safe against concurrent queries).
                \throws ompl_kef::util::Exception on a state of another dimension or a non-finite state. */
            void setSeedStates(std::vector<Eigen::VectorXd> seeds);

            /** \brief Appends \p seeds to the seed states: a sampler that has returned the earlier ones returns these
                next. May be called during planning from the planner's own thread (an intermediate-solution
                callback), not from another. \throws as setSeedStates(). */
            void addSeedStates(const std::vector<Eigen::VectorXd> &seeds);

            /** \brief The seed states of setSeedStates(). */
            const std::vector<Eigen::VectorXd> &seedStates() const { return seeds_; }

            /** \brief The pairwise field (null for landmark fields). */
            const field::PairwiseEnergyFieldConstPtr &pairwiseField() const { return pairwise_; }

            /** \brief Whether a guide is set (setGuide()) with a positive fraction. */
            bool hasGuide() const { return guideFraction_ > 0.0 && guide_.size() >= 2; }

            /** \brief The guide's tube radius. */
            double guideRadius() const { return guideRadius_; }

            /** \brief The share of the informed sampler's candidates drawn from the guide's tube. */
            double guideFraction() const { return guideFraction_; }

            /** \brief The guide's point at the fraction \p t in [0, 1] of its joint-space arc length, into \p out
                (dimension() entries). Allocation-free; nothing is written when there is no guide. */
            void guidePoint(double t, double *out) const;

        private:
            /** \brief \throws ompl_kef::util::Exception on a seed state of another dimension or not finite. */
            void checkSeeds(const std::vector<Eigen::VectorXd> &seeds) const;

            /** \brief U_i(q) through a small per-thread memo of recent points. */
            double landmarkValue(std::size_t i, const Eigen::Ref<const Eigen::VectorXd> &q) const;

            std::vector<field::KineticEnergyFieldConstPtr> landmarks_;
            field::PairwiseEnergyFieldConstPtr pairwise_;
            double scale_;
            std::uint64_t id_{0};
            std::vector<Eigen::VectorXd> guide_;
            std::vector<double> guideArc_;  // cumulative joint-space arc length, guideArc_[0] = 0
            double guideRadius_{0.0};
            double guideFraction_{0.0};
            GuideTube guideTube_{GuideTube::JOINT};
            std::vector<Eigen::VectorXd> seeds_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
