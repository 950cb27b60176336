/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "SuiteGoalChoices.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <limits>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            std::vector<std::string> configurationGoalChoices(const std::vector<BenchmarkConfiguration> &configurations)
            {
                std::vector<std::string> choices;
                for (const BenchmarkConfiguration &c : configurations)
                {
                    if (!c.goalChoice.empty() &&
                        std::find(choices.begin(), choices.end(), c.goalChoice) == choices.end())
                    {
                        choices.push_back(c.goalChoice);
                    }
                }
                return choices;
            }

            SuiteGoal chooseSuiteGoal(const BenchmarkSuite &suite, std::size_t index, const BenchmarkQuery &query,
                                      const std::string &choice, const ompl::base::SpaceInformationPtr &si,
                                      unsigned int candidates, std::uint64_t seed,
                                      const field::PairwiseEnergyField *field)
            {
                const std::string label =
                    "benchmark suite '" + suite.name + "' query " + std::to_string(index) + " pose goal";
                const BenchmarkPoseGoal &pose = query.poseGoal.value();
                SuiteGoal goal;
                goal.choice = choice;
                try
                {
                    goal.target.link = robots::linkIndexOrThrow(*suite.robot, pose.link);
                }
                catch (const util::Exception &e)
                {
                    throw util::Exception(label, e.what());
                }
                goal.target.pose = pose.pose;
                goal.target.ik.positionTolerance = pose.positionTolerance;
                goal.target.ik.orientationTolerance = pose.orientationTolerance;
                goal.target.ik.freeAxis = pose.freeAxis;
                planners::PoseGoalChoiceOptions options;
                options.mode = planners::parseGoalChoice(choice);
                options.candidates = candidates;
                options.seed = seed;
                options.label = label;
                const unsigned int n = suite.robot->dimension();
                ompl::base::ScopedState<> state(si->getStateSpace());
                const auto validity = [&](const Eigen::VectorXd &q)
                {
                    base::stateVector(state.get(), n) = q;
                    return si->satisfiesBounds(state.get()) && si->isValid(state.get());
                };
                goal.chosen = planners::choosePoseGoal(
                    suite.robot, goal.target, validity, query.start,
                    options.mode == planners::GoalChoiceMode::ENERGY ? field : nullptr, options);
                return goal;
            }

            void recordPoseGoalProperties(const SuiteGoal &goal, const robots::RobotModel &robot,
                                          robots::RobotData &data, const ompl::base::ProblemDefinition &pdef,
                                          bool validExact, ompl::tools::Benchmark::RunProperties &run)
            {
                run["goal choice INTEGER"] = std::to_string(static_cast<int>(planners::parseGoalChoice(goal.choice)));
                run["goal choice time REAL"] = robots::formatDouble(goal.chosen.time);
                run["goal candidates INTEGER"] = std::to_string(goal.chosen.candidates);
                const double nan = std::numeric_limits<double>::quiet_NaN();
                robots::PoseError error{nan, nan};
                const auto path =
                    pdef.hasSolution()
                        ? std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef.getSolutionPath())
                        : nullptr;
                if (path && path->getStateCount() > 0)
                {
                    const Eigen::VectorXd last =
                        base::stateVector(path->getState(path->getStateCount() - 1), robot.dimension());
                    error = base::poseTargetError(robot, data, goal.target, last);
                }
                run["goal pose position error REAL"] = robots::formatDouble(error.position);
                run["goal pose orientation error REAL"] = robots::formatDouble(error.orientation);
                const bool reached = validExact && path && base::withinPoseTolerances(error, goal.target);
                run["pose reached BOOLEAN"] = reached ? "1" : "0";
            }
        }  // namespace suite_detail

        bool hasPoseGoals(const BenchmarkSuite &suite)
        {
            return std::any_of(suite.queries.begin(), suite.queries.end(),
                               [](const BenchmarkQuery &q) { return q.poseGoal.has_value(); });
        }

        std::vector<BenchmarkConfiguration> suiteRunConfigurations(const BenchmarkSuite &suite,
                                                                   const BenchmarkSuiteOptions &options,
                                                                   std::vector<std::string> &skipped)
        {
            if (options.refineCandidates == 0)
            {
                throw util::Exception("refine candidates", "0; expected at least 1 (1: the solution alone)");
            }
            std::vector<BenchmarkConfiguration> configurations = benchmarkConfigurations(suite, options, skipped);
            for (auto it = options.goalChoices.begin(); it != options.goalChoices.end(); ++it)
            {
                planners::parseGoalChoice(*it);  // an unknown one is refused on every suite
                if (std::find(options.goalChoices.begin(), it, *it) != it)
                {
                    throw util::Exception("goal choice '" + *it + "'", "is given twice; expected each once");
                }
            }
            if (!hasPoseGoals(suite))
            {
                return configurations;
            }
            if (!std::all_of(suite.queries.begin(), suite.queries.end(),
                             [](const BenchmarkQuery &q) { return q.poseGoal.has_value(); }))
            {
                throw util::Exception("benchmark suite '" + suite.name + "'",
                                      "mixes pose goals and goal configurations; expected one kind for all queries");
            }
            if (options.goalCandidates == 0)
            {
                throw util::Exception("goal candidates", "0; expected at least 1");
            }
            if (options.goalChoices.empty())
            {
                throw util::Exception("goal choices of benchmark suite '" + suite.name + "'",
                                      "none given; expected some of: " + joinedNames(planners::goalChoiceNames()));
            }
            std::vector<BenchmarkConfiguration> expanded;
            for (const std::string &choice : options.goalChoices)
            {
                for (BenchmarkConfiguration c : configurations)
                {
                    c.goalChoice = choice;
                    expanded.push_back(c);
                }
            }
            return expanded;
        }
    }  // namespace catalogue
}  // namespace ompl_kef
