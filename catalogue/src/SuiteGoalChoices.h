/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_SRC_SUITE_GOAL_CHOICES_H
#define OMPL_KEF_CATALOGUE_SRC_SUITE_GOAL_CHOICES_H

// Internal to the catalogue library: the goal configurations a suite run (SuiteRunner.cpp) chooses for the pose
// goals of its queries, and the properties their runs log.

#include <ompl/base/SpaceInformation.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/base/PoseIkSampler.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/planners/GoalChoice.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            /** The goal configuration chosen for one query's pose goal and one goal choice. */
            struct SuiteGoal
            {
                /** The goal choice's name (planners::goalChoiceNames()). */
                std::string choice;
                /** The pose goal as the IK sampler's target. */
                base::PoseTarget target;
                /** The goal configuration, its error, candidates and time. */
                planners::PoseGoalChoice chosen;
            };

            /** The distinct goal choices of \p configurations, in the order of their first configuration (empty
                ones, of configuration goals, left out). */
            std::vector<std::string> configurationGoalChoices(
                const std::vector<BenchmarkConfiguration> &configurations);

            /** The goal configuration of \p query (of suite \p suite, index \p index; it has a pose goal) for goal
                choice \p choice: planners::choosePoseGoal() with the validity checker of \p si (bounds included),
                \p candidates candidates, seeded with \p seed, under \p field for the energy choice (null: the
                straight segment's metric length).
                \throws ompl_kef::util::Exception naming the suite and query for an unknown link or a pose without a
                collision-free solution. */
            SuiteGoal chooseSuiteGoal(const BenchmarkSuite &suite, std::size_t index, const BenchmarkQuery &query,
                                      const std::string &choice, const ompl::base::SpaceInformationPtr &si,
                                      unsigned int candidates, std::uint64_t seed,
                                      const field::PairwiseEnergyField *field);

            /** Logs into \p run the goal properties of a run to \p goal (see runBenchmarkSuite()): goal choice,
                its time and candidates, the pose error of the final state of \p pdef's solution, and whether
                the pose is reached (\p validExact: the solution is exact and valid). */
            void recordPoseGoalProperties(const SuiteGoal &goal, const robots::RobotModel &robot,
                                          robots::RobotData &data, const ompl::base::ProblemDefinition &pdef,
                                          bool validExact, ompl::tools::Benchmark::RunProperties &run);
        }  // namespace suite_detail
    }      // namespace catalogue
}  // namespace ompl_kef

#endif
