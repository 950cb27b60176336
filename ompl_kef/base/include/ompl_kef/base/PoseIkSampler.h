/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_POSE_IK_SAMPLER_H
#define OMPL_KEF_BASE_POSE_IK_SAMPLER_H

#include <ompl_kef/robots/InverseKinematics.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace ompl_kef
{
    namespace base
    {
        /** \brief Where one link must be: its pose, and the solver settings that say when it is there (tolerances,
            free axis, position only) and how hard to try (iterations and restarts of one solve). */
        struct PoseTarget
        {
            /** \brief The link, an index of the model's linkNames(). */
            int link{-1};
            /** \brief Its world pose (the orientation is ignored with ik.positionOnly). */
            robots::LinkPose pose;
            /** \brief Tolerances, free axis, position only, and the effort of one solve. */
            robots::IkOptions ik;
        };

        /** \brief The error of the pose of \p target's link at \p q to \p target: position (m) and orientation
            (rad, with its free axis; 0 when only the position counts). Allocation-free; \p data is the calling
            thread's. */
        robots::PoseError poseTargetError(const robots::RobotModel &model, robots::RobotData &data,
                                          const PoseTarget &target, const Eigen::Ref<const Eigen::VectorXd> &q);

        /** \brief Whether \p error is within both tolerances of \p target (the orientation's only where it counts).
         */
        bool withinPoseTolerances(const robots::PoseError &error, const PoseTarget &target);

        /** \brief Collision-free inverse-kinematics solutions of one pose target, one solve after the other: each
            solve is robots::solveInverseKinematics() from a random start (restarts included), and a solution
            counts when \p validity accepts it. Not thread-safe: one sampler per thread (it owns its RobotData and
            its generator, seeded, so a seed repeats its solutions). */
        class PoseIkSampler
        {
        public:
            /** \brief "Is q valid" (bounds, collisions); empty: every solution is. */
            using Validity = std::function<bool(const Eigen::VectorXd &)>;

            /** \brief A sampler of \p target's solutions on \p robot (not null).
                \throws ompl_kef::util::Exception for a null robot, a link out of range, a pose that
                robots::makeLinkPose() refuses or solver options out of range (what solveInverseKinematics() would
                say). */
            PoseIkSampler(robots::RobotModelConstPtr robot, PoseTarget target, Validity validity, std::uint64_t seed);

            /** \brief Up to \p solves solves until one gives a valid solution, written into \p q.
                \return whether one did. */
            bool sample(Eigen::VectorXd &q, unsigned int solves);

            /** \brief Up to \p count valid solutions, pairwise at least DISTINCT_SOLUTION apart (largest joint
                difference), within \p solves solves in all, none when the first \p firstWithin solves give no
                valid solution (an unreachable pose costs firstWithin solves, not \p solves); in the order found. */
            std::vector<Eigen::VectorXd> distinctSamples(std::size_t count, unsigned int solves,
                                                         unsigned int firstWithin);

            /** \brief The solve result of least error so far, solved or not (its q is the configuration): what an
                unreachable target came closest to. Unset (q empty) before the first solve. */
            const robots::IkResult &closest() const { return closest_; }

            /** \brief Solves made so far. */
            unsigned int solves() const { return solves_; }

            /** \brief Solutions that \p validity refused so far. */
            unsigned int invalidSolutions() const { return invalid_; }

            /** \brief The target. */
            const PoseTarget &target() const { return target_; }

            /** \brief Two solutions closer than this in every joint (rad or m) count as one. */
            static constexpr double DISTINCT_SOLUTION = 1e-3;

        private:
            void keepClosest(const robots::IkResult &r);

            robots::RobotModelConstPtr robot_;
            PoseTarget target_;
            Validity validity_;
            std::unique_ptr<robots::RobotData> data_;
            std::mt19937_64 rng_;
            robots::IkResult closest_;
            double closestScore_;
            unsigned int solves_{0};
            unsigned int invalid_{0};
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
