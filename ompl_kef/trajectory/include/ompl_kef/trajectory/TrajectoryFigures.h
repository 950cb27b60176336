/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TRAJECTORY_TRAJECTORY_FIGURES_H
#define OMPL_KEF_TRAJECTORY_TRAJECTORY_FIGURES_H

#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/trajectory/Trajectory.h>

namespace ompl_kef
{
    namespace trajectory
    {
        /** \brief The energy figures of a sampled trajectory. Integrals over time use the trapezoid rule on the
            samples; the kinetic energy is T(t) = 1/2 qd^T M(q) qd. SI units (s, J, J s, N m). */
        struct TrajectoryFigures
        {
            /** \brief Duration (s). */
            double duration{0.0};
            /** \brief Action: the integral of T dt (J s). */
            double action{0.0};
            /** \brief Peak and mean (action / duration) kinetic energy (J). */
            double kineticEnergyMax{0.0}, kineticEnergyMean{0.0};
            /** \brief Mechanical work, the integral of sum_i |tau_i qd_i| dt (J), with the trajectory's torques
                (its gravity) and with the gravity torque g(q) taken out. */
            double work{0.0}, workNoGravity{0.0};
            /** \brief RMS torque sqrt(integral of |tau|^2 dt / duration) (N m), with the trajectory's torques and
                with the gravity torque g(q) taken out. */
            double torqueRms{0.0}, torqueRmsNoGravity{0.0};
            /** \brief Peak over joints and samples of |qd_j| / v_j, |qdd_j| / a_j and |tau_j| / tau_max_j (0 where
                every such limit is +infinity). */
            double peakVelocityRatio{0.0}, peakAccelerationRatio{0.0}, peakTorqueRatio{0.0};
            /** \brief All three peak ratios at most 1 + 1e-3, and every position within the position bounds
                (withinPositionBounds). */
            bool limitsRespected{true};
            /** \brief Every position within the position bounds of the limits (1e-9 slack). */
            bool withinPositionBounds{true};
        };

        /** \brief The figures of \p trajectory for \p model under \p limits (see TrajectoryFigures).
            \throws ompl_kef::util::Exception when the trajectory's sizes do not match each other or the model, or
            as trajectory::checkJointLimits(). */
        TrajectoryFigures computeTrajectoryFigures(const Trajectory &trajectory, const robots::RobotModel &model,
                                                   const robots::JointLimits &limits);

        /** \brief Relative slack of TrajectoryFigures::limitsRespected. */
        constexpr double LIMIT_TOLERANCE = 1e-3;
    }  // namespace trajectory
}  // namespace ompl_kef

#endif
