/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/base/RiemannianStateSpace.h>
#include <ompl_kef/base/StateSpaceChecks.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "TestRobots.h"

using ompl_kef::base::RiemannianStateSpace;
namespace ob = ompl::base;

namespace
{
    std::shared_ptr<RiemannianStateSpace> planarSpace()
    {
        auto s = std::make_shared<RiemannianStateSpace>(ompl_kef::catalogue::paper2LinkArm());
        s->setup();
        return s;
    }

    Eigen::VectorXd vec(const ob::ScopedState<> &s)
    {
        return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values,
                                                 s.getSpace()->getDimension());
    }
}  // namespace

TEST(RiemannianStateSpace, OmplSanityChecksWithoutTriangleInequality)
{
    auto space = planarSpace();
    EXPECT_NO_THROW(space->sanityChecks());
    EXPECT_TRUE(space->isMetricSpace());  // fast mode: GNAT (see the class description)
    space->setExactNearestNeighbors(true);
    EXPECT_FALSE(space->isMetricSpace());  // exact mode: OMPL picks a linear scan
    EXPECT_TRUE(space->hasSymmetricDistance());
}

TEST(RiemannianStateSpace, MotionChecksAreSpacedInJointSpaceWhateverTheMetric)
{
    // OMPL's default counts a motion's checks by distance(), the metric length, against the metric extent:
    // along the elbow, planar2's light joint, that spaced them several times wider in joint space than along
    // the shoulder, and a motion of the elbow through a thin wall passed between two checks.
    auto space = planarSpace();
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        [](const ob::State *s)
        { return std::abs(s->as<ob::RealVectorStateSpace::StateType>()->values[1] - 0.3) > 0.025; });
    si->setStateValidityCheckingResolution(0.01);  // OMPL's default
    si->setup();
    ob::ScopedState<> a(space), b(space), c(space), d(space);
    a = std::vector<double>{0.0, -1.0};
    b = std::vector<double>{0.0, 1.0};  // the elbow through the wall
    c = std::vector<double>{-1.0, 0.0};
    d = std::vector<double>{1.0, 0.0};  // the shoulder, clear of it
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    EXPECT_TRUE(si->checkMotion(c.get(), d.get()));
    // Both 2-rad motions in the same number of segments, as a RealVectorStateSpace counts them.
    const double extent = space->RealVectorStateSpace::getMaximumExtent();
    const auto expected = static_cast<unsigned int>(std::ceil(2.0 / (0.01 * extent)));
    EXPECT_EQ(space->validSegmentCount(a.get(), b.get()), expected);
    EXPECT_EQ(space->validSegmentCount(c.get(), d.get()), expected);
    EXPECT_DOUBLE_EQ(space->getLongestValidSegmentLength(), 0.01 * extent);  // what OMPL prints and reads
    const double metricCount = space->distance(a.get(), b.get()) / (0.01 * space->getMaximumExtent());
    std::printf("elbow motion: %u segments (%.1f by the metric length)\n", expected, metricCount);
    EXPECT_LT(metricCount, 0.5 * expected);  // a count by the metric length would miss the wall
    // A non-finite state: OMPL's factor alone (its end check refuses it), not an overflow of ceil(inf).
    b[1] = std::nan("");
    EXPECT_EQ(space->validSegmentCount(a.get(), b.get()), 1u);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
}

TEST(RiemannianStateSpace, GnatRecallAgainstTheExactScan)
{
    // Fast mode's price: GNAT prunes with the triangle inequality, which the metric length bends. Measure how
    // many of the true 10 nearest neighbours (linear scan) GNAT returns on planar2.
    auto space = planarSpace();
    ompl::RNG::setSeed(3);
    auto sampler = space->allocDefaultStateSampler();
    std::vector<ob::State *> states(2000);
    ompl::NearestNeighborsGNAT<ob::State *> gnat;
    ompl::NearestNeighborsLinear<ob::State *> linear;
    auto dist = [&](ob::State *const &a, ob::State *const &b) { return space->distance(a, b); };
    gnat.setDistanceFunction(dist);
    linear.setDistanceFunction(dist);
    for (auto &s : states)
    {
        s = space->allocState();
        sampler->sampleUniform(s);
        gnat.add(s);
        linear.add(s);
    }
    std::size_t found = 0, total = 0;
    ob::State *q = space->allocState();
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(q);
        std::vector<ob::State *> a, b;
        gnat.nearestK(q, 10, a);
        linear.nearestK(q, 10, b);
        for (ob::State *s : b)
        {
            found += std::count(a.begin(), a.end(), s);
        }
        total += b.size();
    }
    const double recall = static_cast<double>(found) / total;
    RecordProperty("gnat_recall", std::to_string(recall));
    std::printf("GNAT 10-nearest recall on planar2: %.4f\n", recall);
    EXPECT_GE(recall, 0.95);
    space->freeState(q);
    for (auto *s : states)
    {
        space->freeState(s);
    }
}

TEST(RiemannianStateSpace, DistanceIsTheSegmentMetricLength)
{
    auto space = planarSpace();
    auto data = space->robot().createData();
    ob::ScopedState<> a(space), b(space);
    a[0] = -0.5;
    a[1] = -0.8;
    b[0] = 2.5;
    b[1] = 2.0;
    EXPECT_NEAR(space->distance(a.get(), b.get()), 16.8497, 2e-3);
    auto sampler = space->allocDefaultStateSampler();
    for (int i = 0; i < 200; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double tight = ompl_kef::robots::segmentMetricLength(space->robot(), *data, vec(a), vec(b));
        const double d = space->distance(a.get(), b.get());
        EXPECT_NEAR(d, tight, 1e-4 * tight);
        EXPECT_NEAR(space->distance(b.get(), a.get()), d, 1e-12 * (1.0 + d));
        EXPECT_EQ(space->distance(a.get(), a.get()), 0.0);
        EXPECT_LE(d, space->getMaximumExtent());
    }
}

TEST(RiemannianStateSpace, InterpolationIsConsistentWithDistance)
{
    // The metric length of a straight segment is additive along it: d(a, m) + d(m, b) = d(a, b).
    auto space = planarSpace();
    ob::ScopedState<> a(space), b(space), m(space);
    auto sampler = space->allocDefaultStateSampler();
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double t = (i + 0.5) / 100.0;
        space->interpolate(a.get(), b.get(), t, m.get());
        const double dab = space->distance(a.get(), b.get());
        // Each of the three lengths carries the 1e-4 quadrature tolerance.
        EXPECT_NEAR(space->distance(a.get(), m.get()) + space->distance(m.get(), b.get()), dab, 3e-4 * dab);
    }
}

TEST(RiemannianStateSpace, TriangleInequalityFails)
{
    // The straight-segment length is not a metric: the reason exact mode (setExactNearestNeighbors(true)) reports
    // isMetricSpace() == false and gets a linear-scan structure instead of GNAT, whose pruning assumes it.
    auto space = planarSpace();
    ob::ScopedState<> a(space), b(space), c(space);
    a[0] = -0.5;
    a[1] = -0.8;
    c[0] = 2.5;
    c[1] = 2.0;
    bool violated = false;
    auto sampler = space->allocDefaultStateSampler();
    for (int i = 0; i < 2000 && !violated; ++i)
    {
        sampler->sampleUniform(b.get());
        // By far more than the quadrature tolerance: a genuine violation, not rounding.
        violated = space->distance(a.get(), c.get()) >
                   1.05 * (space->distance(a.get(), b.get()) + space->distance(b.get(), c.get()));
    }
    EXPECT_TRUE(violated);
}

TEST(RiemannianStateSpace, ConstantMetricMatchesTheExactDistance)
{
    auto robot = kef_test::constantRobot();
    auto space = std::make_shared<RiemannianStateSpace>(robot);
    space->setup();
    // Eigenvalues of [[4, 1], [1, 2]] are 3 -+ sqrt(2); the bounds bracket them within the 2% margin.
    EXPECT_NEAR(space->metricBounds().lambdaMinFound, 3.0 - std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(space->metricBounds().lambdaMaxFound, 3.0 + std::sqrt(2.0), 1e-12);
    EXPECT_LE(space->metricBounds().lambdaMin, 3.0 - std::sqrt(2.0));
    ob::ScopedState<> a(space), b(space);
    auto sampler = space->allocDefaultStateSampler();
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double exact = robot->exactDistance(vec(a), vec(b));
        EXPECT_NEAR(space->distance(a.get(), b.get()), exact, 1e-10 * exact);
    }
}

TEST(RiemannianStateSpace, ContinuousJointsWrap)
{
    auto robot = kef_test::constantRobot(true);
    auto space = std::make_shared<RiemannianStateSpace>(robot);
    space->setup();
    ob::ScopedState<> a(space), b(space), m(space);
    a[0] = 3.0;
    a[1] = 0.0;
    b[0] = -3.0;
    b[1] = 0.5;
    // The short way round: dq0 = 2 pi - 6.
    const double exact = robot->exactDistance(vec(a), vec(b));
    EXPECT_NEAR(exact,
                std::sqrt(Eigen::Vector2d(2 * M_PI - 6.0, 0.5).dot(robot->A() * Eigen::Vector2d(2 * M_PI - 6.0, 0.5))),
                1e-12);
    EXPECT_NEAR(space->distance(a.get(), b.get()), exact, 1e-10);
    EXPECT_NEAR(space->euclideanDistance(a.get(), b.get()), std::hypot(2 * M_PI - 6.0, 0.5), 1e-12);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    EXPECT_NEAR(std::abs(m[0]), M_PI, 1e-12);  // the midpoint is at the seam
    EXPECT_TRUE(space->satisfiesBounds(m.get()));
    EXPECT_NEAR(space->distance(a.get(), m.get()), 0.5 * exact, 1e-9);
    a[0] = 4.0;
    space->enforceBounds(a.get());
    EXPECT_NEAR(a[0], 4.0 - 2 * M_PI, 1e-12);
    EXPECT_TRUE(space->satisfiesBounds(a.get()));
    EXPECT_NO_THROW(space->sanityChecks());
}

TEST(RiemannianStateSpace, NonFiniteStatesAreAnsweredNotThrown)
{
    auto space = planarSpace();
    ob::ScopedState<> a(space), b(space);
    a[0] = std::numeric_limits<double>::quiet_NaN();
    a[1] = 0.0;
    b[0] = 0.0;
    b[1] = 0.0;
    EXPECT_FALSE(space->satisfiesBounds(a.get()));
    EXPECT_TRUE(std::isinf(space->distance(a.get(), b.get())));
    EXPECT_THROW(RiemannianStateSpace(nullptr), ompl_kef::util::Exception);
}

TEST(RiemannianStateSpace, DistancesFromManyThreadsAgree)
{
    auto space = planarSpace();
    std::vector<ob::State *> states(64);
    auto sampler = space->allocDefaultStateSampler();
    for (auto &s : states)
    {
        s = space->allocState();
        sampler->sampleUniform(s);
    }
    std::vector<double> reference(states.size());
    for (std::size_t i = 0; i < states.size(); ++i)
    {
        reference[i] = space->distance(states[i], states[(i + 1) % states.size()]);
    }
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
    {
        threads.emplace_back(
            [&, t]
            {
                for (int r = 0; r < 50; ++r)
                {
                    for (std::size_t i = 0; i < states.size(); ++i)
                    {
                        if (space->distance(states[i], states[(i + 1) % states.size()]) != reference[i])
                        {
                            ++mismatches[t];
                        }
                    }
                }
            });
    }
    for (auto &th : threads)
    {
        th.join();
    }
    for (int m : mismatches)
    {
        EXPECT_EQ(m, 0);
    }
    for (auto *s : states)
    {
        space->freeState(s);
    }
}

namespace
{
    /** A RealVectorStateSpace with one defect at a time, for checkStateSpace() to find. */
    class DefectiveSpace : public ob::RealVectorStateSpace
    {
    public:
        enum Defect
        {
            NONE,
            ASYMMETRIC,
            ENFORCE_MOVES,
            INTERPOLATES_WRONG
        };
        explicit DefectiveSpace(Defect defect) : ob::RealVectorStateSpace(2), defect_(defect) { setBounds(-1.0, 1.0); }
        double distance(const ob::State *a, const ob::State *b) const override
        {
            const double d = ob::RealVectorStateSpace::distance(a, b);
            return defect_ == ASYMMETRIC && a->as<StateType>()->values[0] < b->as<StateType>()->values[0] ? 1.5 * d : d;
        }
        void enforceBounds(ob::State *s) const override
        {
            if (defect_ == ENFORCE_MOVES)
                s->as<StateType>()->values[1] *= 0.5;
        }
        void interpolate(const ob::State *a, const ob::State *b, double t, ob::State *out) const override
        {
            ob::RealVectorStateSpace::interpolate(a, b, defect_ == INTERPOLATES_WRONG ? 0.5 : t, out);
        }

    private:
        Defect defect_;
    };
}  // namespace

TEST(StateSpaceChecks, FindEachDefectAndPassASoundSpace)
{
    const unsigned int all = ~0u;
    ompl::RNG::setSeed(7);
    EXPECT_NO_THROW(ompl_kef::base::checkStateSpace(DefectiveSpace(DefectiveSpace::NONE), 1e-12, 1e-9, all, 50));
    const auto finds = [&](DefectiveSpace::Defect defect, const std::string &needle)
    {
        try
        {
            ompl_kef::base::checkStateSpace(DefectiveSpace(defect), 1e-12, 1e-9, all, 50);
            ADD_FAILURE() << "defect " << defect << " not found";
        }
        catch (const ompl::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    finds(DefectiveSpace::ASYMMETRIC, "symmetric distance");
    finds(DefectiveSpace::ENFORCE_MOVES, "enforceBounds");
    finds(DefectiveSpace::INTERPOLATES_WRONG, "interpolation");
    // A check left out of the flags is not made (the 1.5 times longer distance also breaks the distance bound).
    const unsigned int lenient = all & ~ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC &
                                 ~ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY &
                                 ~ob::StateSpace::STATESPACE_DISTANCE_BOUND;
    EXPECT_NO_THROW(
        ompl_kef::base::checkStateSpace(DefectiveSpace(DefectiveSpace::ASYMMETRIC), 1e-12, 1e-9, lenient, 50));
}
