/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The field's obstacle mask is filled by the planner's own validity checker.

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/base/ObstacleMask.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/robots/PlanarArm.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

using namespace ompl_kef;

namespace
{
    struct Planar2Problem
    {
        Planar2Problem()
        {
            space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            space->as<ompl::base::RealVectorStateSpace>()->setBounds(-M_PI, M_PI);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            const auto arm = ompl_kef::catalogue::paper2LinkArm();
            checker = std::make_shared<collision::CollisionChecker>(
                arm, collision::planarArmGeometry(*arm),
                collision::parseScene("obstacles:\n  - {type: sphere, radius: 0.5, position: [2.5, 2.0, 0]}\n"
                                      "cspace_obstacles:\n  - {type: ball, center: [-1.5, 1.5], radius: 0.5}\n",
                                      "mask.yaml", ""));
            validity = std::make_shared<collision::CollisionValidityChecker>(si, checker);
            si->setStateValidityChecker(validity);
            si->setup();
        }
        ompl::base::StateSpacePtr space;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<collision::CollisionChecker> checker;
        std::shared_ptr<collision::CollisionValidityChecker> validity;
    };
}  // namespace

TEST(ObstacleMask, MatchesTheValidityCheckerAtEveryNode)
{
    Planar2Problem p;
    const field::Grid grid(Eigen::Vector2d(-M_PI, -M_PI), Eigen::Vector2d(M_PI, M_PI), {61, 61});
    std::size_t reported = 0;
    const auto mask = base::ObstacleMask::compute(grid, p.space, *p.validity, 2,
                                                  [&](std::size_t done, std::size_t) { reported = done; });
    EXPECT_EQ(reported, grid.size());
    ASSERT_EQ(mask.size(), grid.size());
    std::size_t blocked = 0;
    for (std::size_t i = 0; i < grid.size(); ++i)
    {
        EXPECT_EQ(mask[i] != 0, !p.validity->isValid(grid.point(i))) << "node " << i;
        blocked += mask[i];
    }
    // Both obstacles block something, and most of the space is free.
    EXPECT_GT(blocked, 50u);
    EXPECT_LT(blocked, grid.size() / 2);
    // Every node well inside the C-space ball is blocked.
    for (std::size_t i = 0; i < grid.size(); ++i)
    {
        const Eigen::VectorXd q = grid.point(i);
        if ((q - Eigen::Vector2d(-1.5, 1.5)).norm() < 0.45)
        {
            EXPECT_EQ(mask[i], 1) << q.transpose();
        }
    }
}

TEST(ObstacleMask, CacheReturnsTheSameMaskAndSurvivesCorruption)
{
    Planar2Problem p;
    const field::Grid grid(Eigen::Vector2d(-M_PI, -M_PI), Eigen::Vector2d(M_PI, M_PI), {41, 41});
    // A folder of its own, emptied first: a file left by an earlier run would serve the first call.
    const std::string dir = testing::TempDir() + "mask_cache";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto cacheFiles = [&]
    {
        int n = 0;
        for (const auto &entry : std::filesystem::directory_iterator(dir))
        {
            n += entry.path().filename().string().rfind("mask-", 0) == 0 ? 1 : 0;
        }
        return n;
    };
    const auto direct = base::ObstacleMask::compute(grid, p.space, *p.validity, 2);
    const auto first = base::ObstacleMask::computeCached(grid, p.space, *p.validity, "planar2 mask.yaml", dir);
    EXPECT_EQ(first, direct);
    EXPECT_EQ(cacheFiles(), 1);  // the first call wrote its file
    // The same key and grid reuse the file: a checker that fails the test if it is ever called.
    struct Refuse : ompl::base::StateValidityChecker
    {
        using ompl::base::StateValidityChecker::StateValidityChecker;
        bool isValid(const ompl::base::State *) const override
        {
            ADD_FAILURE() << "cached mask was recomputed";
            return true;
        }
    } refuse(p.si);
    EXPECT_EQ(base::ObstacleMask::computeCached(grid, p.space, refuse, "planar2 mask.yaml", dir), direct);
    // A truncated cache file is detected (size, checksum) and the mask recomputed.
    for (const auto &entry : std::filesystem::directory_iterator(dir))
    {
        if (entry.path().filename().string().rfind("mask-", 0) == 0)
        {
            std::filesystem::resize_file(entry.path(), 40);
        }
    }
    EXPECT_EQ(base::ObstacleMask::computeCached(grid, p.space, *p.validity, "planar2 mask.yaml", dir), direct);
}

TEST(ObstacleMask, AnExceptionOfAPredicateOrOfTheProgressStopsTheWorkersAndPropagates)
{
    // Before, an exception escaped a worker std::thread and ended the process (std::terminate).
    const field::Grid grid(Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.0), {301, 301});
    std::atomic<std::size_t> calls{0};
    const auto throwing = [&calls](const Eigen::VectorXd &q)
    {
        ++calls;
        if (q[0] > 0.5 && q[1] > 0.5)
        {
            throw std::runtime_error("checker failed");
        }
        return true;
    };
    try
    {
        base::ObstacleMask::compute(grid, throwing, 2);
        FAIL() << "expected the predicate's exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_EQ(std::string(e.what()), "checker failed");
    }
    // A progress callback that throws cancels: the workers stop early (a slow predicate, 90,601 nodes).
    calls = 0;
    const auto slow = [&calls](const Eigen::VectorXd &)
    {
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        return true;
    };
    struct Cancelled
    {
    };
    EXPECT_THROW(base::ObstacleMask::compute(grid, slow, 2, [](std::size_t, std::size_t) { throw Cancelled(); }),
                 Cancelled);
    EXPECT_LT(calls.load(), grid.size());
}
