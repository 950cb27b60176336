/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TRAJECTORY_PATH_TIMER_H
#define OMPL_KEF_TRAJECTORY_PATH_TIMER_H

#include <ompl_kef/robots/JointLimits.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/trajectory/SmoothPath.h>
#include <ompl_kef/trajectory/SmoothPathValidity.h>
#include <ompl_kef/trajectory/SpeedProfile.h>
#include <ompl_kef/trajectory/TimingOptions.h>
#include <ompl_kef/trajectory/Trajectory.h>
#include <ompl_kef/trajectory/TrajectoryFigures.h>

#include <string>

namespace ompl_kef
{
    namespace trajectory
    {
        /** \brief The time law of a timed path. */
        enum class TimingMode
        {
            /** \brief TOPP-RA, rest to rest: the fastest traversal under the limits (timeOptimal()). */
            TIME_OPTIMAL,
            /** \brief Constant metric speed, so constant kinetic energy (constantEnergy()). */
            CONSTANT_ENERGY
        };

        /** \brief "time-optimal" or "constant-energy". */
        std::string toString(TimingMode mode);

        /** \brief The mode named \p name. \throws ompl_kef::util::Exception naming \p what and the names otherwise. */
        TimingMode parseTimingMode(const std::string &name, const std::string &what = "timing mode");

        /** \brief What PathTimer::time() makes of a path. */
        struct TimingRequest
        {
            /** \brief The time law. */
            TimingMode mode{TimingMode::TIME_OPTIMAL};
            /** \brief CONSTANT_ENERGY only: the duration in seconds; 0, the shortest at which every limit holds. */
            double duration{0.0};
            /** \brief CONSTANT_ENERGY with a duration: refuse one shorter than the limits allow (true), or time the
                path at it all the same and let the figures say which limits it breaks (false: to compare paths at one
                duration, as the benchmark suites do). */
            bool refuseShortDuration{true};
            /** \brief Sample rate of the trajectory (Hz). */
            double rateHz{100.0};
            /** \brief The timing grid and the gravity of the torques (TimingOptions::gravity). */
            TimingOptions options;
        };

        /** \brief How the curve that was timed passes through the waypoints. */
        enum class Smoothing
        {
            /** \brief The C2 spline through the waypoints (SmoothPath). */
            SPLINE,
            /** \brief The spline left the valid corridor; the spline through the waypoints with points added along
                each straight segment between them, which hugs the polyline (its corners cost acceleration). */
            DENSIFIED_SPLINE,
            /** \brief Both splines left it (a curve along a joint limit overshoots it at the corners); the straight
                segments between the waypoints, the motion stopping at every waypoint (time-optimal timing only:
                each segment timed rest to rest). */
            WAYPOINTS
        };

        /** \brief "spline", "densified spline" or "waypoints". */
        std::string toString(Smoothing smoothing);

        /** \brief A path timed by PathTimer: the curve, its time law, the sampled trajectory and its figures. */
        struct TimedPath
        {
            SmoothPath curve;
            Smoothing smoothing;
            SpeedProfile profile;
            Trajectory trajectory;
            TrajectoryFigures figures;
        };

        /** \brief Turns joint-space paths of one robot into trajectories under its joint limits: a C2 spline
            through the waypoints (continuous joints unwrapped first, robots::unwrapContinuousJoints()), checked by
            a motion validity callback when one is set, timed by TimingRequest::mode, sampled with inverse dynamics,
            and its TrajectoryFigures. After KefSetup::solve() (or any planner):

            \code
            trajectory::PathTimer timer(robot, robots::jointLimits(*robot));
            timer.setMotionValidity([&](const Eigen::VectorXd &a, const Eigen::VectorXd &b) { ... });
            trajectory::TimedPath timed = timer.time(setup.solutionJointPath(), trajectory::TimingRequest{});
            \endcode

            time() is const and keeps no state between calls: one timer serves several threads. */
        class PathTimer
        {
        public:
            /** \brief A timer of \p robot under \p limits.
                \throws ompl_kef::util::Exception on a null robot or limits of other sizes than the robot's joints. */
            PathTimer(robots::RobotModelConstPtr robot, robots::JointLimits limits);

            /** \brief The callback that checks the smoothed curve (smoothPathIsValid(), samples at most \p maxStep
                apart in any joint); an empty callback checks nothing (the default).
                \throws ompl_kef::util::Exception when \p maxStep is not positive and finite. */
            void setMotionValidity(MotionValidity valid, double maxStep = 0.05);

            /** \brief \p waypoints timed by \p request. Where the spline through the waypoints fails the motion
                validity callback, the waypoints are densified (points every maxStep / 2, then maxStep / 8 along each
                straight segment between them) and the spline through those is checked instead; where that fails too,
                the waypoints' own straight segments are checked and, for TIME_OPTIMAL, timed stopping at every
                waypoint. Smoothing says which curve was timed.
                \throws ompl_kef::util::Exception naming what: fewer than 2 distinct waypoints or a waypoint of the
                wrong size (SmoothPath), waypoints whose own segments fail the callback, CONSTANT_ENERGY where only
                the segments are valid (constant speed cannot stop at a corner), a request with a bad rate or
                duration, CONSTANT_ENERGY without a duration on a robot with no velocity, acceleration or effort
                limit, a duration shorter than the shortest that meets the limits, TIME_OPTIMAL on a joint without a
                velocity limit, limits no duration meets (a gravity torque beyond an effort limit), and as
                robots::computeInverseDynamics() (a robot without inertia). */
            TimedPath time(const robots::JointPath &waypoints, const TimingRequest &request) const;

            /** \brief Checks what of \p request can be checked without a path, so that a caller can refuse it before
                planning: the rate, the duration, TIME_OPTIMAL on a joint without a velocity limit, CONSTANT_ENERGY
                without a duration on a robot with no limit to bound it.
                \throws ompl_kef::util::Exception naming what. */
            void checkRequest(const TimingRequest &request) const;

            /** \brief The robot. */
            const robots::RobotModelConstPtr &robot() const { return robot_; }

            /** \brief The limits. */
            const robots::JointLimits &limits() const { return limits_; }

        private:
            SmoothPath checkedCurve(const robots::JointPath &waypoints, Smoothing &smoothing) const;
            SpeedProfile profile(const SmoothPath &curve, const TimingRequest &request) const;
            SpeedProfile restAtWaypoints(const SmoothPath &segments, const TimingRequest &request) const;

            robots::RobotModelConstPtr robot_;
            robots::JointLimits limits_;
            MotionValidity valid_;
            double maxStep_{0.05};
        };
    }  // namespace trajectory
}  // namespace ompl_kef

#endif
