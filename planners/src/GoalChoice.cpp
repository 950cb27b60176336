/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/planners/EnergyAwareGoal.h>
#include <ompl_kef/planners/GoalChoice.h>
#include <ompl_kef/robots/JointAngles.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            /** Joint-space distance, continuous joints the short way round. */
            double goalChoiceJointDistance(const robots::RobotModel &robot, const Eigen::VectorXd &a,
                                           const Eigen::VectorXd &b)
            {
                double sum = 0.0;
                for (Eigen::Index k = 0; k < a.size(); ++k)
                {
                    const double d =
                        robot.isContinuous(static_cast<unsigned int>(k)) ? robots::wrapToPi(b[k] - a[k]) : b[k] - a[k];
                    sum += d * d;
                }
                return std::sqrt(sum);
            }

            /** The configuration of \p found nearest to \p start (the first of equals). */
            Eigen::VectorXd nearestGoalCandidate(const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                                 const std::vector<Eigen::VectorXd> &found)
            {
                std::size_t best = 0;
                for (std::size_t i = 1; i < found.size(); ++i)
                {
                    if (goalChoiceJointDistance(robot, start, found[i]) <
                        goalChoiceJointDistance(robot, start, found[best]))
                    {
                        best = i;
                    }
                }
                return found[best];
            }

            /** The energy-aware goal among \p found (chooseEnergyAwareGoal()), into \p goal. */
            void chooseGoalByEnergy(const robots::RobotModel &robot, const base::PoseTarget &target,
                                    const Eigen::VectorXd &start, const std::vector<Eigen::VectorXd> &found,
                                    const field::PairwiseEnergyField *field,
                                    const base::PoseIkSampler::Validity &validity, PoseGoalChoice &goal)
            {
                EnergyAwareGoalOptions options;
                options.candidates = found.size();
                options.positionTolerance = target.ik.positionTolerance;
                options.orientationTolerance = target.ik.orientationTolerance;
                const EnergyAwareGoal chosen = chooseEnergyAwareGoal(
                    robot, target.link, target.pose, target.ik.freeAxis, start, found, field, validity, options);
                goal.configuration = chosen.goal;
                goal.error = chosen.poseError;
                goal.geodesicLength = chosen.geodesicLength;
                goal.candidateGeodesicLengths = chosen.candidateGeodesicLengths;
            }

            /** The exception of a pose without a collision-free solution, with the closest the solver came. */
            [[noreturn]] void throwUnreachablePose(const base::PoseIkSampler &sampler, const std::string &label)
            {
                const robots::IkResult &c = sampler.closest();
                const std::string best =
                    "best position error " + robots::formatDouble(c.positionError) + " m" +
                    (sampler.target().ik.positionOnly
                         ? std::string()
                         : ", orientation error " + robots::formatDouble(c.orientationError) + " rad");
                if (sampler.invalidSolutions() > 0)
                {
                    throw util::Exception(
                        label, "no collision-free inverse-kinematics solution in " + std::to_string(sampler.solves()) +
                                   " solves: the " + std::to_string(sampler.invalidSolutions()) +
                                   " solutions found are in collision or outside the bounds; " + best);
                }
                throw util::Exception(label, "not reached within the tolerances in " +
                                                 std::to_string(sampler.solves()) + " solves of up to " +
                                                 std::to_string(sampler.target().ik.maxRestarts) + " restarts each; " +
                                                 best);
            }
        }  // namespace

        std::vector<std::string> goalChoiceNames()
        {
            return {"first", "nearest", "energy"};
        }

        std::string goalChoiceName(GoalChoiceMode mode)
        {
            return goalChoiceNames()[static_cast<std::size_t>(mode)];
        }

        GoalChoiceMode parseGoalChoice(const std::string &name)
        {
            const std::vector<std::string> names = goalChoiceNames();
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end())
            {
                throw util::Exception("goal choice '" + name + "'",
                                      "is unknown; expected one of: " + names[0] + ", " + names[1] + ", " + names[2]);
            }
            return static_cast<GoalChoiceMode>(it - names.begin());
        }

        PoseGoalChoice choosePoseGoal(const robots::RobotModelConstPtr &robot, const base::PoseTarget &target,
                                      const base::PoseIkSampler::Validity &validity, const Eigen::VectorXd &start,
                                      const field::PairwiseEnergyField *field, const PoseGoalChoiceOptions &options)
        {
            if (options.candidates == 0)
            {
                throw util::Exception(options.label + " goal candidates", "0; expected at least 1");
            }
            const auto begin = std::chrono::steady_clock::now();
            const std::size_t count = options.mode == GoalChoiceMode::FIRST ? 1 : options.candidates;
            base::PoseIkSampler sampler(robot, target, validity, options.seed);
            const std::vector<Eigen::VectorXd> found = sampler.distinctSamples(
                count, std::max(options.minSolves, options.solvesPerCandidate * static_cast<unsigned int>(count)),
                options.minSolves);
            if (found.empty())
            {
                throwUnreachablePose(sampler, options.label);
            }
            PoseGoalChoice goal;
            goal.candidates = found.size();
            if (options.mode == GoalChoiceMode::ENERGY)
            {
                chooseGoalByEnergy(*robot, target, start, found, field, validity, goal);
            }
            else
            {
                goal.configuration = nearestGoalCandidate(*robot, start, found);
                const auto data = robot->createData();
                goal.error = base::poseTargetError(*robot, *data, target, goal.configuration);
            }
            goal.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            return goal;
        }
    }  // namespace planners
}  // namespace ompl_kef
