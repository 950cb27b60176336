/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef KEF_PLAN_GOAL_H
#define KEF_PLAN_GOAL_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/PoseGoal.h>
#include <ompl_kef/base/PoseIkSampler.h>
#include <ompl_kef/field/KineticEnergyField.h>

#include <functional>
#include <string>
#include <vector>

#include "ArgParser.h"
#include "Report.h"

namespace kef
{
    /** \brief The goal options of `kef plan`: --goal Q, or --goal-pose and the options that say how a
        configuration is chosen among its inverse-kinematics solutions. */
    std::vector<OptionSpec> planGoalOptionSpecs();

    /** \brief The goal options as read before the robot is loaded. */
    struct PlanGoalOptions
    {
        /** \brief Whether the goal is a pose (--goal-pose) rather than a configuration (--goal). */
        bool fromPose{false};
        /** \brief --goal-pose: position, and orientation unless only the position counts. */
        ompl_kef::robots::LinkPose pose;
        /** \brief Tolerances, free axis, position only (3 numbers). */
        ompl_kef::robots::IkOptions ik;
        /** \brief first, nearest, energy or region. */
        std::string choice;
        /** \brief How many distinct solutions nearest and energy choose among, or region's goal samples. */
        unsigned int candidates{0};
    };

    /** \brief Reads and checks the goal options: exactly one of --goal and --goal-pose, 3 or 7 numbers, a
        quaternion near unit norm, a known --free-axis and --goal-choice, and no goal-pose option without
        --goal-pose (nor an orientation option, nor energy, with a position-only pose).
        \throws UsageError naming the option. */
    PlanGoalOptions readPlanGoalOptions(const ParsedArgs &args);

    /** \brief The goal configuration of a plan and, for a pose goal, how it was chosen. */
    struct PlanGoal
    {
        /** \brief The configuration to plan to. */
        Eigen::VectorXd configuration;
        /** \brief Whether it was chosen for --goal-pose. */
        bool fromPose{false};
        /** \brief The goal link's name. */
        std::string link;
        /** \brief Its pose error at the configuration (orientation 0 when only the position counts). */
        ompl_kef::robots::PoseError error;
        /** \brief first, nearest, energy or region. */
        std::string choice;
        /** \brief region: the planner's goal is the pose itself (target), and configuration, error, candidates
            and time are those of the solution's final state, once completeRegionGoal() has run. */
        bool region{false};
        ompl_kef::base::PoseTarget target;
        /** \brief The number of collision-free IK solutions the choice was made among (region: the goal samples
            drawn). */
        std::size_t candidates{0};
        /** \brief Seconds the choice took (IK solves, and the flow and geodesics of energy). */
        double time{0.0};
        /** \brief energy: the metric length of the discrete geodesic from the start to the goal, and to each
            candidate's flowed configuration (+infinity where it was not computed). */
        double geodesicLength{0.0};
        std::vector<double> candidateGeodesicLengths;
    };

    /** \brief The goal of the options: --goal as given, or the configuration chosen among the collision-free
        (\p validity) IK solutions of --goal-pose for the link of --goal-link (else --tip, else the robot's tool
        link, else its last link), from the generator of --seed: the first one found, the one nearest to
        \p start in joint space among --goal-candidates distinct ones, or (energy) the configuration that
        planners::chooseEnergyAwareGoal() flows them to, under \p field (null: the metric length of the straight
        segment); for region no configuration (the target only: makeRegionGoal()).
        \throws UsageError for an unknown link, and ompl_kef::util::Exception "--goal-pose: ..." for a pose
        without a collision-free solution (with the best errors found). */
    PlanGoal planGoalFromArgs(const ParsedArgs &args, const PlanGoalOptions &options,
                              const ompl_kef::robots::RobotModelConstPtr &robot,
                              const std::function<bool(const Eigen::VectorXd &)> &validity,
                              const Eigen::VectorXd &start, const ompl_kef::field::PairwiseEnergyField *field);

    /** \brief region: the goal region of \p goal's target on \p si (whose validity checker is set), up to
        \p samples collision-free IK solutions drawn by its own thread from the generator of \p seed (0: a random
        seed), from when \p si is set up. */
    ompl_kef::base::PoseGoalPtr makeRegionGoal(const ompl::base::SpaceInformationPtr &si,
                                               const ompl_kef::robots::RobotModelConstPtr &robot, const PlanGoal &goal,
                                               unsigned int samples, unsigned int seed);

    /** \brief Waits until \p region holds \p samples samples or its sampling ends, at most \p seconds, so that a
        seeded plan starts from the same goal samples whatever the machine's speed. \return the seconds waited.
        \throws ompl_kef::util::Exception "--goal-pose: ..." when no sample came. */
    double waitForRegionSamples(const ompl_kef::base::PoseGoal &region, unsigned int samples, double seconds);

    /** \brief region: \p goal's configuration, pose error and candidates from the solution's final state
        \p reached (empty without a solution: an empty configuration and NaN errors) and the samples \p region
        drew; \p time is the wait for its samples. */
    void completeRegionGoal(const ompl_kef::base::PoseGoal &region, const Eigen::VectorXd &reached, double time,
                            PlanGoal &goal);

    /** \brief For a pose goal: the JSON keys goal_configuration, goal_pose_error {position, orientation},
        goal_choice, goal_candidates, goal_time_s (and for energy goal_geodesic_length and
        goal_candidate_geodesic_lengths), and the table's rows. Nothing for --goal. */
    void addPlanGoalReport(const PlanGoal &goal, Report &report);
}  // namespace kef

#endif
