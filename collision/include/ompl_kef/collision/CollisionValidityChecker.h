/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_COLLISION_COLLISION_VALIDITY_CHECKER_H
#define OMPL_KEF_COLLISION_COLLISION_VALIDITY_CHECKER_H

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/util/PerThread.h>

namespace ompl_kef
{
    namespace collision
    {
        OMPL_CLASS_FORWARD(CollisionValidityChecker);
        OMPL_CLASS_FORWARD(CollisionMotionValidator);

        /** \brief OMPL state validity: within the joint bounds, finite, and collision-free (C-space obstacles,
            scene, self-collision). Thread-safe: each planning thread uses its own CollisionData, so one checker
            serves ParallelPlan, CForest and Benchmark threads. States are real vectors (RealVectorStateSpace or
            ompl_kef's RiemannianStateSpace) with the robot's dimension. */
        class CollisionValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            /** \throws ompl_kef::util::Exception when the state space's dimension differs from the robot's. */
            CollisionValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                     std::shared_ptr<const CollisionChecker> checker);

            // OMPL's isValid(state, dist, validState, validStateAvailable) stays visible beside the overloads here.
            using ompl::base::StateValidityChecker::isValid;

            bool isValid(const ompl::base::State *state) const override;

            /** \brief Validity and, in \p dist, the clearance (CollisionChecker::clearance(), metres). */
            bool isValid(const ompl::base::State *state, double &dist) const override;

            /** \brief The workspace clearance of \p state (CollisionChecker::clearance(), metres). */
            double clearance(const ompl::base::State *state) const override;

            /** \brief Whether the joint vector \p q is valid (bounds, finite, collision-free). */
            bool isValid(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief What makes \p q invalid (Kind::NONE when valid; INVALID for a bound or NaN). */
            CollisionReport report(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief The collision checker. */
            const std::shared_ptr<const CollisionChecker> &checker() const { return checker_; }

        private:
            std::shared_ptr<const CollisionChecker> checker_;
            util::PerThread<CollisionData> data_;
        };

        /** \brief OMPL motion validation of a straight joint-space segment, at a resolution that bounds how far
            any point of the robot moves between two checked states: with reach_k from
            CollisionChecker::jointReach(), a step dq moves no point further than sum_k |dq_k| reach_k, so
            ceil(that / maxStep) checks leave no gap wider than maxStep (default 1 cm). Thread-safe. */
        class CollisionMotionValidator : public ompl::base::MotionValidator
        {
        public:
            /** \param[in] maxStep the largest workspace distance any point of the robot moves between two
                checks (m), > 0. */
            CollisionMotionValidator(const ompl::base::SpaceInformationPtr &si, CollisionValidityCheckerPtr validity,
                                     double maxStep = 0.01);

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

            /** \brief Number of intermediate steps for the segment a -> b (at least 1). */
            unsigned int steps(const Eigen::Ref<const Eigen::VectorXd> &a,
                               const Eigen::Ref<const Eigen::VectorXd> &b) const;

            /** \brief The resolution (m). */
            double maxStep() const { return maxStep_; }

        private:
            CollisionValidityCheckerPtr validity_;
            double maxStep_;
        };
    }  // namespace collision
}  // namespace ompl_kef

#endif
