/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Link poses against computeLinkFrames() and the planar 2-link closed form, pose errors of known rotations, and
// inverse kinematics of the Franka (analytic Jacobian) and of planar2 (finite differences) on targets of random
// configurations.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

using namespace ompl_kef::robots;

namespace
{
    Eigen::VectorXd randomConfiguration(const RobotModel &model, std::mt19937_64 &rng)
    {
        return ompl_kef::util::uniformInBox(rng, model.lowerBounds(), model.upperBounds());
    }

    Eigen::Quaterniond randomRotation(std::mt19937_64 &rng)
    {
        const Eigen::Vector3d axis(ompl_kef::util::uniform(rng, -1.0, 1.0), ompl_kef::util::uniform(rng, -1.0, 1.0),
                                   ompl_kef::util::uniform(rng, -1.0, 1.0));
        return Eigen::Quaterniond(Eigen::AngleAxisd(ompl_kef::util::uniform(rng, 0.0, 3.0), axis.normalized()));
    }

    /** Expects \p call to throw a util::Exception whose message contains \p needle. */
    template <typename Call>
    void expectThrowNaming(Call call, const std::string &needle)
    {
        try
        {
            call();
            ADD_FAILURE() << "no exception; expected one naming '" << needle << "'";
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(LinkPose, MatchesTheLinkFramesOfEveryFrankaLink)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 10; ++trial)
    {
        const Eigen::VectorXd q = randomConfiguration(*franka, rng);
        for (std::size_t l = 0; l < franka->linkNames().size(); ++l)
        {
            const LinkPose pose = computeLinkPose(*franka, *data, franka->linkNames()[l], q);
            const Eigen::Isometry3d &frame = data->linkFrames[l];
            EXPECT_LT((pose.position - frame.translation()).norm(), 1e-14);
            EXPECT_LT((pose.orientation.toRotationMatrix() - frame.linear()).norm(), 1e-12);
            EXPECT_NEAR(pose.orientation.norm(), 1.0, 1e-14);
            EXPECT_GE(pose.orientation.w(), 0.0);
        }
    }
}

TEST(LinkPose, TheFrankaToolFrameIsTheHandFrameOffsetAsInTheUrdf)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    std::mt19937_64 rng(5);
    const Eigen::VectorXd q = randomConfiguration(*franka, rng);
    const LinkPose hand = computeLinkPose(*franka, *data, "panda_hand", q);
    const LinkPose tcp = computeLinkPose(*franka, *data, "panda_hand_tcp", q);
    // panda_hand_tcp_joint: fixed, xyz="0 0 0.1034", no rotation.
    EXPECT_LT((tcp.position - (hand.position + hand.orientation * Eigen::Vector3d(0.0, 0.0, 0.1034))).norm(), 1e-12);
    EXPECT_LT(computePoseError(tcp, hand).orientation, 1e-12);
}

TEST(LinkPose, Planar2MatchesTheClosedForm)
{
    const auto arm = ompl_kef::catalogue::paper2LinkArm();
    auto data = arm->createData();
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial)
    {
        const Eigen::VectorXd q = randomConfiguration(*arm, rng);
        // link2's frame: origin at joint 2, at l1 (cos q1, sin q1) with l1 = 2 m, turned by q1 + q2 about z.
        const LinkPose pose = computeLinkPose(*arm, *data, "link2", q);
        EXPECT_LT((pose.position - Eigen::Vector3d(2.0 * std::cos(q[0]), 2.0 * std::sin(q[0]), 0.0)).norm(), 1e-14);
        LinkPose expected;
        expected.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(q[0] + q[1], Eigen::Vector3d::UnitZ()));
        EXPECT_LT(computePoseError(pose, expected).orientation, 1e-7);
    }
}

TEST(LinkPose, LinkIndexOutOfRangeAndUnknownNamesAreRefused)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(franka->dimension());
    expectThrowNaming([&] { computeLinkPose(*franka, *data, "panda_nose", q); }, "panda_nose");
    expectThrowNaming([&] { computeLinkPose(*franka, *data, 1000, q); }, "link index 1000");
    expectThrowNaming([&] { computeLinkPose(*franka, *data, 0, Eigen::VectorXd::Zero(3)); }, "3 entries");
}

TEST(LinkPose, MakeLinkPoseNormalisesNearlyUnitQuaternionsAndRefusesOthers)
{
    const LinkPose p = makeLinkPose(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(-0.7071, 0.0, -0.7071, 0.0));
    EXPECT_NEAR(p.orientation.norm(), 1.0, 1e-15);
    EXPECT_GT(p.orientation.w(), 0.0);  // the canonical hemisphere
    EXPECT_NEAR(p.orientation.y(), std::sqrt(0.5), 1e-15);
    expectThrowNaming([] { makeLinkPose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)); }, "norm 0");
    expectThrowNaming([] { makeLinkPose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 1, 0, 0)); }, "unit quaternion");
    expectThrowNaming([] { makeLinkPose(Eigen::Vector3d(NAN, 0, 0), Eigen::Quaterniond::Identity(), "target"); },
                      "target");
    // Beyond any reach, where the squared errors would overflow: refused, not solved to an infinite error.
    expectThrowNaming([] { makeLinkPose(Eigen::Vector3d(0, 1e308, 0), Eigen::Quaterniond::Identity()); },
                      "within 1e+06 m");
    EXPECT_NO_THROW(makeLinkPose(Eigen::Vector3d(0, -MAX_POSITION_COORDINATE, 0), Eigen::Quaterniond::Identity()));
    // w = 0: the first nonzero component positive, and no -0.
    const LinkPose half = makeLinkPose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(-0.0, -1.0, 0.0, -0.0));
    EXPECT_EQ(half.orientation.coeffs(), Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));  // coeffs: x, y, z, w
    EXPECT_FALSE(std::signbit(half.orientation.w()));
    EXPECT_FALSE(std::signbit(half.orientation.z()));
}

TEST(PoseError, IsZeroAtThePoseAndMeasuresAKnownOffset)
{
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 20; ++trial)
    {
        LinkPose pose;
        pose.position = Eigen::Vector3d(ompl_kef::util::uniform(rng, -1, 1), 0.5, 0.2);
        pose.orientation = randomRotation(rng);
        EXPECT_EQ(computePoseError(pose, pose).position, 0.0);
        EXPECT_LT(computePoseError(pose, pose).orientation, 1e-7);

        const double angle = ompl_kef::util::uniform(rng, 0.1, 3.0);
        const Eigen::Vector3d axis = randomRotation(rng) * Eigen::Vector3d::UnitX();
        LinkPose target = pose;
        target.position += Eigen::Vector3d(0.3, -0.4, 0.0);
        target.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * pose.orientation;
        const PoseError error = computePoseError(pose, target);
        EXPECT_NEAR(error.position, 0.5, 1e-14);
        EXPECT_NEAR(error.orientation, angle, 1e-12);
    }
}

TEST(PoseError, AFreeAxisIgnoresRotationAboutThatAxisOnly)
{
    std::mt19937_64 rng(13);
    for (int trial = 0; trial < 20; ++trial)
    {
        LinkPose pose;
        pose.orientation = randomRotation(rng);
        const double angle = ompl_kef::util::uniform(rng, 0.1, 3.0);
        LinkPose aboutZ = pose;  // turned about the link's own z axis
        aboutZ.orientation = pose.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
        EXPECT_LT(computePoseError(pose, aboutZ, FreeAxis::Z).orientation, 1e-7);
        EXPECT_NEAR(computePoseError(pose, aboutZ, FreeAxis::X).orientation, angle, 1e-12);
        EXPECT_NEAR(computePoseError(pose, aboutZ, FreeAxis::NONE).orientation, angle, 1e-12);

        LinkPose aboutX = pose;  // tilts the z axis by the angle
        aboutX.orientation = pose.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
        EXPECT_NEAR(computePoseError(pose, aboutX, FreeAxis::Z).orientation, angle, 1e-12);
        EXPECT_LT(computePoseError(pose, aboutX, FreeAxis::X).orientation, 1e-7);
    }
}

TEST(PoseError, FreeAxisNamesAreParsedAndBadOnesRefused)
{
    EXPECT_EQ(parseFreeAxis("x"), FreeAxis::X);
    EXPECT_EQ(parseFreeAxis("y"), FreeAxis::Y);
    EXPECT_EQ(parseFreeAxis("z"), FreeAxis::Z);
    EXPECT_EQ(parseFreeAxis("none"), FreeAxis::NONE);
    EXPECT_EQ(toString(FreeAxis::Y), "y");
    expectThrowNaming([] { parseFreeAxis("w"); }, "free axis 'w'");
}

namespace
{
    /** Solves IK of \p link for targets of \p trials random configurations; expects every solution inside the
        bounds with a forward pose within tolerance, and returns the number solved. */
    int solveRandomTargets(const RobotModel &model, const std::string &link, const IkOptions &options, int trials,
                           std::uint64_t seed)
    {
        auto data = model.createData();
        std::mt19937_64 rng(seed);
        int solved = 0;
        for (int trial = 0; trial < trials; ++trial)
        {
            const LinkPose target = computeLinkPose(model, *data, link, randomConfiguration(model, rng));
            const IkResult r = solveInverseKinematics(model, *data, link, target, options, rng);
            EXPECT_TRUE(model.isWithinBounds(r.q)) << r.q.transpose();
            const PoseError e = computePoseError(computeLinkPose(model, *data, link, r.q), target, options.freeAxis);
            EXPECT_NEAR(e.position, r.positionError, 1e-12);
            EXPECT_NEAR(e.orientation, r.orientationError, 1e-7);
            if (r.solved)
            {
                ++solved;
                EXPECT_LE(e.position, options.positionTolerance);
                EXPECT_LE(e.orientation, options.orientationTolerance + 1e-9);
            }
        }
        return solved;
    }
}  // namespace

TEST(InverseKinematics, SolvesRandomReachableFrankaToolPoses)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    const int solved = solveRandomTargets(*franka, "panda_hand_tcp", IkOptions{}, 200, 17);
    EXPECT_GE(solved, 198);  // >= 99%
}

TEST(InverseKinematics, SolvesFrankaPosesWithAFreeToolAxis)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    IkOptions options;
    options.freeAxis = FreeAxis::Z;
    const int solved = solveRandomTargets(*franka, "panda_hand_tcp", options, 50, 19);
    EXPECT_GE(solved, 49);
}

TEST(InverseKinematics, SolvesPlanar2ByFiniteDifferences)
{
    const auto arm = ompl_kef::catalogue::paper2LinkArm();
    const int solved = solveRandomTargets(*arm, "link2", IkOptions{}, 50, 23);
    EXPECT_EQ(solved, 50);
}

TEST(InverseKinematics, TheSameSeedGivesTheSameSolution)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    std::mt19937_64 rng(29);
    const LinkPose target = computeLinkPose(*franka, *data, "panda_hand_tcp", randomConfiguration(*franka, rng));
    std::mt19937_64 a(31), b(31);
    const IkResult ra = solveInverseKinematics(*franka, *data, "panda_hand_tcp", target, IkOptions{}, a);
    const IkResult rb = solveInverseKinematics(*franka, *data, "panda_hand_tcp", target, IkOptions{}, b);
    EXPECT_EQ(ra.q, rb.q);
    EXPECT_EQ(ra.iterations, rb.iterations);
}

TEST(InverseKinematics, ThreadsWithAWorkspaceAndAGeneratorEachShareOneModel)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    std::vector<LinkPose, Eigen::aligned_allocator<LinkPose>> targets;
    {
        auto data = franka->createData();
        std::mt19937_64 rng(43);
        for (int t = 0; t < 8; ++t)
        {
            targets.push_back(computeLinkPose(*franka, *data, "panda_hand_tcp", randomConfiguration(*franka, rng)));
        }
    }
    /* Solves every target with a workspace and a generator of its own, seeded with \p seed. */
    const auto solveAll = [&](std::uint64_t seed, std::vector<Eigen::VectorXd> &out)
    {
        auto data = franka->createData();
        std::mt19937_64 rng(seed);
        for (const LinkPose &target : targets)
        {
            out.push_back(solveInverseKinematics(*franka, *data, "panda_hand_tcp", target, IkOptions{}, rng).q);
        }
    };
    std::vector<Eigen::VectorXd> alone, first, second;
    solveAll(47, alone);
    std::thread a(solveAll, 47, std::ref(first));
    std::thread b(solveAll, 47, std::ref(second));
    a.join();
    b.join();
    EXPECT_EQ(first, alone);
    EXPECT_EQ(second, alone);
}

TEST(InverseKinematics, AnUnreachableTargetIsReportedUnsolvedWithItsBestError)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    LinkPose target;
    target.position = Eigen::Vector3d(3.0, 0.0, 0.5);  // the Panda reaches about 0.86 m from its shoulder
    IkOptions options;
    options.maxRestarts = 5;
    std::mt19937_64 rng(37);
    const IkResult r = solveInverseKinematics(*franka, *data, "panda_hand_tcp", target, options, rng);
    EXPECT_FALSE(r.solved);
    EXPECT_EQ(r.restarts, 5u);
    EXPECT_GT(r.positionError, 1.5);
    EXPECT_TRUE(franka->isWithinBounds(r.q));
    EXPECT_NEAR(computePoseError(computeLinkPose(*franka, *data, "panda_hand_tcp", r.q), target).position,
                r.positionError, 1e-12);
}

TEST(InverseKinematics, AStartOutsideTheBoundsGivesAResultInsideThem)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    LinkPose target;
    target.position = Eigen::Vector3d(3.0, 0.0, 0.5);  // unreachable: the result is the best configuration tried
    IkOptions options;
    options.maxRestarts = 0;
    options.maxIterations = 1;
    std::mt19937_64 rng(3);
    const Eigen::VectorXd outside = Eigen::VectorXd::Constant(7, 10.0);
    const IkResult r =
        solveInverseKinematics(*franka, *data, franka->findLink("panda_hand_tcp"), target, outside, options, rng);
    EXPECT_FALSE(r.solved);
    EXPECT_TRUE(franka->isWithinBounds(r.q)) << r.q.transpose();
    EXPECT_NEAR(computePoseError(computeLinkPose(*franka, *data, "panda_hand_tcp", r.q), target).position,
                r.positionError, 1e-12);
}

TEST(InverseKinematics, BadInputsAreRefusedNamingWhatIsWrong)
{
    const auto franka = ompl_kef::catalogue::loadRobot("franka");
    auto data = franka->createData();
    std::mt19937_64 rng(41);
    const LinkPose target;
    const IkOptions options;
    expectThrowNaming([&] { solveInverseKinematics(*franka, *data, "panda_toe", target, options, rng); }, "panda_toe");
    expectThrowNaming([&]
                      { solveInverseKinematics(*franka, *data, 0, target, Eigen::VectorXd::Zero(2), options, rng); },
                      "2 entries");
    LinkPose nonFinite;
    nonFinite.position.x() = INFINITY;
    expectThrowNaming([&] { solveInverseKinematics(*franka, *data, 0, nonFinite, options, rng); }, "finite");
    LinkPose notUnit;
    notUnit.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
    expectThrowNaming([&] { solveInverseKinematics(*franka, *data, 0, notUnit, options, rng); }, "norm 2");
    IkOptions negative;
    negative.positionTolerance = -1.0;
    expectThrowNaming([&] { solveInverseKinematics(*franka, *data, 0, target, negative, rng); }, "tolerance");
    const auto arm = ompl_kef::catalogue::paper2LinkArm();
    expectThrowNaming([&] { solveInverseKinematics(*arm, *data, 0, target, options, rng); }, "another model");
}
