/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_STOCK_KINETIC_ENERGY_OBJECTIVE_H
#define OMPL_KEF_BASE_STOCK_KINETIC_ENERGY_OBJECTIVE_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/base/RobotDataPool.h>

namespace ompl_kef
{
    namespace base
    {
        OMPL_CLASS_FORWARD(StockKineticEnergyObjective);

        /** \brief A kinetic-energy objective written as a user of stock OMPL would write it: the baseline that shows
            what the metric objective gives without ompl_kef's heuristics and samplers.

            motionCost() is the metric length of the straight segment, the integral over t in [0, 1] of
            sqrt(dq^T M(q1 + t dq) dq) (Eq. (1) of the KEF paper on the segment), by the composite midpoint rule with
            points() evaluations of the mass matrix (second-order accurate: its error falls fourfold when the points
            double; KineticEnergyObjective's adaptive quadrature is the accurate value). Everything else is OMPL's
            default: stateCost() identity, no cost-to-go heuristic, motionCostHeuristic() identity, and
            allocInformedStateSampler() OMPL's RejectionInfSampler (which, with no heuristic, samples the whole
            space). No admissible bound, field heuristic or KineticEnergyInformedSampler is involved.

            The states are read as a RealVectorStateSpace's values, one per joint; continuous joints are not wrapped
            (a RealVectorStateSpace does not wrap them), so a RiemannianStateSpace whose robot has one is refused.
            Thread-safe (one RobotData per thread) and allocation-free after a thread's first call. */
        class StockKineticEnergyObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief Midpoint-rule points of a segment by default. */
            static constexpr unsigned int DEFAULT_POINTS = 4;

            /** \brief The objective of \p robot on \p si, whose state space is a RealVectorStateSpace of the robot's
                joints, with \p points midpoint-rule points a segment.
                \throws ompl_kef::util::Exception on a null robot, a space that is not a RealVectorStateSpace, of
                another dimension, a RiemannianStateSpace whose robot has a continuous joint, or 0 points. */
            StockKineticEnergyObjective(const ompl::base::SpaceInformationPtr &si, robots::RobotModelConstPtr robot,
                                        unsigned int points = DEFAULT_POINTS);

            /** \brief The objective on \p si, whose state space is a RiemannianStateSpace (its robot).
                \throws ompl_kef::util::Exception as above, or when the space is not a RiemannianStateSpace. */
            explicit StockKineticEnergyObjective(const ompl::base::SpaceInformationPtr &si,
                                                 unsigned int points = DEFAULT_POINTS);

            /** \brief Identity. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;

            /** \brief The midpoint-rule metric length of the straight segment from \p s1 to \p s2; +infinity for
                non-finite states. Never throws. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief The midpoint-rule points of a segment. */
            unsigned int points() const { return points_; }

            /** \brief The robot. */
            const robots::RobotModel &robot() const { return pool_.model(); }

        private:
            RobotDataPool pool_;
            unsigned int points_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
