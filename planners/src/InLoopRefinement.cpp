/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl_kef/planners/InLoopRefinement.h>
#include <ompl_kef/planners/NeuralGuide.h>
#include <ompl_kef/util/Checks.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            const base::FieldHeuristicPtr &checkedHeuristic(const base::FieldHeuristicPtr &heuristic,
                                                            const InLoopRefinementOptions &options)
            {
                if (!heuristic)
                {
                    throw util::Exception("in-loop refinement", "null field heuristic; expected one");
                }
                if (!(options.timeShare > 0.0 && options.timeShare < 1.0))
                {
                    throw util::Exception("in-loop refinement time share",
                                          std::to_string(options.timeShare) + "; expected (0, 1)");
                }
                util::requirePositiveFinite(options.minimumTime, "in-loop refinement minimum time", "seconds > 0");
                util::requirePositiveFinite(options.runTime, "in-loop refinement run time", "seconds >= 0", true);
                util::requirePositiveFinite(options.seedSpacing, "in-loop refinement seed spacing",
                                            "a finite value > 0");
                return heuristic;
            }
        }  // namespace

        InLoopRefinement::InLoopRefinement(const ompl::base::SpaceInformationPtr &si,
                                           const robots::RobotModelConstPtr &robot, base::FieldHeuristicPtr heuristic,
                                           const InLoopRefinementOptions &options)
            : refiner_(si, robot),
              heuristic_(checkedHeuristic(heuristic, options)),
              initialSeeds_(heuristic_->seedStates()),
              options_(options)
        {
            start();
        }

        void InLoopRefinement::start()
        {
            start_ = std::chrono::steady_clock::now();
            spent_ = 0.0;
            refinements_ = 0;
            best_ = std::numeric_limits<double>::infinity();
            bestRefined_ = std::numeric_limits<double>::infinity();
            heuristic_->setSeedStates(initialSeeds_);
        }

        void InLoopRefinement::onSolution(const robots::JointPath &path, double length)
        {
            if (!(length < best_) || path.size() < 2)
            {
                return;
            }
            best_ = length;
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
            double budget = options_.timeShare * elapsed - spent_;
            if (options_.runTime > 0.0)
            {
                budget = std::min(budget, options_.runTime - elapsed);
            }
            if (budget < options_.minimumTime)
            {
                return;
            }
            refiner_.options().timeLimit = budget;
            robots::JointPath refined = path;
            try
            {
                const MetricPathRefinerReport report = refiner_.refine(refined);
                spent_ += report.time;
                ++refinements_;
                if (report.metricLength < bestRefined_)
                {
                    bestRefined_ = report.metricLength;
                }
            }
            catch (const util::Exception &e)
            {
                OMPL_WARN("in-loop refinement: solution not refined (%s)", e.what());
                return;
            }
            heuristic_->addSeedStates(densifiedPath(refined, options_.seedSpacing));
        }
    }  // namespace planners
}  // namespace ompl_kef
