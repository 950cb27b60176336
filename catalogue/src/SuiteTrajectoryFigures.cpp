/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "SuiteTrajectoryFigures.h"

#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/trajectory/PathTimer.h>
#include <ompl_kef/trajectory/SmoothPath.h>
#include <ompl_kef/trajectory/TimeOptimal.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <limits>
#include <utility>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            namespace
            {
                /** \p limits with \p speed as the velocity limit of every joint that has no finite one. */
                robots::JointLimits withDefaultSpeed(robots::JointLimits limits, double speed)
                {
                    for (Eigen::Index j = 0; j < limits.velocity.size(); ++j)
                    {
                        if (!std::isfinite(limits.velocity[j]))
                        {
                            limits.velocity[j] = speed;
                        }
                    }
                    return limits;
                }

                /** Whether every figure that record() logs is finite. */
                bool finiteFigures(const trajectory::TrajectoryFigures &f)
                {
                    return std::isfinite(f.action) && std::isfinite(f.work) && std::isfinite(f.workNoGravity) &&
                           std::isfinite(f.torqueRms) && std::isfinite(f.torqueRmsNoGravity) &&
                           std::isfinite(f.peakTorqueRatio);
                }
            }  // namespace

            SuiteTrajectoryFigures::SuiteTrajectoryFigures(robots::RobotModelConstPtr robot, robots::JointLimits limits)
                : robot_(std::move(robot)),
                  limits_(std::move(limits)),
                  durationLimits_(withDefaultSpeed(limits_, DEFAULT_JOINT_SPEED)),
                  hasEffortLimit_(limits_.effort.size() > 0 && !limits_.effort.array().isInf().all())
            {
            }

            double SuiteTrajectoryFigures::commonDuration(const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                                                          std::string &why) const
            {
                try
                {
                    const trajectory::SmoothPath line(robots::unwrapContinuousJoints(*robot_, {start, goal}));
                    const double duration = trajectory::timeOptimal(line, *robot_, durationLimits_).duration();
                    if (std::isfinite(duration) && duration > 0.0)
                    {
                        return duration;
                    }
                    why = "the straight line's time-optimal duration is " + robots::formatDouble(duration);
                }
                catch (const util::Exception &e)
                {
                    why = e.what();
                }
                return std::numeric_limits<double>::quiet_NaN();
            }

            bool SuiteTrajectoryFigures::record(const robots::JointPath &path, double duration,
                                                const std::string &prefix, ompl::tools::Benchmark::RunProperties &run,
                                                std::string &why)
            {
                try
                {
                    trajectory::TimingRequest request;
                    request.mode = trajectory::TimingMode::CONSTANT_ENERGY;
                    request.duration = duration;
                    request.refuseShortDuration = false;  // every path at the query's duration, limits or not
                    request.rateHz = TRAJECTORY_SAMPLES / duration;
                    const trajectory::TrajectoryFigures figures =
                        trajectory::PathTimer(robot_, limits_).time(path, request).figures;
                    if (!finiteFigures(figures))
                    {
                        why = "a figure of the timed path is not finite";
                        ++failures_;
                        return false;
                    }
                    run["trajectory duration REAL"] = robots::formatDouble(duration);
                    run[prefix + "action REAL"] = robots::formatDouble(figures.action);
                    run[prefix + "work J REAL"] = robots::formatDouble(figures.work);
                    run[prefix + "work no gravity J REAL"] = robots::formatDouble(figures.workNoGravity);
                    run[prefix + "torque rms REAL"] = robots::formatDouble(figures.torqueRms);
                    run[prefix + "torque rms no gravity REAL"] = robots::formatDouble(figures.torqueRmsNoGravity);
                    if (hasEffortLimit_)
                    {
                        run[prefix + "peak torque ratio REAL"] = robots::formatDouble(figures.peakTorqueRatio);
                    }
                    return true;
                }
                catch (const util::Exception &e)
                {
                    why = e.what();
                    ++failures_;
                    return false;
                }
            }
        }  // namespace suite_detail
    }      // namespace catalogue
}  // namespace ompl_kef
