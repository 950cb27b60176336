/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_STOCK_PATH_LENGTH_OBJECTIVE_H
#define OMPL_KEF_BASE_STOCK_PATH_LENGTH_OBJECTIVE_H

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(StockPathLengthObjective);

        /** \brief OMPL's own ompl::base::PathLengthOptimizationObjective as a user of stock OMPL has it on an
            ompl::base::RealVectorStateSpace of the joints: the baseline that shows what planning gives without
            ompl_kef.

            On a plain RealVectorStateSpace OMPL's objective measures si->distance(), the Euclidean joint length; on
            a RiemannianStateSpace (a RealVectorStateSpace whose distance() is the metric length) it would measure
            the metric length instead. This class is OMPL's objective with the distance pinned to
            RealVectorStateSpace's own (a qualified call, not the override), so that on either space every method
            returns what PathLengthOptimizationObjective returns on a plain RealVectorStateSpace with the same
            bounds:
            - motionCost() and motionCostHeuristic() (OMPL's: the motion cost): |q2 - q1|;
            - costToGo() (OMPL's goalRegionCostToGo): max(0, |q - goal| - threshold) to a GoalState, the nearest of a
              GoalStates' states; a goal region's own distanceGoal() for other goals;
            - allocInformedStateSampler() (OMPL's): PathLengthDirectInfSampler, direct sampling of the Euclidean
              prolate hyperspheroid;
            - stateCost() identity.
            Unlike OMPL's, a non-finite state costs +infinity (not NaN). Continuous joints are not wrapped (a
            RealVectorStateSpace does not wrap them), so the constructor refuses a RiemannianStateSpace whose robot
            has one. What stays ompl_kef's on a RiemannianStateSpace is the space itself: the planners' nearest
            neighbours and ranges are measured by its distance(). */
        class StockPathLengthObjective : public ompl::base::PathLengthOptimizationObjective
        {
        public:
            /** \brief The objective on \p si.
                \throws ompl_kef::util::Exception when the state space is not a RealVectorStateSpace, or is a
                RiemannianStateSpace whose robot has a continuous joint. */
            explicit StockPathLengthObjective(const ompl::base::SpaceInformationPtr &si);

            /** \brief The Euclidean joint distance |s2 - s1| (RealVectorStateSpace::distance()); +infinity for
                non-finite states. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief OMPL's goalRegionCostToGo with the distance of motionCost() (see the class). */
            ompl::base::Cost stockCostToGo(const ompl::base::State *state, const ompl::base::Goal *goal) const;

        private:
            const ompl::base::RealVectorStateSpace *space_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
