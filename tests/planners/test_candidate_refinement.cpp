/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/planners/CandidateRefinement.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <iostream>

#include "TestTimeScale.h"
#include "planners/PlanarProblem.h"

using ompl_kef::planners::CandidateRefinement;
using ompl_kef::planners::CandidateRefinementOptions;
using ompl_kef::planners::CandidateRefinementReport;
using ompl_kef::planners::CandidateSource;
using ompl_kef::robots::JointPath;

namespace
{
    /** One C-space disc, centre (1.0, 0.5), radius 0.6, across the paper query's straight line: a path passes it
        below or above, two homotopy classes. */
    bool outsideCandidateDisc(const Eigen::VectorXd &q)
    {
        return std::hypot(q[0] - 1.0, q[1] - 0.5) > 0.6;
    }

    std::shared_ptr<ompl_kef::catalogue::KefSetup> candidateDiscSetup()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        auto ks = kef_test::paperSetup("RRTstar");
        ks->setStateValidityChecker(
            [](const ompl::base::State *s)
            {
                const double *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                return outsideCandidateDisc(Eigen::Vector2d(v[0], v[1]));
            });
        ks->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        ks->setup();
        return ks;
    }

    /** Round the disc on its lower side. */
    JointPath belowDisc()
    {
        return {kef_test::paperStart(), Eigen::Vector2d(1.0, -0.3), Eigen::Vector2d(2.0, 0.5), kef_test::paperGoal()};
    }

    /** Round the disc on its upper side. */
    JointPath aboveDisc()
    {
        return {kef_test::paperStart(), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 1.3), kef_test::paperGoal()};
    }

    /** +1 when \p path passes the disc above (where it crosses x = 1.0, y > 0.5), -1 below. */
    int sideOfDisc(const JointPath &path)
    {
        for (std::size_t k = 1; k < path.size(); ++k)
        {
            const Eigen::VectorXd &a = path[k - 1], &b = path[k];
            if ((a[0] - 1.0) * (b[0] - 1.0) <= 0.0 && a[0] != b[0])
            {
                const double y = a[1] + (1.0 - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
                return y > 0.5 ? 1 : -1;
            }
        }
        return 0;
    }

    double refinedAlone(const std::shared_ptr<ompl_kef::catalogue::KefSetup> &ks, JointPath path)
    {
        ompl_kef::planners::MetricPathRefinerOptions o;
        o.timeLimit = kef_test::planTime(2.0);
        ompl_kef::planners::MetricPathRefiner refiner(ks->getSpaceInformation(), ks->robot(), o);
        return refiner.refine(path).metricLength;
    }
}  // namespace

TEST(CandidateRefinement, ReturnsTheBetterHomotopyClass)
{
    const auto ks = candidateDiscSetup();
    CandidateRefinement probe(ks->getSpaceInformation(), ks->robot());
    ompl_kef::planners::MetricPathRefiner check(ks->getSpaceInformation(), ks->robot());
    ASSERT_EQ(check.checkPath(belowDisc()), "");
    ASSERT_EQ(check.checkPath(aboveDisc()), "");
    ASSERT_EQ(sideOfDisc(belowDisc()), -1);
    ASSERT_EQ(sideOfDisc(aboveDisc()), 1);
    // The oracle: each class refined on its own.
    const double below = refinedAlone(ks, belowDisc()), above = refinedAlone(ks, aboveDisc());
    std::cout << "refined alone: below " << below << ", above " << above << std::endl;
    ASSERT_GT(std::abs(below - above), 0.01 * std::min(below, above));  // the classes differ
    const bool aboveBetter = above < below;
    const JointPath worse = aboveBetter ? belowDisc() : aboveDisc(), better = aboveBetter ? aboveDisc() : belowDisc();

    CandidateRefinementOptions o;
    o.timeLimit = kef_test::planTime(4.0);
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot(), o);
    EXPECT_TRUE(candidates.addCandidate(better, CandidateSource::INTERMEDIATE));
    EXPECT_TRUE(candidates.addCandidate(worse, CandidateSource::FINAL));  // the planner ended in the worse class
    ASSERT_EQ(candidates.size(), 2u);
    JointPath best = worse;
    const CandidateRefinementReport r = candidates.refine(best);
    ASSERT_NE(r.best, CandidateRefinementReport::npos);
    EXPECT_EQ(r.refinements, 2u);
    ASSERT_EQ(r.candidates.size(), 2u);
    EXPECT_TRUE(r.candidates[0].final);  // the final solution is refined first
    EXPECT_EQ(r.candidates[r.best].source, CandidateSource::INTERMEDIATE);
    EXPECT_TRUE(r.bestNotFinal);
    EXPECT_EQ(sideOfDisc(best), aboveBetter ? 1 : -1);
    EXPECT_NEAR(r.candidates[r.best].metricLength, std::min(below, above), 2e-3 * std::min(below, above));
    EXPECT_NEAR(r.candidates[r.best].metricLength, ks->metricLength(best), 1e-9 * ks->metricLength(best));
    EXPECT_EQ(check.checkPath(best), "");
    for (const auto &c : r.candidates)
    {
        EXPECT_TRUE(c.refined) << c.error;
        EXPECT_LE(c.metricLength, c.initialMetricLength);
    }
    // K = 1 keeps the final solution only: the worse class.
    o.maxCandidates = 1;
    CandidateRefinement one(ks->getSpaceInformation(), ks->robot(), o);
    one.addCandidate(better, CandidateSource::INTERMEDIATE);
    one.addCandidate(worse, CandidateSource::FINAL);
    ASSERT_EQ(one.size(), 1u);
    JointPath only = worse;
    const CandidateRefinementReport r1 = one.refine(only);
    EXPECT_FALSE(r1.bestNotFinal);
    EXPECT_EQ(sideOfDisc(only), aboveBetter ? -1 : 1);
}

TEST(CandidateRefinement, NearDuplicatesMergeIntoTheCheaper)
{
    const auto ks = candidateDiscSetup();
    CandidateRefinementOptions o;
    o.distinctDistance = 0.05;
    o.refiner.relax = false;  // shortcuts only: the test is about which candidates are kept
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot(), o);
    JointPath nudged = belowDisc();
    nudged[1] += Eigen::Vector2d(0.0, -0.02);  // 0.02 rad off: a near-duplicate
    JointPath moved = belowDisc();
    moved[1] += Eigen::Vector2d(0.0, -0.2);  // 0.2 rad off: distinct in the test's sense
    EXPECT_FALSE(candidates.distinct(belowDisc(), nudged));
    EXPECT_TRUE(candidates.distinct(belowDisc(), moved));
    EXPECT_TRUE(candidates.distinct(belowDisc(), aboveDisc()));
    // Resampling makes the test independent of how the states are spread along the path.
    JointPath split = belowDisc();
    split.insert(split.begin() + 1, 0.5 * (split[0] + split[1]));
    EXPECT_FALSE(candidates.distinct(belowDisc(), split));

    const double lengthNudged = ks->metricLength(nudged), lengthBelow = ks->metricLength(belowDisc());
    ASSERT_NE(lengthNudged, lengthBelow);
    EXPECT_TRUE(candidates.addCandidate(belowDisc(), CandidateSource::INTERMEDIATE));
    EXPECT_EQ(candidates.addCandidate(nudged, CandidateSource::FINAL), lengthNudged < lengthBelow);
    candidates.addCandidate(split, CandidateSource::OTHER);  // the same length up to rounding: either may stay
    EXPECT_EQ(candidates.size(), 1u);
    EXPECT_TRUE(candidates.addCandidate(aboveDisc(), CandidateSource::INTERMEDIATE));
    EXPECT_EQ(candidates.size(), 2u);
    JointPath best;
    const CandidateRefinementReport r = candidates.refine(best);
    EXPECT_EQ(r.offered, 4u);
    EXPECT_EQ(r.merged, 2u);
    ASSERT_EQ(r.candidates.size(), 2u);
    // The merged entry holds the cheapest of its three near-duplicates, with that one's source, and it stands for
    // the final solution (a near-duplicate replaces the kept path only when strictly cheaper).
    EXPECT_TRUE(r.candidates[0].final);
    const double lengthSplit = ks->metricLength(split);
    CandidateSource cheapest = lengthNudged < lengthBelow ? CandidateSource::FINAL : CandidateSource::INTERMEDIATE;
    if (lengthSplit < std::min(lengthNudged, lengthBelow))
    {
        cheapest = CandidateSource::OTHER;
    }
    EXPECT_EQ(r.candidates[0].source, cheapest);
    EXPECT_NEAR(r.candidates[0].initialMetricLength, std::min({lengthNudged, lengthBelow, ks->metricLength(split)}),
                1e-9 * lengthBelow);
    EXPECT_FALSE(r.candidates[1].final);
}

TEST(CandidateRefinement, KeepsAtMostKAndTheFinal)
{
    const auto ks = candidateDiscSetup();
    CandidateRefinementOptions o;
    o.maxCandidates = 2;
    o.refiner.relax = false;  // shortcuts only: the test is about which candidates are kept
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot(), o);
    // A longer path of the lower class, distinct from belowDisc().
    const JointPath wide = {kef_test::paperStart(), Eigen::Vector2d(1.0, -1.5), Eigen::Vector2d(2.8, 0.0),
                            kef_test::paperGoal()};
    const double lengthBelow = ks->metricLength(belowDisc()), lengthAbove = ks->metricLength(aboveDisc());
    const double lengthWide = ks->metricLength(wide);
    ASSERT_GT(lengthWide, std::max(lengthBelow, lengthAbove));
    EXPECT_TRUE(candidates.addCandidate(belowDisc(), CandidateSource::INTERMEDIATE));
    EXPECT_TRUE(candidates.addCandidate(aboveDisc(), CandidateSource::INTERMEDIATE));
    // Full: a more expensive distinct path is dropped; the final solution replaces the most expensive one.
    EXPECT_FALSE(candidates.addCandidate(wide, CandidateSource::INTERMEDIATE));
    EXPECT_TRUE(candidates.addCandidate(wide, CandidateSource::FINAL));
    EXPECT_EQ(candidates.size(), 2u);
    JointPath best;
    const CandidateRefinementReport r = candidates.refine(best);
    ASSERT_EQ(r.candidates.size(), 2u);
    EXPECT_TRUE(r.candidates[0].final);
    EXPECT_EQ(r.candidates[0].offered, 3u);
    EXPECT_NEAR(r.candidates[0].initialMetricLength, lengthWide, 1e-9 * lengthWide);
    EXPECT_FALSE(r.candidates[1].final);
    EXPECT_NEAR(r.candidates[1].initialMetricLength, std::min(lengthBelow, lengthAbove), 1e-9 * lengthBelow);
}

TEST(CandidateRefinement, TheBudgetBoundsTheRefinements)
{
    const auto ks = candidateDiscSetup();
    JointPath wide = belowDisc();
    wide[1] += Eigen::Vector2d(0.0, -0.6);
    const auto fill = [&](CandidateRefinement &c)
    {
        c.addCandidate(belowDisc(), CandidateSource::FINAL);
        c.addCandidate(aboveDisc(), CandidateSource::INTERMEDIATE);
        c.addCandidate(wide, CandidateSource::INTERMEDIATE);
        ASSERT_EQ(c.size(), 3u);
    };
    CandidateRefinementOptions o;
    o.refiner.relax = false;  // shortcuts only: each refinement ends after its attempts
    o.timeLimit = 20.0;
    o.minimumTime = 0.01;
    CandidateRefinement ample(ks->getSpaceInformation(), ks->robot(), o);
    fill(ample);
    JointPath best;
    const CandidateRefinementReport all = ample.refine(best);
    EXPECT_EQ(all.refinements, 3u);
    ASSERT_NE(all.best, CandidateRefinementReport::npos);
    EXPECT_TRUE(all.candidates[all.best].polished);  // the second pass goes on with the best
    for (std::size_t i = 0; i < all.candidates.size(); ++i)
    {
        EXPECT_EQ(all.candidates[i].polished, i == all.best) << i;
    }
    // A first pass of 0.015 s has room for one share of minimumTime: the final solution alone is refined.
    o.timeLimit = 0.03;
    CandidateRefinement screened(ks->getSpaceInformation(), ks->robot(), o);
    fill(screened);
    const CandidateRefinementReport one = screened.refine(best);
    EXPECT_EQ(one.refinements, 1u);
    ASSERT_EQ(one.candidates.size(), 3u);
    EXPECT_TRUE(one.candidates[0].refined);
    EXPECT_FALSE(one.candidates[1].refined);
    // All of 0.02 s in the first pass: room for two shares, at most two refinements, at least the final's.
    o.screenShare = 1.0;
    o.timeLimit = 0.02;
    CandidateRefinement tight(ks->getSpaceInformation(), ks->robot(), o);
    fill(tight);
    const CandidateRefinementReport r = tight.refine(best);
    EXPECT_GE(r.refinements, 1u);
    EXPECT_LE(r.refinements, 2u);
    ASSERT_EQ(r.candidates.size(), 3u);
    EXPECT_TRUE(r.candidates[0].refined);
    EXPECT_FALSE(r.candidates[2].refined);
    EXPECT_NE(r.candidates[2].error.find("budget"), std::string::npos);
    EXPECT_EQ(r.candidates[2].metricLength, r.candidates[2].initialMetricLength);
}

TEST(CandidateRefinement, StraightLineOnlyWhenValid)
{
    const auto ks = candidateDiscSetup();
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot());
    EXPECT_FALSE(candidates.addStraightLine(kef_test::paperStart(), kef_test::paperGoal()));  // through the disc
    EXPECT_EQ(candidates.size(), 0u);
    EXPECT_TRUE(candidates.addStraightLine(kef_test::paperStart(), Eigen::Vector2d(-0.5, 2.0)));
    EXPECT_EQ(candidates.size(), 1u);
}

TEST(CandidateRefinement, FieldFlowIsACandidate)
{
    const auto ks = candidateDiscSetup();
    const auto field =
        ompl_kef::catalogue::loadNeuralModel(std::string(OMPL_KEF_SOURCE_DIR) + "/models/planar2.kefnn", "planar2")
            .field;
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot());
    ASSERT_TRUE(candidates.addFieldFlow(*field, kef_test::paperStart(), kef_test::paperGoal()));
    ASSERT_EQ(candidates.size(), 1u);
    JointPath best;
    const CandidateRefinementReport r = candidates.refine(best);
    ASSERT_EQ(r.candidates.size(), 1u);
    EXPECT_EQ(r.candidates[0].source, CandidateSource::FIELD_FLOW);
    EXPECT_TRUE(r.candidates[0].refined) << r.candidates[0].error;  // so it was valid: the refiner checks first
    EXPECT_TRUE(best.front().isApprox(kef_test::paperStart()));
    EXPECT_TRUE(best.back().isApprox(kef_test::paperGoal()));
}

TEST(CandidateRefinement, BadInputIsNamed)
{
    const auto ks = candidateDiscSetup();
    CandidateRefinementOptions o;
    o.maxCandidates = 0;
    try
    {
        CandidateRefinement bad(ks->getSpaceInformation(), ks->robot(), o);
        ADD_FAILURE() << "K = 0 accepted";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("max candidates"), std::string::npos) << e.what();
    }
    o = {};
    o.timeLimit = 0.0;
    EXPECT_THROW(CandidateRefinement(ks->getSpaceInformation(), ks->robot(), o), ompl_kef::util::Exception);
    EXPECT_THROW(CandidateRefinement(nullptr, ks->robot()), ompl_kef::util::Exception);
    CandidateRefinement candidates(ks->getSpaceInformation(), ks->robot());
    try
    {
        candidates.addCandidate({kef_test::paperStart()}, CandidateSource::OTHER);
        ADD_FAILURE() << "a one-state path accepted";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("candidate path"), std::string::npos) << e.what();
    }
    EXPECT_THROW(candidates.addCandidate({kef_test::paperStart(), Eigen::Vector3d(1, 2, 3)}, CandidateSource::OTHER),
                 ompl_kef::util::Exception);
    // A candidate the refiner rejects (through the disc) is reported, not returned.
    candidates.addCandidate({kef_test::paperStart(), kef_test::paperGoal()}, CandidateSource::FINAL);
    JointPath best = {kef_test::paperStart()};
    const CandidateRefinementReport r = candidates.refine(best);
    EXPECT_EQ(r.best, CandidateRefinementReport::npos);
    EXPECT_EQ(r.refinements, 0u);
    EXPECT_EQ(best.size(), 1u);
    ASSERT_EQ(r.candidates.size(), 1u);
    EXPECT_NE(r.candidates[0].error.find("invalid"), std::string::npos) << r.candidates[0].error;
}

TEST(CandidateRefinement, SuiteRunsLogTheCandidates)
{
    ompl_kef::catalogue::BenchmarkSuiteOptions o;
    o.planners = {"BITstar"};
    o.objectives = {"energy"};
    o.heuristics = {"admissible"};
    o.runs = 2;
    o.time = kef_test::planTime(0.2);
    o.refine = kef_test::planTime(0.2);
    o.referenceGrid = 0;
    o.seed = 3;
    const auto suite = ompl_kef::catalogue::benchmarkSuite("planar2_obstacles");
    const auto value = [](const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
    {
        const auto it = run.find(key);
        return it == run.end() ? std::string() : it->second;
    };
    const auto single = ompl_kef::catalogue::runBenchmarkSuite(suite, o);
    ASSERT_EQ(single.experiment.planners.size(), 1u);
    for (const auto &run : single.experiment.planners[0].runs)
    {
        EXPECT_EQ(run.count("refine candidates INTEGER"), 0u);  // K = 1: the log as before
        EXPECT_FALSE(value(run, "refined metric length REAL").empty());
    }
    o.refineCandidates = 3;
    const auto several = ompl_kef::catalogue::runBenchmarkSuite(suite, o);
    ASSERT_EQ(several.experiment.planners.size(), 1u);
    ASSERT_EQ(several.experiment.planners[0].runs.size(), 2u);
    for (const auto &run : several.experiment.planners[0].runs)
    {
        ASSERT_EQ(value(run, "exact solution BOOLEAN"), "1");
        const int kept = std::stoi(value(run, "refine candidates INTEGER"));
        EXPECT_GE(kept, 1);
        EXPECT_LE(kept, 3);
        const std::string notFinal = value(run, "refine best not final BOOLEAN");
        EXPECT_TRUE(notFinal == "0" || notFinal == "1") << notFinal;
        EXPECT_LE(std::stod(value(run, "refined metric length REAL")),
                  std::stod(value(run, "metric length REAL")) * (1.0 + 1e-9));
    }
}
