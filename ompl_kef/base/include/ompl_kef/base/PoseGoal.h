/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_POSE_GOAL_H
#define OMPL_KEF_BASE_POSE_GOAL_H

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl_kef/base/JointStateMap.h>
#include <ompl_kef/base/PoseIkSampler.h>
#include <ompl_kef/util/PerThread.h>

#include <memory>

namespace ompl_kef
{
    namespace base
    {
        /** \brief How many goal samples a PoseGoal draws, and with what effort. */
        struct PoseGoalOptions
        {
            /** \brief The sampling thread stops once the goal holds this many states (added ones included), >= 1. */
            unsigned int maxSamples{16};
            /** \brief ... or after this many inverse-kinematics solves in all (an unreachable or blocked pose), >= 1.
             */
            unsigned int maxSolves{2000};
            /** \brief Seed of the sampling thread's generator. */
            std::uint64_t seed{1};
        };

        OMPL_CLASS_FORWARD(PoseGoal);

        /** \brief A goal region of the configurations that put one link at a pose, for every OMPL planner that
            plans to a GoalSampleableRegion. Its samples are collision-free inverse-kinematics solutions
            (PoseIkSampler: robots::solveInverseKinematics() from random starts, written through the JointStateMap
            and accepted when si->isValid()), drawn lazily by GoalLazySamples' own thread (one RobotData and one
            generator for it) until options.maxSamples states or options.maxSolves solves. addConfiguration()
            seeds it with given configurations (a goal choice's).

            distanceGoal() is the pose error, position (m) plus orientation (rad); isSatisfied() asks for each
            within its tolerance (the orientation's only where it counts), and the region's threshold is the sum
            of the tolerances. Both are allocation-free and thread-safe (a RobotData per calling thread).
            ompl_kef's objectives take the nearest goal sample as their cost-to-go, as for any GoalStates. */
        class PoseGoal : public ompl::base::GoalLazySamples
        {
        public:
            /** \brief The region of \p target for \p robot's joints in \p si's states, read and written through
                \p map (null: defaultJointStateMap()); the sampling thread starts now when \p autoStart (it waits
                for \p si to be set up), else at startSampling().
                \throws ompl_kef::util::Exception for a null robot, a map that cannot write states or of another
                dimension, options out of range, or a target that PoseIkSampler refuses. */
            PoseGoal(const ompl::base::SpaceInformationPtr &si, robots::RobotModelConstPtr robot,
                     const PoseTarget &target, const PoseGoalOptions &options = PoseGoalOptions(),
                     JointStateMapPtr map = nullptr, bool autoStart = true);

            /** \brief Stops the sampling thread before the members it uses go. */
            ~PoseGoal() override;

            /** \brief Position error (m) plus orientation error (rad) of the link at \p st. */
            double distanceGoal(const ompl::base::State *st) const override;

            /** \brief Whether both errors of \p st are within their tolerances; \p distance gets distanceGoal(). */
            bool isSatisfied(const ompl::base::State *st, double *distance) const override;

            /** \brief isSatisfied(st, nullptr). */
            bool isSatisfied(const ompl::base::State *st) const override { return isSatisfied(st, nullptr); }

            /** \brief The pose error of the link at \p st. */
            robots::PoseError poseError(const ompl::base::State *st) const;

            /** \brief Adds \p q (the robot's joints) as a goal state, as GoalStates::addState() does (no check: the
                caller vouches that it reaches the pose and is valid).
                \throws ompl_kef::util::Exception on a q of the wrong size. */
            void addConfiguration(const Eigen::VectorXd &q);

            /** \brief The target. */
            const PoseTarget &target() const { return target_; }

            /** \brief The robot. */
            const robots::RobotModelConstPtr &robot() const { return robot_; }

            /** \brief Solves the sampling thread has made so far (reading it while the thread runs is a race:
                call after stopSampling() or once isSampling() is false). */
            unsigned int solves() const { return sampler_->solves(); }

        private:
            struct Workspace
            {
                std::unique_ptr<robots::RobotData> data;
                Eigen::VectorXd q;
            };

            /** The sampling thread's function: the next collision-free solution into \p st. */
            bool sampleState(ompl::base::State *st);

            robots::RobotModelConstPtr robot_;
            JointStateMapPtr map_;
            PoseTarget target_;
            PoseGoalOptions options_;
            util::PerThread<Workspace> workspaces_;
            // The sampling thread's own: its solver, its scratch state for validity, a sampler for the rest of a
            // state whose joints are not the whole of it.
            std::unique_ptr<PoseIkSampler> sampler_;
            ompl::base::State *scratch_{nullptr};
            ompl::base::StateSamplerPtr restSampler_;
            Eigen::VectorXd sampled_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
