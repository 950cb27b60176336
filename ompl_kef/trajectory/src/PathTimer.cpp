/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/trajectory/ConstantEnergy.h>
#include <ompl_kef/trajectory/PathTimer.h>
#include <ompl_kef/trajectory/TimeOptimal.h>
#include <ompl_kef/util/EnumNames.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ompl_kef
{
    namespace trajectory
    {
        namespace
        {
            const util::EnumName<TimingMode> MODE_NAMES[] = {{TimingMode::TIME_OPTIMAL, "time-optimal"},
                                                             {TimingMode::CONSTANT_ENERGY, "constant-energy"}};
            const util::EnumName<Smoothing> SMOOTHING_NAMES[] = {{Smoothing::SPLINE, "spline"},
                                                                 {Smoothing::DENSIFIED_SPLINE, "densified spline"},
                                                                 {Smoothing::WAYPOINTS, "waypoints"}};

            /** Grid points per spline piece of a densified curve (the automatic grid has 5): its corners turn within
                a few pieces, and the limits between grid points hold to second order in the spacing. */
            constexpr unsigned int DENSE_GRID_POINTS_PER_PIECE = 20;

            /** \p waypoints with points added along each segment, no two consecutive points more than \p spacing
                apart in any joint. */
            robots::JointPath densified(const robots::JointPath &waypoints, double spacing)
            {
                robots::JointPath dense;
                for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
                {
                    const Eigen::VectorXd step = waypoints[k + 1] - waypoints[k];
                    const auto pieces = static_cast<int>(std::ceil(step.cwiseAbs().maxCoeff() / spacing));
                    for (int i = 0; i < std::max(pieces, 1); ++i)
                    {
                        dense.push_back(waypoints[k] + step * (static_cast<double>(i) / std::max(pieces, 1)));
                    }
                }
                dense.push_back(waypoints.back());
                return dense;
            }

            /** Whether \p limits has a finite velocity, acceleration or effort limit. */
            bool anyFiniteLimit(const robots::JointLimits &limits)
            {
                return limits.velocity.array().isFinite().any() || limits.acceleration.array().isFinite().any() ||
                       limits.effort.array().isFinite().any();
            }

            void checkLimitSizes(const robots::RobotModel &robot, const robots::JointLimits &limits)
            {
                const auto n = static_cast<Eigen::Index>(robot.dimension());
                for (const Eigen::VectorXd *v : {&limits.lower, &limits.upper, &limits.velocity, &limits.acceleration,
                                                 &limits.jerk, &limits.effort})
                {
                    if (v->size() != n)
                        throw util::Exception("PathTimer: joint limits", "have " + std::to_string(v->size()) +
                                                                             " entries; expected one per joint of '" +
                                                                             robot.name() + "' (" + std::to_string(n) +
                                                                             ")");
                }
            }

            /** Throws unless every waypoint has one entry per joint of \p robot (named by its index). */
            void checkWaypointSizes(const robots::RobotModel &robot, const robots::JointPath &waypoints)
            {
                for (std::size_t k = 0; k < waypoints.size(); ++k)
                {
                    if (waypoints[k].size() != static_cast<Eigen::Index>(robot.dimension()))
                        throw util::Exception("PathTimer: waypoint " + std::to_string(k),
                                              "has " + std::to_string(waypoints[k].size()) +
                                                  " entries; expected one per joint of '" + robot.name() + "' (" +
                                                  std::to_string(robot.dimension()) + ")");
                }
            }

            void checkRequestValues(const TimingRequest &request)
            {
                if (!(request.rateHz > 0.0) || !std::isfinite(request.rateHz))
                    throw util::Exception("PathTimer: sample rate " + std::to_string(request.rateHz) + " Hz",
                                          "expected a positive finite rate");
                if (!(request.duration >= 0.0) || !std::isfinite(request.duration))
                    throw util::Exception("PathTimer: duration " + std::to_string(request.duration) + " s",
                                          "expected a positive finite duration, or 0 for the shortest");
                if (request.mode == TimingMode::TIME_OPTIMAL && request.duration > 0.0)
                    throw util::Exception("PathTimer: a duration",
                                          "applies to constant-energy timing only: the time-optimal duration is the "
                                          "shortest the limits allow");
            }
        }  // namespace

        std::string toString(TimingMode mode)
        {
            return util::enumName(MODE_NAMES, mode);
        }

        TimingMode parseTimingMode(const std::string &name, const std::string &what)
        {
            return util::parseEnumName(MODE_NAMES, name, what);
        }

        std::string toString(Smoothing smoothing)
        {
            return util::enumName(SMOOTHING_NAMES, smoothing);
        }

        PathTimer::PathTimer(robots::RobotModelConstPtr robot, robots::JointLimits limits)
            : robot_(std::move(robot)), limits_(std::move(limits))
        {
            if (!robot_)
                throw util::Exception("PathTimer: no robot given");
            checkLimitSizes(*robot_, limits_);
        }

        void PathTimer::setMotionValidity(MotionValidity valid, double maxStep)
        {
            if (!(maxStep > 0.0) || !std::isfinite(maxStep))
                throw util::Exception("PathTimer: motion check step " + std::to_string(maxStep),
                                      "expected a positive finite step");
            valid_ = std::move(valid);
            maxStep_ = maxStep;
        }

        SmoothPath PathTimer::checkedCurve(const robots::JointPath &waypoints, Smoothing &smoothing) const
        {
            checkWaypointSizes(*robot_, waypoints);
            const robots::JointPath unwrapped = robots::unwrapContinuousJoints(*robot_, waypoints);
            SmoothPath spline(unwrapped);
            smoothing = Smoothing::SPLINE;
            if (!valid_ || smoothPathIsValid(spline, valid_, maxStep_))
                return spline;
            smoothing = Smoothing::DENSIFIED_SPLINE;
            for (const double spacing : {maxStep_ / 2.0, maxStep_ / 8.0})
            {
                SmoothPath dense(densified(unwrapped, spacing));
                if (smoothPathIsValid(dense, valid_, maxStep_))
                    return dense;
            }
            smoothing = Smoothing::WAYPOINTS;
            SmoothPath segments(unwrapped, SmoothPath::Interpolation::STRAIGHT_SEGMENTS);
            if (smoothPathIsValid(segments, valid_, maxStep_))
                return segments;
            throw util::Exception("PathTimer: the path",
                                  "leaves the valid corridor along its own straight segments between the "
                                  "waypoints, not only its smoothed curves; expected a valid path");
        }

        SpeedProfile PathTimer::restAtWaypoints(const SmoothPath &segments, const TimingRequest &request) const
        {
            if (request.mode != TimingMode::TIME_OPTIMAL)
                throw util::Exception("constant-energy timing",
                                      "the path's smoothed curves leave the valid corridor and only its straight "
                                      "segments are valid, which constant speed cannot follow (it cannot stop at "
                                      "a corner); time it time-optimally, stopping at every waypoint");
            // Each segment rest to rest, one after the other: one profile over the whole chord-length parameter.
            std::vector<double> grid{0.0}, speedSquared{0.0};
            const auto &knots = segments.knots();
            for (std::size_t k = 0; k + 1 < knots.size(); ++k)
            {
                const auto i = static_cast<Eigen::Index>(k);
                const SmoothPath piece({segments.waypoints().col(i), segments.waypoints().col(i + 1)});
                const SpeedProfile law = timeOptimal(piece, *robot_, limits_, request.options);
                for (std::size_t j = 1; j < law.grid().size(); ++j)
                {
                    grid.push_back(knots[k] + law.grid()[j] * (knots[k + 1] - knots[k]) / piece.length());
                    speedSquared.push_back(law.speedSquared()[j]);
                }
            }
            return SpeedProfile(std::move(grid), std::move(speedSquared));
        }

        SpeedProfile PathTimer::profile(const SmoothPath &curve, const TimingRequest &request) const
        {
            if (request.mode == TimingMode::TIME_OPTIMAL)
                return timeOptimal(curve, *robot_, limits_, request.options);
            if (!anyFiniteLimit(limits_) || (request.duration > 0.0 && !request.refuseShortDuration))
                return constantEnergy(curve, *robot_, request.duration, request.options);
            const double shortest = shortestConstantEnergyDuration(curve, *robot_, limits_, request.options);
            if (request.duration == 0.0)
                return constantEnergy(curve, *robot_, shortest, request.options);
            if (request.duration < shortest * (1.0 - 1e-12))
                throw util::Exception("duration " + robots::formatDouble(request.duration) + " s",
                                      "too short for the joint limits; the shortest constant-energy duration that "
                                      "meets them is " +
                                          robots::formatDouble(shortest) + " s");
            return constantEnergy(curve, *robot_, request.duration, request.options);
        }

        void PathTimer::checkRequest(const TimingRequest &request) const
        {
            checkRequestValues(request);
            if (request.mode == TimingMode::TIME_OPTIMAL)
                checkVelocityLimitsForTimeOptimal(*robot_, limits_);
            else if (request.duration == 0.0 && !anyFiniteLimit(limits_))
                throw util::Exception("constant-energy timing: robot '" + robot_->name() +
                                      "' has no velocity, acceleration or effort limit to bound the duration; give "
                                      "a duration or limits");
        }

        TimedPath PathTimer::time(const robots::JointPath &waypoints, const TimingRequest &request) const
        {
            checkRequest(request);
            Smoothing smoothing = Smoothing::SPLINE;
            SmoothPath curve = checkedCurve(waypoints, smoothing);
            TimingRequest timing = request;
            if (smoothing == Smoothing::DENSIFIED_SPLINE && timing.options.gridPoints == 0)
                timing.options.gridPoints = DENSE_GRID_POINTS_PER_PIECE * (curve.knots().size() - 1) + 1;
            SpeedProfile law =
                smoothing == Smoothing::WAYPOINTS ? restAtWaypoints(curve, timing) : profile(curve, timing);
            Trajectory sampled = sampleTrajectory(curve, law, *robot_, request.rateHz, request.options.gravity);
            TrajectoryFigures figures = computeTrajectoryFigures(sampled, *robot_, limits_);
            return {std::move(curve), smoothing, std::move(law), std::move(sampled), figures};
        }
    }  // namespace trajectory
}  // namespace ompl_kef
