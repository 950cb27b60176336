/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// kef acm and the collision set-up options (--srdf, --padding, --self-padding) of the commands that check collision.

#include "KefRunner.h"

using kef_test::expectUsageError;
using kef_test::kefRun;
using kef_test::writeTempFile;

TEST(KefAcm, WritesAnSrdfThatTheOtherCommandsRead)
{
    const std::string out = testing::TempDir() + "planar2_acm.srdf";
    const auto r = kefRun({"acm", "--robot", "planar2", "--samples", "200", "--seed", "3", "--out", out});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("pairs sampled over 200 configurations"), std::string::npos) << r.out;
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<robot name=\"planar2\">"), std::string::npos) << text;
    EXPECT_NE(text.find("<disable_collisions link1=\"link1\" link2=\"link2\" reason=\"Adjacent\"/>"),
              std::string::npos)
        << text;
    const auto bench = kefRun({"bench", "collision", "--robot", "planar2", "--srdf", out, "--samples", "100"});
    EXPECT_EQ(bench.status, 0) << bench.err;
    const auto json = kefRun({"acm", "--robot", "planar2", "--samples", "100", "--out", out, "--json"});
    EXPECT_EQ(json.status, 0) << json.err;
    EXPECT_NE(json.out.find("\"samples\": 100"), std::string::npos) << json.out;
}

TEST(KefAcm, BadInputIsOneLineAndStatus2)
{
    const std::string out = testing::TempDir() + "acm_bad_out.srdf";
    expectUsageError({"acm", "--robot", "planar2", "--samples", "10", "--out", out}, "--samples");
    expectUsageError({"acm", "--robot", "planar2", "--samples", "abc", "--out", out}, "--samples");
    expectUsageError({"acm", "--robot", "planar2", "--out", "/nonexistent-dir/x.srdf", "--samples", "100"},
                     "/nonexistent-dir/x.srdf");
    const std::string unknown = writeTempFile(
        "unknown_link.srdf", "<robot name='planar2'>\n  <disable_collisions link1='link1' link2='hand'/>\n</robot>\n");
    expectUsageError({"acm", "--robot", "planar2", "--srdf-in", unknown, "--out", out, "--samples", "100"},
                     unknown + ":2: <disable_collisions link2='hand'>: the robot has no link 'hand'");
}

TEST(KefCollisionSetup, SrdfPaddingAndContactsAreCheckedAndNamed)
{
    const std::string bad = writeTempFile("malformed.srdf", "<robot>\n<disable_collisions link1='a'\n");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--srdf", bad, "--samples", "10"},
                     bad + ":");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--srdf", testing::TempDir() + "none.srdf",
                      "--samples", "10"},
                     "none.srdf");
    const std::string scene = writeTempFile(
        "contacts.yaml", "obstacles: [{name: post, type: sphere, radius: 0.1, position: [3.5, 0, 0]}]\n"
                         "allowed_contacts: [[link3, post]]\n");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--scene", scene, "--samples", "10"},
                     "link 'link3': robot 'planar2' has no such link");
    const std::string wrongObstacle = writeTempFile(
        "contacts2.yaml", "obstacles: [{name: post, type: sphere, radius: 0.1, position: [3.5, 0, 0]}]\n"
                          "allowed_contacts: [[link1, table]]\n");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--scene", wrongObstacle, "--samples", "10"},
                     "obstacle 'table'");
    for (const std::string value : {"-0.01", "nan", "inf", "2"})
    {
        expectUsageError({"bench", "collision", "--robot", "planar2", "--scene", scene, "--padding", value}, "--padding");
        expectUsageError({"bench", "collision", "--robot", "planar2", "--self-padding", value}, "--self-padding");
    }
    // --padding pads against obstacles: without a scene it would do nothing.
    expectUsageError({"plan", "--robot", "planar2", "--start", "0,0", "--goal", "1,1", "--padding", "0.1"}, "--scene");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--srdf", ""}, "--srdf: expected the path");
    expectUsageError({"bench", "collision", "--robot", "planar2", "--srdf", "/dev/zero"}, "not a regular file");
    expectUsageError({"refine", "--robot", "planar2", "--random-pairs", "2", "--padding", "0.1"}, "--padding");
    expectUsageError({"acm", "--robot", "planar2", "--samples", "100", "--out", "/dev/full"}, "--out '/dev/full'");
    expectUsageError({"field", "--robot", "planar2", "--source", "0,0", "--srdf", bad}, "--srdf");
}

TEST(KefCollisionSetup, PaddingMakesANearMissACollision)
{
    // planar2 at q = 0 lies along x (capsules of radius 0.05); a sphere 3 cm from it.
    const std::string scene =
        writeTempFile("near.yaml", "obstacles: [{name: post, type: sphere, radius: 0.1, position: [1.0, 0.18, 0]}]\n");
    const auto free = kefRun({"plan", "--robot", "planar2", "--scene", scene, "--start", "0,0", "--goal", "-0.5,0.3",
                              "--time", "0.2"});
    EXPECT_EQ(free.status, 0) << free.err;
    expectUsageError({"plan", "--robot", "planar2", "--scene", scene, "--start", "0,0", "--goal", "-0.5,0.3",
                      "--padding", "0.04"},
                     "link 'link1' touches obstacle 0 'post' (sphere)");
}
