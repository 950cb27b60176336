/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_CANDIDATE_REFINEMENT_H
#define OMPL_KEF_PLANNERS_CANDIDATE_REFINEMENT_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotModel.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Where a candidate path of CandidateRefinement came from. */
        enum class CandidateSource
        {
            /** \brief A new best solution of the planner's run (its intermediate-solution callback). */
            INTERMEDIATE,
            /** \brief The planner's final solution. */
            FINAL,
            /** \brief The straight joint-space segment from start to goal. */
            STRAIGHT_LINE,
            /** \brief A field's flow (e.g. the KEF planner's repaired geodesic, followGeodesics()). */
            FIELD_FLOW,
            /** \brief Any other path the caller adds. */
            OTHER
        };

        /** \brief The lower-case name of \p source ("intermediate", "final", "straight line", "field flow",
            "other"). */
        std::string toString(CandidateSource source);

        /** \brief Controls of CandidateRefinement. */
        struct CandidateRefinementOptions
        {
            /** \brief K: the most distinct candidates kept (>= 1; 1 refines the final solution only, as a single
                MetricPathRefiner does). */
            unsigned int maxCandidates{4};
            /** \brief Wall-clock budget in seconds of refine(), shared by the candidates (> 0). */
            double timeLimit{1.0};
            /** \brief With two or more candidates, the share of timeLimit of the first pass, which refines each in
                turn ((0, 1]); what is left then goes on refining the best one (1: no second pass). */
            double screenShare{0.5};
            /** \brief No candidate is refined with a share below this (seconds, > 0): at most
                max(1, floor(screenShare * timeLimit / minimumTime)) candidates are refined (timeLimit for one). */
            double minimumTime{0.01};
            /** \brief N: points of the arc-length resampling of the distinctness test (>= 2). */
            unsigned int resamplePoints{32};
            /** \brief Two candidates are distinct when the largest joint-space distance between matching points of
                their resamplings exceeds this (rad or m, > 0). */
            double distinctDistance{0.2};
            /** \brief The refiner's options; its timeLimit is replaced by each candidate's share. */
            MetricPathRefinerOptions refiner{};
        };

        /** \brief One kept candidate and what refine() made of it. */
        struct CandidateReport
        {
            /** \brief Where the kept path came from (of near-duplicates, the cheapest one's source; final says whether
                the final solution is among them). */
            CandidateSource source{CandidateSource::OTHER};
            /** \brief Its 0-based position among the paths offered to addCandidate(). */
            std::size_t offered{0};
            /** \brief Whether it is the planner's final solution or a near-duplicate merged with it. */
            bool final{false};
            /** \brief Metric length before refinement. */
            double initialMetricLength{0.0};
            /** \brief Metric length after refinement (initialMetricLength when not refined). */
            double metricLength{0.0};
            /** \brief Whether the refiner ran on it and returned a valid path. */
            bool refined{false};
            /** \brief Why it was not refined: the refiner's error, or that the budget was spent. */
            std::string error;
            /** \brief Whether the second pass refined it further (the best of the first pass only). */
            bool polished{false};
            /** \brief The refiner's report (when refined; its times, iterations and shortcuts summed over both
                passes). */
            MetricPathRefinerReport refinement{};
        };

        /** \brief What one CandidateRefinement::refine() call did. */
        struct CandidateRefinementReport
        {
            /** \brief The kept candidates, in the order they were refined (the final solution first, then by
                initial metric length). */
            std::vector<CandidateReport> candidates;
            /** \brief Paths offered to addCandidate(). */
            std::size_t offered{0};
            /** \brief Offered paths merged into a near-duplicate (the cheaper of the two kept). */
            std::size_t merged{0};
            /** \brief Candidates refined. */
            unsigned int refinements{0};
            /** \brief Index into candidates of the best refined one (npos: none refined). */
            std::size_t best{npos};
            /** \brief Whether the best is not the planner's final solution (false when none was refined). */
            bool bestNotFinal{false};
            /** \brief Seconds spent in refine(). */
            double time{0.0};
            /** \brief No candidate. */
            static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
        };

        /** \brief Refinement of several homotopy classes: MetricPathRefiner never leaves the class of the path it
            is given, so this keeps up to K distinct candidate paths (the anytime planner's new best solutions, its
            final solution, and any the caller adds: the straight line, a field's flow), refines each within a
            shared time budget and returns the best.
            Distinctness: both paths (continuous joints unwrapped) are resampled to N points equally spaced in
            joint-space arc length; they are near-duplicates when the largest joint-space distance between matching
            points is at most options.distinctDistance. A near-duplicate replaces the kept one it matches when it is
            cheaper (metric length), else it is dropped. A distinct path is kept while fewer than K are; then it
            replaces the most expensive kept one that is not the final solution when it is cheaper (the final
            solution always replaces one).
            Not thread-safe: one object per run; call addCandidate() from the planner's thread (its
            intermediate-solution callback) and refine() after the solve. Making one draws no random numbers (the
            refiner is made in refine()), so a seeded solve is the same with or without it. */
        class CandidateRefinement
        {
        public:
            /** \brief For paths of \p si (a RealVectorStateSpace of \p robot's joints) under \p robot's metric.
                \throws ompl_kef::util::Exception on a null argument, a dimension mismatch or options out of range
                (naming the option). */
            CandidateRefinement(ompl::base::SpaceInformationPtr si, robots::RobotModelConstPtr robot,
                                const CandidateRefinementOptions &options = {});

            /** \brief Offers \p path (joint configurations, start to goal) from \p source; \p metricLength is its
                metric length when known (NaN: computed here). \return whether it is kept (new, or replacing a kept
                one). \throws ompl_kef::util::Exception "candidate path" when it has fewer than two states, a state
                of the wrong size or not finite. */
            bool addCandidate(const robots::JointPath &path, CandidateSource source,
                              double metricLength = std::numeric_limits<double>::quiet_NaN());

            /** \brief Offers the straight segment from \p start to \p goal when the motion validator accepts it.
                \return whether it is kept. \throws as addCandidate(). */
            bool addStraightLine(const Eigen::VectorXd &start, const Eigen::VectorXd &goal);

            /** \brief Offers the path the KEF planner would follow with \p field from \p start to \p goal (the shorter
                valid two-way gradient flow, else its blocked stretches bridged by RRT-Connect, at most \p repairTime
                seconds a bridge: pairwiseFlowCandidates() and followGeodesics() with the space information's
                checkers) when it reaches the goal. \return whether it is kept. \throws as addCandidate(). */
            bool addFieldFlow(const field::PairwiseEnergyField &field, const Eigen::VectorXd &start,
                              const Eigen::VectorXd &goal, double repairTime = 0.1);

            /** \brief Offers what a run ends with: the planner's final solution \p path (CandidateSource::FINAL), the
                straight segment from \p start to \p goal (addStraightLine()) and, with a \p field, its repaired flow
                (addFieldFlow()). \throws as addCandidate(). */
            void addFinalAndAlternatives(const robots::JointPath &path, const Eigen::VectorXd &start,
                                         const Eigen::VectorXd &goal, const field::PairwiseEnergyField *field);

            /** \brief Refines the kept candidates within options.timeLimit and sets \p best to the shortest refined
                path (unchanged when none was refined). First pass: each candidate in turn (the final solution first,
                then by initial metric length) is refined by MetricPathRefiner with an equal share of what is left of
                options.screenShare of the budget; the pass stops when the budget is spent. Second pass (two or more
                candidates): the best refined path is refined again, on its own points, with the rest of the budget.
                A candidate the refiner rejects (invalid, not finite) is reported with the refiner's error. */
            CandidateRefinementReport refine(robots::JointPath &best);

            /** \brief Whether \p a and \p b are distinct by the test above (continuous joints unwrapped). */
            bool distinct(const robots::JointPath &a, const robots::JointPath &b) const;

            /** \brief Number of kept candidates. */
            std::size_t size() const { return kept_.size(); }

            /** \brief Drops every candidate (for the next run). */
            void clear();

            /** \brief The options. */
            const CandidateRefinementOptions &options() const { return options_; }

        private:
            struct Candidate
            {
                robots::JointPath path;
                robots::JointPath resampled;
                CandidateReport report;
            };

            std::size_t nearestDuplicate(const robots::JointPath &resampled) const;
            bool refineOne(MetricPathRefiner &refiner, const Candidate &c, double share, CandidateReport &r,
                           robots::JointPath &path) const;
            void polish(double seconds, CandidateReport &r, robots::JointPath &path) const;
            std::vector<std::size_t> refinementOrder() const;
            bool distinctResampled(const robots::JointPath &a, const robots::JointPath &b) const;

            ompl::base::SpaceInformationPtr si_;
            robots::RobotModelConstPtr robot_;
            CandidateRefinementOptions options_;
            std::vector<Candidate> kept_;
            std::unique_ptr<robots::RobotData> data_;
            std::size_t offered_{0};
            std::size_t merged_{0};
        };

        /** \brief \p path (at least one point) resampled to \p n >= 2 points equally spaced in joint-space
            (Euclidean) arc length, end points kept. */
        robots::JointPath resampleByArcLength(const robots::JointPath &path, unsigned int n);
    }  // namespace planners
}  // namespace ompl_kef

#endif
