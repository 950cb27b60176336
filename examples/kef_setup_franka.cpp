/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Plans on the Franka Panda with catalogue::KefSetup (an og::SimpleSetup on the robot's RiemannianStateSpace):
// BIT* on the kinetic-energy objective, from the ready pose to the hand over a table on the left, checking
// self-collision; prints the metric length of the path and of the straight joint-space line, then times the path
// as a trajectory the arm can run (trajectory::PathTimer: TOPP-RA under the Franka's velocity, acceleration and
// torque limits) and prints its duration, work and peak torque. Exits 1 without an exact, valid solution.
// [snippet:kef-setup]
#include <ompl_kef/base/JointMotionValidity.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/trajectory/PathTimer.h>

#include <cstdio>

int main()
{
    auto robot = ompl_kef::catalogue::loadRobot("franka");  // or "planar2", or the path of a .urdf file
    Eigen::VectorXd start(7), goal(7);
    start << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;    // the ready pose
    goal << 0.661, 0.317, 0, -2.146, 0, 2.463, 0.785;  // the hand 15 cm over a table on the left

    ompl_kef::catalogue::KefSetup ks(robot);
    ks.setPlannerName("BITstar");
    ks.setObjectiveName("energy");  // or "length"
    ks.setHeuristic(ompl_kef::base::HeuristicMode::ADMISSIBLE);
    // Self-collision only (an empty scene); scene_in_code.cpp adds obstacles.
    auto collision = ompl_kef::catalogue::makeCollisionChecker("franka", robot, ompl_kef::collision::Scene{});
    ks.setStateValidityChecker(
        std::make_shared<ompl_kef::collision::CollisionValidityChecker>(ks.getSpaceInformation(), collision));
    ks.setStartAndGoal(start, goal);
    ks.checkStartAndGoalValid();  // throws, naming "start" or "goal", when one is in collision

    if (!ks.solve(1.0) || !ks.haveExactSolutionPath() || !ks.getSolutionPath().check())
    {
        std::fprintf(stderr, "no exact, valid solution in 1 s\n");
        return 1;
    }
    std::printf("metric length %.4f (straight line %.4f), %zu states\n", ks.solutionMetricLength(),
                ks.metricLength({start, goal}), ks.solutionJointPath().size());
    // [/snippet]
    // [snippet:kef-setup-trajectory]
    // The trajectory: a C2 spline through the path, re-checked by the planner's motion validator, timed by
    // TOPP-RA (rest to rest) under the URDF's velocity and effort limits and Franka's acceleration limits.
    ompl_kef::trajectory::PathTimer timer(robot, ompl_kef::catalogue::loadShippedJointLimits(*robot, "franka"));
    timer.setMotionValidity(ompl_kef::base::jointMotionValidity(ks.getSpaceInformation(), *robot));
    ompl_kef::trajectory::TimingRequest request;  // time-optimal, gravity on, 100 Hz samples
    const ompl_kef::trajectory::TimedPath timed = timer.time(ks.solutionJointPath(), request);
    std::printf("time-optimal %.3f s, work %.1f J, peak torque %.0f%% of its limit, %ld samples\n",
                timed.figures.duration, timed.figures.work, 100.0 * timed.figures.peakTorqueRatio,
                static_cast<long>(timed.trajectory.samples()));
    return timed.figures.limitsRespected ? 0 : 1;
}
// [/snippet]
