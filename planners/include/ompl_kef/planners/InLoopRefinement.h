/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_IN_LOOP_REFINEMENT_H
#define OMPL_KEF_PLANNERS_IN_LOOP_REFINEMENT_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/robots/MetricLength.h>

#include <chrono>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Options of InLoopRefinement. */
        struct InLoopRefinementOptions
        {
            /** \brief The largest share of the run's time so far spent refining, (0, 1). */
            double timeShare{0.2};
            /** \brief No refinement is started with less budget than this (seconds, > 0). */
            double minimumTime{0.005};
            /** \brief Joint-space spacing (rad) of the refined path's states fed back as seeds (> 0). */
            double seedSpacing{0.1};
            /** \brief The run's time limit (seconds from start(); 0: none): a refinement ends by then, since the
                planner cannot stop inside its intermediate-solution callback. */
            double runTime{0.0};
        };

        /** \brief Refinement inside an anytime planner's run: each new best solution (from the problem's
            intermediate-solution callback) is refined by a MetricPathRefiner for at most the budget left of
            options.timeShare of the run's time so far, and the refined path, densified (densifiedPath()), is
            appended to the field heuristic's seed states (base::FieldHeuristic::addSeedStates()), which the
            kinetic-energy informed sampler returns next: the planner's graph gets the locally optimal path's states
            instead of restarting from its polylines. Call start() when the run starts and onSolution() from the
            planner's thread (its intermediate-solution callback); one object per run, not thread-safe. */
        class InLoopRefinement
        {
        public:
            /** \brief For runs on \p si of \p robot whose objective reads \p heuristic.
                \throws ompl_kef::util::Exception on a null argument or options out of range, or from
                MetricPathRefiner. */
            InLoopRefinement(const ompl::base::SpaceInformationPtr &si, const robots::RobotModelConstPtr &robot,
                             base::FieldHeuristicPtr heuristic, const InLoopRefinementOptions &options = {});

            /** \brief Starts the run's clock and the time spent at 0, and gives the heuristic back the seed states it
                had when this object was made (those of earlier runs' refinements dropped). */
            void start();

            /** \brief A new solution \p path (joint configurations, start to goal) of metric length \p length:
                refined when it is better than every solution seen so far and the budget allows. */
            void onSolution(const robots::JointPath &path, double length);

            /** \brief Seconds spent refining since start(). */
            double refineSeconds() const { return spent_; }

            /** \brief Refinements done since start(). */
            unsigned int refinements() const { return refinements_; }

            /** \brief The shortest refined metric length since start() (+infinity: none). */
            double bestRefinedLength() const { return bestRefined_; }

        private:
            MetricPathRefiner refiner_;
            base::FieldHeuristicPtr heuristic_;
            std::vector<Eigen::VectorXd> initialSeeds_;
            InLoopRefinementOptions options_;
            std::chrono::steady_clock::time_point start_;
            double spent_{0.0};
            unsigned int refinements_{0};
            double best_{0.0};
            double bestRefined_{0.0};
        };
    }  // namespace planners
}  // namespace ompl_kef

#endif
