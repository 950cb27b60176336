/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <limits>
#include <sstream>

using namespace ompl_kef::robots;

namespace
{
    ompl_kef::robots::PathFile parse(const std::string &text, std::size_t columns = 0)
    {
        std::istringstream in(text);
        return ompl_kef::robots::parsePathCsv(in, "p.csv", columns);
    }

    /** Expects parsing \p text to fail with a message that contains every one of \p needles. */
    void expectParseError(const std::string &text, const std::vector<std::string> &needles, std::size_t columns = 0)
    {
        try
        {
            parse(text, columns);
            FAIL() << "no error for: " << text;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            const std::string what = e.what();
            EXPECT_EQ(what.find('\n'), std::string::npos) << "error must be one line: " << what;
            for (const std::string &needle : needles)
            {
                EXPECT_NE(what.find(needle), std::string::npos) << "'" << needle << "' not in: " << what;
            }
        }
    }
}  // namespace

TEST(PathCsv, ParsesCommentsBlankLinesAndCrlf)
{
    const ompl_kef::robots::PathFile p = parse("# a path\n\n-0.5, -0.8\r\n  2.5,2.0  # goal\n+1e-3,3\n");
    ASSERT_EQ(p.points.size(), 3u);
    EXPECT_EQ(p.points[0], Eigen::Vector2d(-0.5, -0.8));
    EXPECT_EQ(p.points[1], Eigen::Vector2d(2.5, 2.0));
    EXPECT_EQ(p.points[2], Eigen::Vector2d(1e-3, 3.0));
    EXPECT_EQ(p.lines, (std::vector<std::size_t>{3, 4, 5}));
    // A UTF-8 byte order mark before the first line is not data (it read as field 1 '\xEF\xBB\xBF0').
    const ompl_kef::robots::PathFile bom = parse(
        "\xEF\xBB\xBF"
        "0,1\n2,3\n");
    ASSERT_EQ(bom.points.size(), 2u);
    EXPECT_EQ(bom.points[0], Eigen::Vector2d(0.0, 1.0));
}

TEST(PathCsv, MalformedNumberNamesFileLineAndField)
{
    expectParseError("1,2\n1,abc\n", {"p.csv:2", "field 2", "'abc'", "expected a finite decimal number"});
    expectParseError("1,2\n1,\n", {"p.csv:2", "field 2"});
    expectParseError("1,2\n1 2,3\n", {"p.csv:2", "field 1"});
    expectParseError("1,0x10\n", {"p.csv:1"});
}

TEST(PathCsv, WrongColumnCount)
{
    expectParseError("1,2\n1,2,3\n", {"p.csv:2", "expected 2", "got 3"});
    expectParseError("1,2,3\n", {"p.csv:1", "expected 2", "got 3"}, 2);
}

TEST(PathCsv, NonFiniteValues)
{
    expectParseError("1,2\nnan,2\n", {"p.csv:2", "field 1", "not finite"});
    expectParseError("inf,2\n", {"p.csv:1", "not finite"});
    expectParseError("1,-inf\n", {"p.csv:1", "not finite"});
    expectParseError("1,1e400\n", {"p.csv:1", "not finite"});
    // An underflow is reported as such, not as a value that is not finite.
    expectParseError("1,1e-400\n", {"p.csv:1", "field 2 '1e-400' is too small for a double (it would underflow to 0)"});
}

TEST(PathCsv, MissingFile)
{
    try
    {
        ompl_kef::robots::readPathCsv("/nonexistent/dir/path.csv");
        FAIL();
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/path.csv"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
    }
    EXPECT_THROW(
        {
            try
            {
                ompl_kef::robots::readPathCsv(testing::TempDir());
            }
            catch (const ompl_kef::util::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find("is a directory; expected a readable CSV"), std::string::npos)
                    << e.what();
                throw;
            }
        },
        ompl_kef::util::Exception);  // it read as "read error after line 0"
}

TEST(PathCsv, CheckAgainstRobot)
{
    const auto robot = ompl_kef::catalogue::paper2LinkArm();
    EXPECT_NO_THROW(ompl_kef::robots::checkPathForRobot(parse("0,0\n1,1\n"), *robot));
    try
    {
        ompl_kef::robots::checkPathForRobot(parse("0,0\n\n1,3.5\n"), *robot);
        FAIL();
    }
    catch (const ompl_kef::util::Exception &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("p.csv:3"), std::string::npos) << what;
        EXPECT_NE(what.find("joint2"), std::string::npos) << what;
        EXPECT_NE(what.find("outside its bounds"), std::string::npos) << what;
    }
    EXPECT_THROW(ompl_kef::robots::checkPathForRobot(parse("0,0\n"), *robot), ompl_kef::util::Exception);
    EXPECT_THROW(ompl_kef::robots::checkPathForRobot(parse(""), *robot), ompl_kef::util::Exception);
    EXPECT_THROW(ompl_kef::robots::checkPathForRobot(parse("0,0,0\n1,1,1\n"), *robot), ompl_kef::util::Exception);
}

TEST(PathCsv, WriteReadRoundTripIsExact)
{
    const ompl_kef::robots::JointPath path = {Eigen::Vector2d(0.1, -1.0 / 3.0), Eigen::Vector2d(M_PI, 1e-300)};
    std::ostringstream out;
    ompl_kef::robots::writePathCsv(out, path, "round trip");
    const ompl_kef::robots::PathFile back = parse(out.str());
    ASSERT_EQ(back.points.size(), 2u);
    EXPECT_EQ(back.points[0], path[0]);
    EXPECT_EQ(back.points[1], path[1]);
}

TEST(PathCsv, WrittenFilesReadBackOrAreRefusedBeforeWriting)
{
    // A header of several lines is a comment on each of them.
    const ompl_kef::robots::JointPath path = {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4)};
    std::ostringstream out;
    ompl_kef::robots::writePathCsv(out, path, "planner: BITstar\nmetric length: 1.5");
    EXPECT_EQ(out.str(), "# planner: BITstar\n# metric length: 1.5\n0.1,0.2\n0.3,0.4\n");
    EXPECT_EQ(parse(out.str()).points.size(), 2u);
    // A non-finite entry would not read back: refused, naming the point and entry, and nothing is written.
    const ompl_kef::robots::JointPath bad = {Eigen::Vector2d(0.1, 0.2),
                                             Eigen::Vector2d(0.3, std::numeric_limits<double>::quiet_NaN())};
    std::ostringstream none;
    try
    {
        ompl_kef::robots::writePathCsv(none, bad, "h");
        ADD_FAILURE() << "a NaN entry was written";
    }
    catch (const ompl_kef::util::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("point 1, entry 1 is nan; expected finite joint values"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(none.str().empty());
}

TEST(PathCsv, FormatDoubleIsShortestRoundTrip)
{
    EXPECT_EQ(ompl_kef::robots::formatDouble(0.1), "0.1");
    EXPECT_EQ(ompl_kef::robots::formatDouble(16.84971880946091), "16.84971880946091");
    EXPECT_EQ(ompl_kef::robots::formatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
    const double x = 1.0 / 3.0;
    EXPECT_EQ(std::stod(ompl_kef::robots::formatDouble(x)), x);
}
