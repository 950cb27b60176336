/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl_kef/base/FunctionJointMap.h>
#include <ompl_kef/base/JointPathLengthObjective.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/PoseGoal.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../SanitizedBuild.h"
#include "../TestTimeScale.h"

namespace
{
    namespace ob = ompl::base;
    namespace base = ompl_kef::base;
    namespace rb = ompl_kef::robots;

    const rb::RobotModelConstPtr &poseFranka()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // not the goal thread's debug lines
        static const rb::RobotModelConstPtr robot = ompl_kef::catalogue::loadRobot("franka");
        return robot;
    }

    /** A configuration drawn within the limits with \p seed. */
    Eigen::VectorXd randomConfiguration(std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        return ompl_kef::util::uniformInBox(rng, poseFranka()->lowerBounds(), poseFranka()->upperBounds());
    }

    /** The tool pose of \p q as a target with the tolerances of a grasp (1 mm, 0.01 rad). */
    base::PoseTarget toolTarget(const Eigen::VectorXd &q, bool positionOnly = false)
    {
        base::PoseTarget t;
        t.link = rb::linkIndexOrThrow(*poseFranka(), "panda_hand_tcp");
        auto data = poseFranka()->createData();
        t.pose = rb::computeLinkPose(*poseFranka(), *data, t.link, q);
        t.ik.positionTolerance = 1e-3;
        t.ik.orientationTolerance = 1e-2;
        t.ik.positionOnly = positionOnly;
        return t;
    }

    /** Waits until \p goal's sampling thread has stopped (it stops by itself after maxSamples or maxSolves). */
    void waitForSampling(const base::PoseGoal &goal)
    {
        for (int k = 0; k < 60000 && goal.isSampling(); ++k)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ASSERT_FALSE(goal.isSampling());
    }

    /** The pose error of the tool at \p q to \p t, recomputed. */
    rb::PoseError errorAt(const base::PoseTarget &t, const Eigen::VectorXd &q)
    {
        auto data = poseFranka()->createData();
        return rb::computePoseError(rb::computeLinkPose(*poseFranka(), *data, t.link, q), t.pose, t.ik.freeAxis);
    }

    Eigen::VectorXd joints(const ob::State *s)
    {
        return base::stateVector(s, poseFranka()->dimension());
    }

    /** A compound space: a mobile base in [-5, 5]^2, then the Franka's joints over their limits. */
    ob::SpaceInformationPtr baseAndArmSi()
    {
        auto mobile = std::make_shared<ob::RealVectorStateSpace>(2);
        mobile->setBounds(-5.0, 5.0);
        auto arm = std::make_shared<ob::RealVectorStateSpace>(poseFranka()->dimension());
        ob::RealVectorBounds bounds(poseFranka()->dimension());
        for (unsigned int i = 0; i < poseFranka()->dimension(); ++i)
        {
            bounds.setLow(i, poseFranka()->lowerBounds()[i]);
            bounds.setHigh(i, poseFranka()->upperBounds()[i]);
        }
        arm->setBounds(bounds);
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(mobile, 1.0);
        space->addSubspace(arm, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    Eigen::Map<Eigen::VectorXd> armPart(ob::State *s)
    {
        return {s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values, 7};
    }

    /** The arm part of a compound state as the Franka's joints; writable or not. */
    base::FunctionJointMapPtr frankaArmMap(bool writable)
    {
        base::FunctionJointMap::FromJoints from;
        if (writable)
        {
            from = [](const Eigen::Ref<const Eigen::VectorXd> &q, ob::State *s) { armPart(s) = q; };
        }
        return std::make_shared<base::FunctionJointMap>(
            7, [](const ob::State *s, Eigen::Ref<Eigen::VectorXd> q) { q = armPart(const_cast<ob::State *>(s)); },
            from);
    }
}  // namespace

TEST(PoseGoal, PositionOnlyInverseKinematicsIgnoresTheOrientation)
{
    // The hand at q0's position, but no orientation asked: any turn of the hand will do.
    base::PoseTarget t = toolTarget(randomConfiguration(3), true);
    t.pose.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // ignored
    auto data = poseFranka()->createData();
    std::mt19937_64 rng(4);
    const rb::IkResult r = rb::solveInverseKinematics(*poseFranka(), *data, t.link, t.pose, t.ik, rng);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.orientationError, 0.0);
    EXPECT_LE(errorAt(t, r.q).position, 1e-3);
    EXPECT_NEAR(base::poseTargetError(*poseFranka(), *data, t, r.q).position, errorAt(t, r.q).position, 1e-15);
    EXPECT_EQ(base::poseTargetError(*poseFranka(), *data, t, r.q).orientation, 0.0);
}

TEST(PoseGoal, DistanceIsThePoseErrorAndSatisfiedMeansBothTolerances)
{
    const Eigen::VectorXd q0 = randomConfiguration(5);
    const base::PoseTarget t = toolTarget(q0);
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    const auto goal = std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), t,
                                                       base::PoseGoalOptions(), nullptr, false);
    ob::ScopedState<> s(ks.getStateSpace());
    for (const Eigen::VectorXd &q : {Eigen::VectorXd(q0), randomConfiguration(6)})
    {
        base::stateVector(s.get(), poseFranka()->dimension()) = q;
        const rb::PoseError e = errorAt(t, q);
        double d = -1.0;
        EXPECT_EQ(goal->isSatisfied(s.get(), &d), e.position <= 1e-3 && e.orientation <= 1e-2);
        EXPECT_NEAR(d, e.position + e.orientation, 1e-12);
        EXPECT_NEAR(goal->distanceGoal(s.get()), e.position + e.orientation, 1e-12);
    }
    base::stateVector(s.get(), poseFranka()->dimension()) = q0;
    EXPECT_TRUE(goal->isSatisfied(s.get()));
    // 2 mm off along x: within the orientation tolerance, outside the position tolerance.
    base::PoseTarget off = t;
    off.pose.position.x() += 2e-3;
    const auto offGoal = std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), off,
                                                          base::PoseGoalOptions(), nullptr, false);
    double d = 0.0;
    EXPECT_FALSE(offGoal->isSatisfied(s.get(), &d));
    EXPECT_NEAR(d, 2e-3, 1e-9);
}

TEST(PoseGoal, SamplesAreValidSolutionsUpToTheBound)
{
    const base::PoseTarget t = toolTarget(randomConfiguration(7));
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    // Half the joint space is "in collision": every sample must come from the other half.
    ks.setStateValidityChecker([](const ob::State *s) { return joints(s)[0] <= 0.0; });
    ks.getSpaceInformation()->setup();
    base::PoseGoalOptions o;
    o.maxSamples = 5;
    const auto goal = std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), t, o);
    waitForSampling(*goal);
    ASSERT_EQ(goal->getStateCount(), 5u);
    for (unsigned int i = 0; i < goal->getStateCount(); ++i)
    {
        const Eigen::VectorXd q = joints(goal->getState(i));
        EXPECT_LE(q[0], 0.0);
        EXPECT_LE(errorAt(t, q).position, 1e-3);
        EXPECT_LE(errorAt(t, q).orientation, 1e-2);
        EXPECT_TRUE(goal->isSatisfied(goal->getState(i)));
    }
}

TEST(PoseGoal, AddedConfigurationsCountTowardsTheBound)
{
    const Eigen::VectorXd q0 = randomConfiguration(8);
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    ks.getSpaceInformation()->setup();
    base::PoseGoalOptions o;
    o.maxSamples = 3;
    const auto goal =
        std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), toolTarget(q0), o, nullptr, false);
    goal->addConfiguration(q0);
    EXPECT_EQ(goal->getStateCount(), 1u);
    EXPECT_EQ(joints(goal->getState(0)), q0);
    EXPECT_THROW(goal->addConfiguration(Eigen::VectorXd::Zero(3)), ompl_kef::util::Exception);
    goal->startSampling();
    waitForSampling(*goal);
    EXPECT_EQ(goal->getStateCount(), 3u);
}

TEST(PoseGoal, UnreachablePoseStopsAfterMaxSolvesWithoutStates)
{
    base::PoseTarget t = toolTarget(randomConfiguration(9));
    t.pose.position = Eigen::Vector3d(3.0, 0.0, 0.5);  // the Franka reaches about 0.9 m
    t.ik.maxRestarts = 2;
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    ks.getSpaceInformation()->setup();
    base::PoseGoalOptions o;
    o.maxSolves = 4;
    const auto goal = std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), t, o);
    waitForSampling(*goal);
    EXPECT_EQ(goal->getStateCount(), 0u);
    EXPECT_EQ(goal->solves(), 4u);
}

TEST(PoseGoal, RefusesBadInput)
{
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    const auto si = ks.getSpaceInformation();
    const base::PoseTarget t = toolTarget(randomConfiguration(10));
    base::PoseGoalOptions none;
    none.maxSamples = 0;
    EXPECT_THROW(base::PoseGoal(si, poseFranka(), t, none, nullptr, false), ompl_kef::util::Exception);
    EXPECT_THROW(base::PoseGoal(si, nullptr, t, base::PoseGoalOptions(), nullptr, false), ompl_kef::util::Exception);
    base::PoseTarget badLink = t;
    badLink.link = 1000;
    EXPECT_THROW(base::PoseGoal(si, poseFranka(), badLink, base::PoseGoalOptions(), nullptr, false),
                 ompl_kef::util::Exception);
    base::PoseTarget badTolerance = t;
    badTolerance.ik.positionTolerance = -1.0;
    EXPECT_THROW(base::PoseGoal(si, poseFranka(), badTolerance, base::PoseGoalOptions(), nullptr, false),
                 ompl_kef::util::Exception);
}

TEST(PoseGoal, SamplesTheArmOfACompoundSpaceThroughItsJointMap)
{
    const base::PoseTarget t = toolTarget(randomConfiguration(16));
    const auto si = baseAndArmSi();
    EXPECT_THROW(base::PoseGoal(si, poseFranka(), t, base::PoseGoalOptions(), frankaArmMap(false), false),
                 ompl_kef::util::Exception);
    base::PoseGoalOptions o;
    o.maxSamples = 3;
    const auto goal = std::make_shared<base::PoseGoal>(si, poseFranka(), t, o, frankaArmMap(true));
    waitForSampling(*goal);
    ASSERT_EQ(goal->getStateCount(), 3u);
    for (unsigned int i = 0; i < goal->getStateCount(); ++i)
    {
        ob::State *s = const_cast<ob::State *>(goal->getState(i));
        EXPECT_TRUE(si->satisfiesBounds(s));  // the base part drawn within its bounds, the arm's solved
        EXPECT_LE(errorAt(t, armPart(s)).position, 1e-3);
        EXPECT_LE(errorAt(t, armPart(s)).orientation, 1e-2);
        EXPECT_TRUE(goal->isSatisfied(s));
    }
}

TEST(PoseGoal, CostToGoOfBothObjectivesIsToTheNearestSample)
{
    const Eigen::VectorXd q0 = randomConfiguration(11), q1 = randomConfiguration(12);
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    const auto si = ks.getSpaceInformation();
    si->setup();
    const auto goal =
        std::make_shared<base::PoseGoal>(si, poseFranka(), toolTarget(q0), base::PoseGoalOptions(), nullptr, false);
    ob::ScopedState<> s(si);
    base::stateVector(s.get(), poseFranka()->dimension()) = randomConfiguration(13);
    const ob::OptimizationObjectivePtr objectives[] = {std::make_shared<base::KineticEnergyObjective>(si),
                                                       std::make_shared<base::JointPathLengthObjective>(si)};
    for (const auto &objective : objectives)
    {
        EXPECT_EQ(objective->costToGo(s.get(), goal.get()).value(), 0.0);  // no sample yet: nothing known
    }
    goal->addConfiguration(q0);
    goal->addConfiguration(q1);
    for (const auto &objective : objectives)
    {
        const double a = objective->motionCostHeuristic(s.get(), goal->getState(0)).value();
        const double b = objective->motionCostHeuristic(s.get(), goal->getState(1)).value();
        EXPECT_GT(std::min(a, b), 0.0);
        EXPECT_EQ(objective->costToGo(s.get(), goal.get()).value(), std::min(a, b)) << objective->getDescription();
    }
}

class PoseGoalPlanning : public testing::TestWithParam<const char *>
{
};

TEST_P(PoseGoalPlanning, ReachesAFrankaPoseInFreeSpace)
{
    const base::PoseTarget t = toolTarget(randomConfiguration(14));
    const Eigen::VectorXd start = randomConfiguration(15);
    ompl_kef::catalogue::KefSetup ks(poseFranka());
    ks.setPlannerName(GetParam());
    ob::ScopedState<> s(ks.getStateSpace());
    base::stateVector(s.get(), poseFranka()->dimension()) = start;
    ks.setStartState(s);
    base::PoseGoalOptions o;
    o.maxSamples = 4;
    const auto goal = std::make_shared<base::PoseGoal>(ks.getSpaceInformation(), poseFranka(), t, o);
    ks.setGoal(goal);
    ks.setup();  // the goal's sampling thread waits for a set-up SpaceInformation
    // BIT* takes the goal's samples in at the start of a batch: with none yet (the sampling thread is slow in a
    // sanitized build) its first batch has no goal. Wait for the first sample, as a user would check hasStates().
    for (int wait = 0; wait < 3000 && !goal->hasStates(); ++wait)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(goal->hasStates()) << "no IK sample of the pose in 30 s";
    // Until the first solution (the anytime planners would use all of the time): they report it through the
    // intermediate-solution callback, and put it in the problem definition only when they stop.
    auto found = std::make_shared<std::atomic<bool>>(false);
    ks.getProblemDefinition()->setIntermediateSolutionCallback(
        [found](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &) { *found = true; });
    const ob::PlannerTerminationCondition untilSolved =
        ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(kef_test::planTime(3.0)),
                                          ob::PlannerTerminationCondition([found] { return found->load(); }));
    ASSERT_EQ(ks.solve(untilSolved), ob::PlannerStatus::EXACT_SOLUTION) << GetParam();
    const auto &path = ks.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 2u);
    EXPECT_LE((joints(path.getState(0)) - start).norm(), 1e-12);
    const rb::PoseError e = errorAt(t, joints(path.getState(path.getStateCount() - 1)));
    EXPECT_LE(e.position, 1e-3) << GetParam();
    EXPECT_LE(e.orientation, 1e-2) << GetParam();
}

#ifdef OMPL_KEF_SANITIZED
// Under the sanitizers BIT* can need more than this test's time in 7-D when the straight edge to the goal sample is
// blocked; RRT* covers the goal region there.
INSTANTIATE_TEST_SUITE_P(PoseGoal, PoseGoalPlanning, testing::Values("RRTstar"));
#else
INSTANTIATE_TEST_SUITE_P(PoseGoal, PoseGoalPlanning, testing::Values("BITstar", "RRTstar"));
#endif
