/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include "ArgParser.h"

using kef::OptionSpec;
using kef::ParsedArgs;
using kef::UsageError;

namespace
{
    const std::vector<OptionSpec> SPECS = {
        {"robot", "NAME", "robot", true},
        {"start", "Q", "start configuration"},
        {"time", "SECONDS", "time", false, "1.5"},
        {"json", "", "json output"},
    };
}

TEST(ArgParser, BothOptionFormsAndNegativeVectors)
{
    const ParsedArgs a({"--robot", "planar2", "--start=-0.5,-0.8", "--json"}, SPECS);
    EXPECT_EQ(a.value("robot"), "planar2");
    EXPECT_EQ(a.vector("start"), Eigen::Vector2d(-0.5, -0.8));
    EXPECT_TRUE(a.has("json"));
    EXPECT_DOUBLE_EQ(a.number("time"), 1.5);

    const ParsedArgs b({"--robot=planar2", "--start", "-0.5,-0.8", "--time", "2"}, SPECS);
    EXPECT_EQ(b.vector("start"), Eigen::Vector2d(-0.5, -0.8));
    EXPECT_DOUBLE_EQ(b.number("time"), 2.0);
    EXPECT_FALSE(b.has("json"));
}

TEST(ArgParser, Mistakes)
{
    EXPECT_THROW(ParsedArgs({"--robot", "planar2", "--bogus"}, SPECS), UsageError);
    EXPECT_THROW(ParsedArgs({"--robot"}, SPECS), UsageError);
    EXPECT_THROW(ParsedArgs({"--start=1,2"}, SPECS), UsageError);  // --robot is required
    EXPECT_THROW(ParsedArgs({"--robot", "a", "--robot", "b"}, SPECS), UsageError);
    EXPECT_THROW(ParsedArgs({"--robot", "a", "--json=yes"}, SPECS), UsageError);
    EXPECT_THROW(ParsedArgs({"--robot", "a", "stray"}, SPECS), UsageError);
    EXPECT_NO_THROW(ParsedArgs({"--help"}, SPECS));  // help needs no required option
}

TEST(ArgParser, BadNumbersAndVectors)
{
    const ParsedArgs a({"--robot", "x", "--start", "1,,2", "--time", "nan"}, SPECS);
    EXPECT_THROW(a.vector("start"), UsageError);
    EXPECT_THROW(a.number("time"), UsageError);
    try
    {
        a.vector("start");
    }
    catch (const UsageError &e)
    {
        EXPECT_NE(std::string(e.what()).find("--start entry 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(kef::parseVector("1,2,inf", "--q"), UsageError);
    EXPECT_THROW(kef::parseNumber("1.5x", "--q"), UsageError);
    EXPECT_DOUBLE_EQ(kef::parseNumber("+2.5", "--q"), 2.5);
    EXPECT_DOUBLE_EQ(kef::parseNumber("-2.5", "--q"), -2.5);
    // One sign only: "+-1" is not -1.
    for (const std::string text : {"+-1", "++1", "+", "-+1", "--1", " 1", "1 "})
    {
        EXPECT_THROW(kef::parseNumber(text, "--q"), UsageError) << text;
    }
    try
    {
        kef::parseNumber("+-1", "--time");
        ADD_FAILURE() << "+-1 parsed";
    }
    catch (const UsageError &e)
    {
        EXPECT_EQ(std::string(e.what()), "--time: '+-1' is not a finite number");
    }
}

TEST(ArgParser, TimeOptionsAreCappedAtAMillionSeconds)
{
    const auto time = [](const std::string &text, bool allowZero) {
        return kef::timeOption(ParsedArgs({"--robot", "x", "--time", text}, SPECS), "time", allowZero);
    };
    EXPECT_DOUBLE_EQ(time("0.5", false), 0.5);
    EXPECT_DOUBLE_EQ(time("1e6", false), kef::MAX_TIME_SECONDS);
    EXPECT_DOUBLE_EQ(time("0", true), 0.0);
    for (const std::string text : {"0", "-1", "1000000.5", "1e10", "9.3e9"})
    {
        EXPECT_THROW(time(text, false), UsageError) << text;
    }
    EXPECT_THROW(time("-1", true), UsageError);
    EXPECT_THROW(time("2e6", true), UsageError);
    try
    {
        time("1e10", false);
        ADD_FAILURE() << "1e10 accepted";
    }
    catch (const UsageError &e)
    {
        EXPECT_EQ(std::string(e.what()), "--time 1e10: expected a positive number of seconds, at most 1000000");
    }
}

TEST(ArgParser, ShellQuotedWordsReadBackAsGiven)
{
    EXPECT_EQ(kef::shellQuoted("models/franka.kefnn"), "models/franka.kefnn");
    EXPECT_EQ(kef::shellQuoted("0.5,-1"), "0.5,-1");
    EXPECT_EQ(kef::shellQuoted("x=y/ompl_benchmark_statistics"), "'x=y/ompl_benchmark_statistics'");
    EXPECT_EQ(kef::shellQuoted(""), "''");
    EXPECT_EQ(kef::shellQuoted("my robot.urdf"), "'my robot.urdf'");
    EXPECT_EQ(kef::shellQuoted("it's$HOME"), "'it'\\''s$HOME'");
}

TEST(ArgParser, HelpListsEveryOption)
{
    const std::string help = kef::formatHelp("demo", "A demo.", SPECS);
    for (const OptionSpec &s : SPECS)
    {
        EXPECT_NE(help.find("--" + s.name), std::string::npos) << s.name;
    }
    EXPECT_NE(help.find("(default: 1.5)"), std::string::npos);
}
