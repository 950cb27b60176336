/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_GOAL_CHOICE_H
#define OMPL_KEF_PLANNERS_GOAL_CHOICE_H

#include <ompl_kef/base/PoseIkSampler.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/PoseError.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief How a goal configuration is chosen among the collision-free IK solutions of a pose goal. */
        enum class GoalChoiceMode
        {
            /** \brief The first solution found. */
            FIRST,
            /** \brief The solution nearest to the start in joint space (continuous joints the short way round). */
            NEAREST,
            /** \brief The energy-aware goal flowed from the solutions (chooseEnergyAwareGoal()). */
            ENERGY
        };

        /** \brief The names of the modes, in the order of GoalChoiceMode: "first", "nearest", "energy". */
        std::vector<std::string> goalChoiceNames();

        /** \brief The name of \p mode (goalChoiceNames()). */
        std::string goalChoiceName(GoalChoiceMode mode);

        /** \brief The mode named \p name.
            \throws ompl_kef::util::Exception naming \p name and the known names when it is none of them. */
        GoalChoiceMode parseGoalChoice(const std::string &name);

        /** \brief Settings of choosePoseGoal(). */
        struct PoseGoalChoiceOptions
        {
            /** \brief How the goal is chosen. */
            GoalChoiceMode mode{GoalChoiceMode::NEAREST};
            /** \brief Distinct collision-free IK solutions NEAREST and ENERGY choose among (>= 1; FIRST takes 1). */
            std::size_t candidates{8};
            /** \brief IK solves per candidate wanted: the candidates are gathered within
                max(minSolves, solvesPerCandidate x candidates) solves ... */
            unsigned int solvesPerCandidate{4};
            /** \brief ... and the pose counts as unreachable when its first minSolves solves give no collision-free
                solution. */
            unsigned int minSolves{20};
            /** \brief Seed of the IK sampler's generator (the same seed repeats the choice). */
            std::uint64_t seed{1};
            /** \brief What the exception of an unreachable pose names, e.g. "--goal-pose". */
            std::string label{"pose goal"};
        };

        /** \brief The goal choosePoseGoal() chose. */
        struct PoseGoalChoice
        {
            /** \brief The configuration to plan to. */
            Eigen::VectorXd configuration;
            /** \brief Its pose error to the target (orientation 0 when only the position counts). */
            robots::PoseError error{};
            /** \brief The number of collision-free IK solutions the choice was made among. */
            std::size_t candidates{0};
            /** \brief Seconds the choice took (IK solves, and the flow and geodesics of ENERGY). */
            double time{0.0};
            /** \brief ENERGY: the metric length of the discrete geodesic from the start to the goal (0 otherwise). */
            double geodesicLength{0.0};
            /** \brief ENERGY: the geodesic length to each candidate's flowed configuration (+infinity where it was
                not computed); empty otherwise. */
            std::vector<double> candidateGeodesicLengths;
        };

        /** \brief The goal configuration of pose goal \p target for a motion from \p start: up to
            options.candidates distinct collision-free (\p validity) IK solutions from base::PoseIkSampler (seeded
            with options.seed, within max(minSolves, solvesPerCandidate x candidates) solves, none when the first
            minSolves give none), then the first of
            them (FIRST, which gathers one), the one nearest to \p start in joint space (NEAREST), or the
            configuration chooseEnergyAwareGoal() flows them to under \p field (ENERGY; null: the metric length of
            the straight segment), with the target's tolerances and free axis.
            \throws ompl_kef::util::Exception named options.label for a pose without a collision-free solution
            (saying whether solutions were refused by \p validity, and the best errors found), and what
            base::PoseIkSampler and chooseEnergyAwareGoal() throw. */
        PoseGoalChoice choosePoseGoal(const robots::RobotModelConstPtr &robot, const base::PoseTarget &target,
                                      const base::PoseIkSampler::Validity &validity, const Eigen::VectorXd &start,
                                      const field::PairwiseEnergyField *field, const PoseGoalChoiceOptions &options);
    }  // namespace planners
}  // namespace ompl_kef

#endif
