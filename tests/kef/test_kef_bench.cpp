/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include "KefRunner.h"

#include <regex>

using kef_test::KefRun;
using kef_test::kefRun;

TEST(KefBench, CollisionSuiteJson)
{
    const std::string scene = kef_test::writeTempFile(
        "kef_bench_scene.yaml", "obstacles:\n  - {type: sphere, radius: 1.0, position: [0, 3, 0]}\n");
    const KefRun r = kefRun({"bench", "collision", "--robot", "planar2", "--scene", scene, "--samples", "2000", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex shape(
        R"(^\{"suite": "collision", "robot": "planar2", "scene": "[^"]+", "samples": 2000, "seconds": [-0-9.e]+, )"
        R"("checks_per_s": [-0-9.e]+, "us_per_check": [-0-9.e]+, "colliding_fraction": ([-0-9.e]+)\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, shape)) << r.out;
    // A sphere of radius 1 at (0, 3) blocks a real share of planar2's configurations, not all of them.
    const double fraction = std::stod(m[1]);
    EXPECT_GT(fraction, 0.02);
    EXPECT_LT(fraction, 0.5);
}

TEST(KefBench, ListAndBadInput)
{
    const KefRun list = kefRun({"bench", "--list"});
    EXPECT_EQ(list.status, 0);
    EXPECT_EQ(list.out, "collision\n");
    const KefRun unknown = kefRun({"bench", "nope"});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("unknown suite 'nope'"), std::string::npos) << unknown.err;
    EXPECT_EQ(kefRun({"bench", "collision"}).status, 2);  // no --robot
    EXPECT_EQ(kefRun({"bench", "collision", "--robot", "planar2", "--samples", "0"}).status, 2);
    EXPECT_EQ(kefRun({"bench", "--help"}).status, 0);
}
