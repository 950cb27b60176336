/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The neural field steers the informed sampler: a guide tube of metric radius around the field's (repaired)
// gradient flow, and the flow's path as the sampler's first samples.

#include <gtest/gtest.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/planners/InLoopRefinement.h>
#include <ompl_kef/planners/NeuralGuide.h>
#include <ompl_kef/util/Exception.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "TestTimeScale.h"

using namespace ompl_kef;

namespace
{
    field::PairwiseEnergyFieldConstPtr shippedPlanar2Field()
    {
        return catalogue::loadNeuralModel(std::string(OMPL_KEF_SOURCE_DIR) + "/models/planar2.kefnn", "planar2").field;
    }

    /** planar2, energy objective, the shipped neural field as the field heuristic, BIT*. */
    struct Guided
    {
        explicit Guided(const std::string &sceneYaml)
            : robot(catalogue::loadRobot("planar2")),
              ks(robot),
              heuristic(std::make_shared<base::FieldHeuristic>(shippedPlanar2Field()))
        {
            ks.setStartAndGoal(start, goal);
            ks.setObjectiveName("energy");
            ks.setPlannerName("BITstar");
            const auto checker =
                catalogue::makeCollisionChecker("planar2", robot, collision::parseScene(sceneYaml, "kef.yaml", ""));
            ks.setStateValidityChecker(
                std::make_shared<collision::CollisionValidityChecker>(ks.getSpaceInformation(), checker));
            ks.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
            ks.setHeuristic(base::HeuristicMode::FIELD, heuristic);
        }

        ompl::base::InformedSamplerPtr sampler()
        {
            return ks.getOptimizationObjective()->allocInformedStateSampler(ks.getProblemDefinition(), 100);
        }

        const Eigen::Vector2d start{-0.5, -0.8};
        const Eigen::Vector2d goal{2.5, 2.0};
        robots::RobotModelConstPtr robot;
        catalogue::KefSetup ks;
        base::FieldHeuristicPtr heuristic;
    };

    /** The second moment about \p centre of \p draws tube draws of \p g's sampler within distance 6 radius of
        \p centre (a guide of one point) in the norm of \p m, and how many of the draws were within. */
    Eigen::Matrix2d tubeCovariance(Guided &g, const Eigen::Vector2d &centre, const Eigen::Matrix2d &m, double radius,
                                   int draws, int &within)
    {
        auto sampler = g.sampler();
        ompl::base::ScopedState<> state(g.ks.getSpaceInformation());
        const ompl::base::Cost infinite(std::numeric_limits<double>::infinity());
        Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
        within = 0;
        for (int i = 0; i < draws; ++i)
        {
            EXPECT_TRUE(sampler->sampleUniform(state.get(), infinite));
            const Eigen::Vector2d d = base::stateVector(state.get(), 2) - centre;
            if (std::sqrt(d.dot(m * d)) <= 6.0 * radius)  // leaves out the rare draws from the joint box
            {
                second += d * d.transpose();
                ++within;
            }
        }
        return second / within;
    }
}  // namespace

TEST(NeuralGuide, MetricTubeDrawsHaveCovarianceRadiusSquaredTimesTheInverseMetric)
{
    Guided g("");
    g.ks.setNeuralGuide(false);
    const Eigen::Vector2d centre(0.3, 1.1);
    const double radius = 0.05;
    auto data = g.robot->createData();
    const Eigen::Matrix2d mass = robots::computeMassMatrix(*g.robot, *data, centre);
    const Eigen::Matrix2d expected = radius * radius * mass.inverse();
    const Eigen::Matrix2d joint = radius * radius * Eigen::Matrix2d::Identity();
    // The oracle tells the two tubes apart: r^2 M^-1 is far from r^2 I here.
    ASSERT_GT((expected - joint).norm(), 0.5 * expected.norm());

    constexpr int DRAWS = 20000;  // relative error of a second moment ~ sqrt(2 / DRAWS) = 1%
    ompl::RNG::setSeed(7);
    g.heuristic->setGuide({centre, centre}, radius, 0.999, base::GuideTube::METRIC);
    g.ks.setup();
    int within = 0;
    const Eigen::Matrix2d metric = tubeCovariance(g, centre, mass, radius, DRAWS, within);
    EXPECT_GT(within, 0.99 * DRAWS);
    EXPECT_LT((metric - expected).norm(), 0.05 * expected.norm()) << metric << "\nexpected\n" << expected;

    g.heuristic->setGuide({centre, centre}, radius, 0.999, base::GuideTube::JOINT);
    EXPECT_EQ(g.heuristic->guideTube(), base::GuideTube::JOINT);
    const Eigen::Matrix2d isotropic = tubeCovariance(g, centre, Eigen::Matrix2d::Identity(), radius, DRAWS, within);
    EXPECT_GT(within, 0.99 * DRAWS);
    EXPECT_LT((isotropic - joint).norm(), 0.05 * joint.norm()) << isotropic;
}

TEST(NeuralGuide, SeedStatesComeFirstInOrderAndOnlyValidOnes)
{
    Guided g("");
    g.ks.setNeuralGuide(false);
    // Joints beyond 2 rad on the first joint are "in collision"; the joint box is [-pi, pi]^2.
    g.ks.setStateValidityChecker([](const ompl::base::State *s) { return base::stateVector(s, 2)[0] < 2.0; });
    const std::vector<Eigen::VectorXd> seeds{Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(2.5, 0.0),
                                             Eigen::Vector2d(-0.3, 0.4), Eigen::Vector2d(0.0, 9.0),
                                             Eigen::Vector2d(0.5, -0.5)};
    g.heuristic->setSeedStates(seeds);
    g.ks.setup();
    const ompl::base::Cost infinite(std::numeric_limits<double>::infinity());
    ompl::base::ScopedState<> state(g.ks.getSpaceInformation());
    for (int pass = 0; pass < 2; ++pass)  // each sampler returns them once
    {
        auto sampler = g.sampler();
        for (const std::size_t i : {0u, 2u, 4u})
        {
            ASSERT_TRUE(sampler->sampleUniform(state.get(), infinite));
            EXPECT_EQ(base::stateVector(state.get(), 2), seeds[i]) << "seed " << i;
        }
        // Then the usual draws: none is a seed (they come from a continuous distribution).
        for (int k = 0; k < 20; ++k)
        {
            ASSERT_TRUE(sampler->sampleUniform(state.get(), infinite));
            for (const Eigen::VectorXd &seed : seeds)
            {
                EXPECT_NE(base::stateVector(state.get(), 2), seed);
            }
        }
    }
    EXPECT_THROW(g.heuristic->setSeedStates({Eigen::Vector3d(0.0, 0.0, 0.0)}), util::Exception);
    EXPECT_THROW(g.heuristic->setSeedStates({Eigen::Vector2d(0.0, std::nan(""))}), util::Exception);
}

TEST(NeuralGuide, AnEmptyCostShellEndsTheCallUnderANeuralField)
{
    // BIT* asks for up to UINT_MAX draws a call; under a neural field the sampler makes at most
    // PAIRWISE_FIELD_SHELL_LIMIT * PAIRWISE_FIELD_DRAW_LIMIT, so a shell no state is in ends the call (false).
    Guided g("");
    g.ks.setNeuralGuide(false);
    g.ks.setup();
    auto sampler = g.ks.getOptimizationObjective()->allocInformedStateSampler(g.ks.getProblemDefinition(),
                                                                              std::numeric_limits<unsigned int>::max());
    ompl::base::ScopedState<> state(g.ks.getSpaceInformation());
    const ompl::base::Cost cost(20.0);  // above the straight line's 16.8: the hyperspheroid is not empty
    EXPECT_FALSE(sampler->sampleUniform(state.get(), cost, cost));
}

TEST(NeuralGuide, KefSetupGuidesANeuralFieldHeuristicByDefault)
{
    Guided g("");
    EXPECT_TRUE(g.ks.usesNeuralGuide());
    EXPECT_FALSE(g.heuristic->hasGuide());
    g.ks.setup();
    ASSERT_TRUE(g.heuristic->hasGuide());
    EXPECT_EQ(g.heuristic->guideTube(), base::GuideTube::METRIC);
    EXPECT_DOUBLE_EQ(g.heuristic->guideFraction(), planners::NeuralGuideOptions().fraction);
    EXPECT_DOUBLE_EQ(g.heuristic->guideRadius(), planners::NeuralGuideOptions().radius);
    const planners::NeuralGuideResult &guide = g.ks.neuralGuideResult();
    ASSERT_TRUE(guide.valid);  // free space: the flow itself
    EXPECT_FALSE(guide.repaired);
    EXPECT_EQ(guide.path.front(), Eigen::VectorXd(g.start));
    EXPECT_EQ(guide.path.back(), Eigen::VectorXd(g.goal));
    // Oracle: the converged fast-marching geodesic length 12.8803; the shipped model's flow is within 1%.
    EXPECT_LT(g.ks.metricLength(guide.path), 12.8803 * 1.01);
    EXPECT_EQ(g.heuristic->seedStates().size(), guide.seeds);
    EXPECT_GT(guide.seeds, 10u);

    g.ks.setNeuralGuide(false);
    g.ks.setup();
    EXPECT_FALSE(g.heuristic->hasGuide());
    EXPECT_TRUE(g.heuristic->seedStates().empty());

    // A guide the user set on the field before is the user's.
    auto own = std::make_shared<base::FieldHeuristic>(shippedPlanar2Field());
    own->setGuide({g.start, g.goal}, 0.2, 0.3);
    g.ks.setHeuristic(base::HeuristicMode::FIELD, own);
    g.ks.setNeuralGuide(true);
    g.ks.setup();
    EXPECT_EQ(own->guideTube(), base::GuideTube::JOINT);
    EXPECT_DOUBLE_EQ(own->guideRadius(), 0.2);
    EXPECT_TRUE(own->seedStates().empty());
}

TEST(NeuralGuide, AmongObstaclesTheGuideIsTheRepairedFlowAndItsSeedsAreValid)
{
    // The neural field knows no obstacle; the disc lies on the obstacle-free geodesic.
    Guided g("cspace_obstacles:\n  - {type: ball, center: [-0.95, 1.6], radius: 0.35}\n");
    g.ks.setup();
    const planners::NeuralGuideResult &guide = g.ks.neuralGuideResult();
    ASSERT_TRUE(guide.valid);
    EXPECT_TRUE(guide.repaired);
    const ompl::base::SpaceInformationPtr &si = g.ks.getSpaceInformation();
    ompl::base::ScopedState<> a(si), b(si);
    for (std::size_t i = 1; i < guide.path.size(); ++i)
    {
        base::stateVector(a.get(), 2) = guide.path[i - 1];
        base::stateVector(b.get(), 2) = guide.path[i];
        ASSERT_TRUE(si->checkMotion(a.get(), b.get())) << "segment " << i;
    }
    for (const Eigen::VectorXd &seed : g.heuristic->seedStates())
    {
        base::stateVector(a.get(), 2) = seed;
        EXPECT_TRUE(si->isValid(a.get()));
    }
    EXPECT_EQ(g.heuristic->seedStates().size(), guide.seeds);
    EXPECT_GT(guide.seeds, 10u);
}

TEST(NeuralGuide, DensifiedPathKeepsSpacingAndLongSegments)
{
    const robots::JointPath path{Eigen::Vector2d(0.0, 0.0),  Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0.02, 0.0),
                                 Eigen::Vector2d(0.03, 0.0), Eigen::Vector2d(0.03, 1.0), Eigen::Vector2d(0.04, 1.0)};
    const robots::JointPath out = planners::densifiedPath(path, 0.25);
    // The corner before the long segment, three points cutting it into four pieces of 0.25, and its end.
    ASSERT_EQ(out.size(), 5u);
    EXPECT_EQ(out[0], path[3]);
    for (int k = 1; k <= 3; ++k)
    {
        EXPECT_NEAR((out[k] - Eigen::Vector2d(0.03, 0.25 * k)).norm(), 0.0, 1e-12) << k;
    }
    EXPECT_EQ(out[4], path[4]);
    EXPECT_TRUE(planners::densifiedPath({path.front(), path.back()}, 10.0).empty());
    EXPECT_THROW(planners::densifiedPath(path, 0.0), util::Exception);
    planners::NeuralGuideOptions bad;
    bad.fraction = 1.0;
    Guided g("");
    EXPECT_THROW(planners::setNeuralGuide(*g.heuristic, g.ks.getSpaceInformation(), *g.robot, g.start, g.goal, bad),
                 util::Exception);
}

TEST(NeuralGuide, InLoopRefinementFeedsARefinedBestSolutionBackAsSeeds)
{
    Guided g("");
    g.ks.setNeuralGuide(false);
    g.ks.setup();
    const std::vector<Eigen::VectorXd> initial{Eigen::Vector2d(0.1, 0.2)};
    g.heuristic->setSeedStates(initial);
    planners::InLoopRefinementOptions options;
    options.timeShare = 0.5;
    planners::InLoopRefinement refinement(g.ks.getSpaceInformation(), g.robot, g.heuristic, options);
    const robots::JointPath line{g.start, g.goal};
    const double length = g.ks.metricLength(line);
    // Nothing to spend yet: the budget is half of the run's time so far.
    refinement.onSolution(line, length);
    EXPECT_EQ(refinement.refinements(), 0u);
    refinement.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    refinement.onSolution(line, length);
    ASSERT_EQ(refinement.refinements(), 1u);
    EXPECT_LT(refinement.bestRefinedLength(), length);  // the straight line is no geodesic of planar2
    const std::vector<Eigen::VectorXd> seeds = g.heuristic->seedStates();
    ASSERT_GT(seeds.size(), initial.size());
    EXPECT_EQ(seeds.front(), initial.front());
    ompl::base::ScopedState<> state(g.ks.getSpaceInformation());
    for (const Eigen::VectorXd &seed : seeds)
    {
        base::stateVector(state.get(), 2) = seed;
        EXPECT_TRUE(g.ks.getSpaceInformation()->isValid(state.get()));
    }
    // Only a better solution is refined; a new run starts from the initial seeds.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    refinement.onSolution(line, length * 1.5);
    EXPECT_EQ(refinement.refinements(), 1u);
    refinement.start();
    EXPECT_EQ(g.heuristic->seedStates().size(), initial.size());
    EXPECT_EQ(refinement.refinements(), 0u);
    // A run whose time is up gets no refinement, whatever its share.
    planners::InLoopRefinementOptions ending = options;
    ending.runTime = 0.01;
    planners::InLoopRefinement late(g.ks.getSpaceInformation(), g.robot, g.heuristic, ending);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    late.onSolution(line, length);
    EXPECT_EQ(late.refinements(), 0u);
    options.timeShare = 1.0;
    EXPECT_THROW(planners::InLoopRefinement(g.ks.getSpaceInformation(), g.robot, g.heuristic, options),
                 util::Exception);
    EXPECT_THROW(planners::InLoopRefinement(g.ks.getSpaceInformation(), g.robot, nullptr), util::Exception);
}
