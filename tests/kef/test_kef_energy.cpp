/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include "KefRunner.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace
{
    using kef_test::KefRun;
    using kef_test::kefRun;

    std::string writePathFile(const std::string &name, const std::string &text)
    {
        return kef_test::writeTempFile("kef_energy_" + name, text);
    }

    /** Expects `kef energy` on \p text to fail with status 2 and a one-line error naming the file and
        containing \p needle. */
    void expectBadPathFile(const std::string &name, const std::string &text, const std::string &needle)
    {
        const std::string file = writePathFile(name, text);
        const KefRun r = kefRun({"energy", "--robot", "planar2", "--path", file});
        EXPECT_EQ(r.status, 2) << name;
        EXPECT_TRUE(r.out.empty()) << name;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
        EXPECT_NE(r.err.find(file), std::string::npos) << name << ": " << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << name << ": " << r.err;
    }
}  // namespace

TEST(KefEnergy, JsonIsOneObjectWithStableKeys)
{
    const std::string file = writePathFile("line.csv", "# straight line\n-0.5,-0.8\n2.5,2.0\n");
    const KefRun r = kefRun({"energy", "--robot=planar2", "--path=" + file, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex shape(
        R"(^\{"robot": "planar2", "points": 2, "metric_length": ([-0-9.e]+), "euclidean_length": ([-0-9.e]+)\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, shape)) << r.out;
    EXPECT_NEAR(std::stod(m[1]), 16.8497, 1e-3);
    EXPECT_NEAR(std::stod(m[2]), std::hypot(3.0, 2.8), 1e-12);
    // Full precision: the text reads back as the computed double, with more than 6 significant digits.
    EXPECT_GT(m[1].str().size(), 10u);
}

TEST(KefEnergy, TableOutput)
{
    const std::string file = writePathFile("line2.csv", "-0.5,-0.8\n2.5,2.0\n");
    const KefRun r = kefRun({"energy", "--robot", "planar2", "--path", file});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("metric length"), std::string::npos);
    EXPECT_NE(r.out.find("16.849"), std::string::npos) << r.out;
}

TEST(KefEnergy, BadInputs)
{
    expectBadPathFile("malformed.csv", "0,0\n0,zero\n", ":2: field 2 'zero' is not a number");
    expectBadPathFile("columns.csv", "0,0\n0,0,0\n", ":2: expected 2 comma-separated numbers");
    expectBadPathFile("nan.csv", "0,0\nnan,0\n", ":2: field 1 'nan' is not finite");
    expectBadPathFile("inf.csv", "0,0\n0,inf\n", ":2: field 2 'inf' is not finite");
    expectBadPathFile("bounds.csv", "0,0\n0,4\n", ":2: joint 'joint2' = 4 is outside its bounds");
    expectBadPathFile("one.csv", "# only one\n0,0\n", "1 point; expected at least 2");
    expectBadPathFile("empty.csv", "", "0 points; expected at least 2");
    const KefRun missing = kefRun({"energy", "--robot", "planar2", "--path", "/nonexistent/p.csv"});
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("/nonexistent/p.csv: cannot open path file"), std::string::npos) << missing.err;
}

TEST(KefEnergy, UsageErrors)
{
    EXPECT_EQ(kefRun({"energy", "--path", "x.csv"}).status, 2);                       // no --robot
    EXPECT_EQ(kefRun({"energy", "--robot", "planar2", "--path", "x", "--x"}).status, 2);  // unknown option
    const KefRun robot = kefRun({"energy", "--robot", "puma", "--path", "x.csv"});
    EXPECT_EQ(robot.status, 2);
    EXPECT_NE(robot.err.find("'puma'"), std::string::npos) << robot.err;
    EXPECT_EQ(kefRun({"nosuchcommand"}).status, 2);
    EXPECT_EQ(kefRun({}).status, 2);
}

TEST(KefEnergy, HelpForProgramAndSubcommand)
{
    const KefRun top = kefRun({"--help"});
    EXPECT_EQ(top.status, 0);
    EXPECT_NE(top.out.find("energy"), std::string::npos);
    const KefRun sub = kefRun({"energy", "--help"});
    EXPECT_EQ(sub.status, 0);
    EXPECT_NE(sub.out.find("--path FILE"), std::string::npos);
    EXPECT_NE(sub.out.find("--json"), std::string::npos);
    // kef --version: the project's version and the libraries it was built against, one line on stdout.
    const KefRun version = kefRun({"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_TRUE(std::regex_match(
        version.out,
        std::regex(
            R"(kef [0-9]+\.[0-9]+\.[0-9]+ \(ompl_kef; OMPL 1\.[0-9]+\.[0-9]+, FCL [0-9.]+, Eigen 3\.[0-9]+\.[0-9]+\)\n)")))
        << version.out;
}

TEST(KefEnergy, ExecutableExitStatus)
{
    // The real binary of the build tree (the others call runKef in-process), as a user runs it: bad input gives
    // status 2, good input status 0. (cmake_export_consumer runs the installed one.)
    const std::string good = writePathFile("exe.csv", "-0.5,-0.8\n2.5,2.0\n");
    const std::string exe = OMPL_KEF_KEF_EXECUTABLE;
    EXPECT_EQ(std::system((exe + " energy --robot planar2 --path " + good + " --json > /dev/null").c_str()), 0);
    const int status = std::system((exe + " energy --robot planar2 --path /nonexistent.csv 2> /dev/null").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
}
