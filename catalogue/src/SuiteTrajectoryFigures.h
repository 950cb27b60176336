/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_SRC_SUITE_TRAJECTORY_FIGURES_H
#define OMPL_KEF_CATALOGUE_SRC_SUITE_TRAJECTORY_FIGURES_H

// Internal to the catalogue library: the energy figures in joules and torques that a suite run (SuiteRunner.cpp)
// logs for every valid run, each path timed at constant energy over a duration common to the query.

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <cstddef>
#include <string>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            /** \brief Samples of each timed path: the time law is sampled at TRAJECTORY_SAMPLES / T Hz, so that a
                trajectory of any duration T has TRAJECTORY_SAMPLES + 1 samples. */
            constexpr double TRAJECTORY_SAMPLES = 1000.0;

            /** \brief The velocity (rad/s, m/s for a prismatic joint) that the common duration gives a joint
                without a finite velocity limit. */
            constexpr double DEFAULT_JOINT_SPEED = 1.0;

            /** \brief The trajectory figures of a suite's runs. Each query gets one common duration T, the same for
                every planner and run (commonDuration()): the time-optimal duration (TOPP-RA, rest to rest, standard
                gravity) of the straight joint-space segment start -> goal under the robot's shipped limits, the
                obstacles ignored; a joint without a finite velocity limit counts DEFAULT_JOINT_SPEED. Each run's
                path is then timed by trajectory::PathTimer (continuous joints unwrapped, a spline through its
                states) at constant kinetic energy over T, whatever limits that breaks (refuseShortDuration false),
                and sampled (TRAJECTORY_SAMPLES) under gravity; record() logs its figures, those without gravity
                included. Not thread-safe (it counts the paths it could not time); one per suite run. */
            class SuiteTrajectoryFigures
            {
            public:
                /** \brief Figures of \p robot's paths under \p limits (velocity, acceleration, effort; +infinity:
                    none). */
                SuiteTrajectoryFigures(robots::RobotModelConstPtr robot, robots::JointLimits limits);

                /** \brief The common duration of the query \p start -> \p goal (see the class), or NaN with the
                    reason in \p why when there is none (a gravity torque beyond an effort limit, a mass matrix
                    that is not positive definite, start = goal). */
                double commonDuration(const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                                      std::string &why) const;

                /** \brief Logs into \p run "trajectory duration REAL" (\p duration, s) and the figures of \p path
                    timed at constant energy over \p duration, each property named \p prefix + its name: "action
                    REAL" (J s), "work J REAL", "work no gravity J
                    REAL" (integral of sum_i |tau_i qd_i| dt with the torques of gravity and without), "torque rms
                    REAL", "torque rms no gravity REAL" (N m), and "peak torque ratio REAL" (the largest |tau_j| /
                    tau_max_j, with gravity) where the robot has an effort limit. When the path cannot be timed
                    (fewer than two distinct states, a non-finite figure), it logs nothing, counts a failure and
                    returns false with the reason in \p why. */
                bool record(const robots::JointPath &path, double duration, const std::string &prefix,
                            ompl::tools::Benchmark::RunProperties &run, std::string &why);

                /** \brief The number of record() calls that logged nothing. */
                std::size_t failures() const { return failures_; }

            private:
                robots::RobotModelConstPtr robot_;
                robots::JointLimits limits_;
                /** limits_ with DEFAULT_JOINT_SPEED where a joint has no finite velocity limit. */
                robots::JointLimits durationLimits_;
                bool hasEffortLimit_{false};
                std::size_t failures_{0};
            };
        }  // namespace suite_detail
    }      // namespace catalogue
}  // namespace ompl_kef

#endif
