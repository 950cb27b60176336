/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Energy-aware inverse kinematics on the Franka: the goal chosen satisfies the pose, the bounds and the validity
// function, its flow never raises the objective, and it is never farther by the discrete geodesic than the IK
// solution of least objective; with the shipped neural field, without a field (straight-line metric length), with
// a free tool axis, and with a Euclidean test field whose constrained minimum is known (KKT). Bad input refused.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/planners/EnergyAwareGoal.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/robots/LinkJacobian.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../SanitizedBuild.h"

namespace rb = ompl_kef::robots;
namespace pl = ompl_kef::planners;

namespace
{
    const char *const TOOL = "panda_hand_tcp";

    /** U(q1, q2) = |q1 - q2| (Euclidean joint distance): its constrained minimum is the point of the pose's
        self-motion nearest to the start. */
    class EuclideanField : public ompl_kef::field::PairwiseEnergyField
    {
    public:
        explicit EuclideanField(unsigned int n) : n_(n) {}
        unsigned int dimension() const override { return n_; }
        double value(const Eigen::Ref<const Eigen::VectorXd> &q1,
                     const Eigen::Ref<const Eigen::VectorXd> &q2) const override
        {
            return (q1 - q2).norm();
        }
        bool gradient(const Eigen::Ref<const Eigen::VectorXd> &q1, const Eigen::Ref<const Eigen::VectorXd> &q2,
                      Eigen::Ref<Eigen::VectorXd> g) const override
        {
            const double d = (q1 - q2).norm();
            if (!(d > 0.0))
            {
                return false;
            }
            g = (q1 - q2) / d;
            return true;
        }

    private:
        unsigned int n_;
    };

    /** A pose problem of the Franka's tool: a start, the target pose of another configuration and IK solutions
        of it from random starts (seeded). */
    struct Problem
    {
        rb::RobotModelConstPtr robot;
        int link{0};
        Eigen::VectorXd start;
        rb::LinkPose target;
        std::vector<Eigen::VectorXd> candidates;
    };

    Problem makeProblem(unsigned int seed, std::size_t count, rb::FreeAxis axis = rb::FreeAxis::NONE)
    {
        Problem p;
        p.robot = ompl_kef::catalogue::loadRobot("franka");
        p.link = rb::linkIndexOrThrow(*p.robot, TOOL);
        const auto data = p.robot->createData();
        std::mt19937_64 rng(seed);
        const Eigen::VectorXd lo = p.robot->lowerBounds().array() + 0.2;
        const Eigen::VectorXd hi = p.robot->upperBounds().array() - 0.2;
        p.start = ompl_kef::util::uniformInBox(rng, lo, hi);
        p.target = rb::computeLinkPose(*p.robot, *data, p.link, ompl_kef::util::uniformInBox(rng, lo, hi));
        rb::IkOptions ik;
        ik.freeAxis = axis;
        while (p.candidates.size() < count)
        {
            const rb::IkResult r = rb::solveInverseKinematics(*p.robot, *data, p.link, p.target, ik, rng);
            if (r.solved)
            {
                p.candidates.push_back(r.q);
            }
        }
        return p;
    }

    const ompl_kef::neural::NeuralModel &shippedModel()
    {
        static const ompl_kef::neural::NeuralModel model =
            ompl_kef::catalogue::loadNeuralModel(std::string(OMPL_KEF_SOURCE_DIR) + "/models/franka.kefnn", "franka");
        return model;
    }

    /** The checks every chosen goal passes. */
    void expectAGoodGoal(const Problem &p, const pl::EnergyAwareGoal &g, const pl::EnergyAwareGoalOptions &o,
                         rb::FreeAxis axis, const ompl_kef::field::PairwiseEnergyField *field)
    {
        const auto data = p.robot->createData();
        const rb::PoseError e =
            rb::computePoseError(rb::computeLinkPose(*p.robot, *data, p.link, g.goal), p.target, axis);
        EXPECT_LE(e.position, o.positionTolerance);
        EXPECT_LE(e.orientation, o.orientationTolerance);
        EXPECT_TRUE(p.robot->isWithinBounds(g.goal));
        ASSERT_LE(g.candidateIndex, p.candidates.size());
        EXPECT_EQ(g.fromStartSeed, g.candidateIndex == p.candidates.size());
        ASSERT_EQ(g.candidateInitialValues.size(), p.candidates.size());
        ASSERT_EQ(g.candidateFlowedValues.size(), p.candidates.size());
        ASSERT_EQ(g.candidateGeodesicLengths.size(), p.candidates.size());
        for (std::size_t i = 0; i < p.candidates.size(); ++i)
        {
            EXPECT_LE(g.candidateFlowedValues[i], g.candidateInitialValues[i]) << "candidate " << i;
        }
        const double value = field != nullptr ? field->value(g.goal, p.start)
                                              : rb::segmentMetricLength(*p.robot, *data, p.start, g.goal);
        EXPECT_NEAR(g.fieldValue, value, 1e-6 * value);
        const double geodesic = rb::minimizeDiscreteGeodesic(*p.robot, {p.start, g.goal}, o.geodesic).metricLength;
        EXPECT_NEAR(g.geodesicLength, geodesic, 1e-9 * geodesic);
        // Never farther than the IK solution of least objective.
        const auto best = static_cast<std::size_t>(
            std::min_element(g.candidateInitialValues.begin(), g.candidateInitialValues.end()) -
            g.candidateInitialValues.begin());
        const double bestLength =
            rb::minimizeDiscreteGeodesic(*p.robot, {p.start, p.candidates[best]}, o.geodesic).metricLength;
        EXPECT_LE(g.geodesicLength, bestLength * (1.0 + 1e-12));
    }

    double minimum(const std::vector<double> &v)
    {
        return *std::min_element(v.begin(), v.end());
    }
}  // namespace

TEST(EnergyAwareGoal, NeuralFieldFlowLowersTheFieldOnThePose)
{
    const Problem p = makeProblem(1, 4);
    const auto *field = shippedModel().field.get();
    pl::EnergyAwareGoalOptions o;
    const pl::EnergyAwareGoal g =
        pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE, p.start, p.candidates, field, {}, o);
    expectAGoodGoal(p, g, o, rb::FreeAxis::NONE, field);
    EXPECT_GT(g.flowSteps, 0u);
    EXPECT_LT(minimum(g.candidateFlowedValues), minimum(g.candidateInitialValues) * (1.0 - 1e-3))
        << "the flow did not lower the best field value";
}

TEST(EnergyAwareGoal, TheGeodesicStageNeverLengthensAndTheStartSeedLiesOnThePose)
{
    const auto *field = shippedModel().field.get();
    int seeds = 0;
    // Its discrete geodesics run about 140 times slower under the sanitizers (7 minutes for the three problems):
    // there, problem 8 only (the one whose start seed reaches the pose) and 3 refinement steps.
#ifdef OMPL_KEF_SANITIZED
    const unsigned int first = 8, last = 9, steps = 3;
#else
    const unsigned int first = 7, last = 10, steps = pl::EnergyAwareGoalOptions().geodesicRefinementSteps;
#endif
    for (unsigned int problem = first; problem < last; ++problem)
    {
        const Problem p = makeProblem(problem, 2);
        pl::EnergyAwareGoalOptions o;
        o.geodesicRefinementSteps = steps;
        const pl::EnergyAwareGoal with = pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE,
                                                                   p.start, p.candidates, field, {}, o);
        expectAGoodGoal(p, with, o, rb::FreeAxis::NONE, field);
        o.geodesicRefinementSteps = 0;
        const pl::EnergyAwareGoal without = pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE,
                                                                      p.start, p.candidates, field, {}, o);
        EXPECT_FALSE(without.geodesicRefined);
        EXPECT_LE(with.geodesicLength, without.geodesicLength);
        EXPECT_EQ(with.geodesicRefined, with.geodesicLength < without.geodesicLength);
        if (with.startSeed.size() > 0)  // the seed's steps can stall at a joint limit: then it is dropped
        {
            ++seeds;
            const auto data = p.robot->createData();
            const rb::PoseError e =
                rb::computePoseError(rb::computeLinkPose(*p.robot, *data, p.link, with.startSeed), p.target);
            EXPECT_LE(e.position, o.positionTolerance);
            EXPECT_LE(e.orientation, o.orientationTolerance);
            EXPECT_TRUE(p.robot->isWithinBounds(with.startSeed));
        }
        else
        {
            EXPECT_FALSE(with.fromStartSeed);
        }
        o.seedFromStart = false;
        const pl::EnergyAwareGoal unseeded = pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE,
                                                                       p.start, p.candidates, field, {}, o);
        EXPECT_EQ(unseeded.startSeed.size(), 0);
        EXPECT_FALSE(unseeded.fromStartSeed);
        EXPECT_LT(unseeded.candidateIndex, p.candidates.size());
    }
    EXPECT_GT(seeds, 0) << "no start seed reached the pose, so this checks nothing of it";
}

TEST(EnergyAwareGoal, WithoutAFieldFlowsTheStraightLineMetricLength)
{
    const Problem p = makeProblem(2, 3);
    pl::EnergyAwareGoalOptions o;
    const pl::EnergyAwareGoal g = pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE, p.start,
                                                            p.candidates, nullptr, {}, o);
    expectAGoodGoal(p, g, o, rb::FreeAxis::NONE, nullptr);
    EXPECT_LT(minimum(g.candidateFlowedValues), minimum(g.candidateInitialValues) * (1.0 - 1e-3));
}

TEST(EnergyAwareGoal, AFreeToolAxisIsKeptFree)
{
    const Problem p = makeProblem(3, 3, rb::FreeAxis::Z);
    pl::EnergyAwareGoalOptions o;
    const pl::EnergyAwareGoal g =
        pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::Z, p.start, p.candidates, nullptr, {}, o);
    expectAGoodGoal(p, g, o, rb::FreeAxis::Z, nullptr);
    EXPECT_LT(minimum(g.candidateFlowedValues), minimum(g.candidateInitialValues) * (1.0 - 1e-3));
}

TEST(EnergyAwareGoal, ReachesTheConstrainedMinimumOfAEuclideanField)
{
    // With U = |q - start| the flow ends where q - start is orthogonal to the self-motions of the pose (the
    // projection of the gradient onto the task Jacobian's null space vanishes); this problem's minimum is inside the
    // bounds.
    const Problem p = makeProblem(4, 2);
    const EuclideanField field(7);
    pl::EnergyAwareGoalOptions o;
    o.maxFlowSteps = 400;
    o.minStep = 1e-5;
    o.relativeDecrease = 0.0;
    o.geodesicRefinementSteps = 0;  // that stage leaves the field's minimum for the geodesic's
    const pl::EnergyAwareGoal g =
        pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE, p.start, p.candidates, &field, {}, o);
    expectAGoodGoal(p, g, o, rb::FreeAxis::NONE, &field);
    const auto data = p.robot->createData();
    rb::LinkJacobian J;
    rb::computeGeometricJacobian(*p.robot, *data, p.link, g.goal, J);
    const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(7, 7) - J.completeOrthogonalDecomposition().pseudoInverse() * J;
    const Eigen::VectorXd gradient = (g.goal - p.start).normalized();
    const bool atBound =
        ((g.goal - p.robot->lowerBounds()).minCoeff() < 1e-6) || ((p.robot->upperBounds() - g.goal).minCoeff() < 1e-6);
    ASSERT_FALSE(atBound) << "this problem's minimum is at a joint limit, so the test checks no stationarity";
    EXPECT_LT((N * gradient).norm(), 1e-2) << "not stationary on the self-motion: " << (N * gradient).transpose();
    EXPECT_LT(g.fieldValue, minimum(g.candidateInitialValues));
}

TEST(EnergyAwareGoal, TheFlowStaysWhereTheValidityFunctionAllows)
{
    // Half of the self-motion forbidden: joint 1 may not exceed its value at the best candidate plus 0.05 rad.
    const Problem p = makeProblem(5, 3);
    const double cap = p.candidates[0][0] + 0.05;
    int calls = 0;
    const auto validity = [&](const Eigen::VectorXd &q)
    {
        ++calls;
        return q[0] <= cap;
    };
    pl::EnergyAwareGoalOptions o;
    const pl::EnergyAwareGoal g = pl::chooseEnergyAwareGoal(*p.robot, p.link, p.target, rb::FreeAxis::NONE, p.start,
                                                            p.candidates, nullptr, validity, o);
    EXPECT_GT(calls, 0);
    EXPECT_LE(g.goal[0], cap);
}

TEST(EnergyAwareGoal, RefusesBadInput)
{
    const Problem p = makeProblem(6, 1);
    const pl::EnergyAwareGoalOptions o;
    const auto choose = [&](const Eigen::VectorXd &start, const std::vector<Eigen::VectorXd> &candidates,
                            const ompl_kef::field::PairwiseEnergyField *field, int link,
                            const pl::EnergyAwareGoalOptions &options,
                            const std::function<bool(const Eigen::VectorXd &)> &validity = {})
    {
        return pl::chooseEnergyAwareGoal(*p.robot, link, p.target, rb::FreeAxis::NONE, start, candidates, field,
                                         validity, options);
    };
    const auto expectRefused = [](const std::function<void()> &call, const std::string &needle)
    {
        try
        {
            call();
            ADD_FAILURE() << "accepted; expected a refusal naming '" << needle << "'";
        }
        catch (const ompl_kef::util::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectRefused([&] { choose(p.start, {}, nullptr, p.link, o); }, "no candidates");
    expectRefused([&] { choose(Eigen::VectorXd::Zero(3), p.candidates, nullptr, p.link, o); }, "the start has 3");
    Eigen::VectorXd nan = p.candidates[0];
    nan[3] = std::numeric_limits<double>::quiet_NaN();
    expectRefused([&] { choose(p.start, {p.candidates[0], nan}, nullptr, p.link, o); }, "candidate 1");
    Eigen::VectorXd outside = p.start;
    outside[1] = p.robot->upperBounds()[1] + 0.5;
    expectRefused([&] { choose(outside, p.candidates, nullptr, p.link, o); }, "outside the joint bounds");
    expectRefused([&] { choose(p.start, p.candidates, nullptr, 9999, o); }, "link index 9999");
    const EuclideanField planarField(2);
    expectRefused([&] { choose(p.start, p.candidates, &planarField, p.link, o); }, "a field of 2 joints");
    pl::EnergyAwareGoalOptions bad;
    bad.positionTolerance = -1.0;
    expectRefused([&] { choose(p.start, p.candidates, nullptr, p.link, bad); }, "tolerances");
    bad = o;
    bad.minStep = 1.0;
    expectRefused([&] { choose(p.start, p.candidates, nullptr, p.link, bad); }, "minStep");
    expectRefused([&]
                  { choose(p.start, p.candidates, nullptr, p.link, o, [](const Eigen::VectorXd &) { return false; }); },
                  "none of the 1 candidates is usable");
}
