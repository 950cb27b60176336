/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_PATH_CSV_H
#define OMPL_KEF_ROBOTS_PATH_CSV_H

#include <ompl_kef/robots/MetricLength.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace robots
    {
        /** \brief A joint-space path read from a CSV file, with where each point came from. */
        struct PathFile
        {
            /** \brief The file name (or stream name) used in error messages. */
            std::string source;
            /** \brief The configurations, in file order. */
            robots::JointPath points;
            /** \brief The 1-based line of each point. */
            std::vector<std::size_t> lines;
        };

        /** \brief Parses a path CSV: one configuration per line, comma-separated finite numbers, the same
            count on every line; blank lines and `#` comments (whole-line or trailing) are skipped; CRLF line
            ends are accepted.
            \param[in] in the text
            \param[in] source the name used in error messages
            \param[in] expectedColumns the number of joints required on every line, or 0 to take it from the
                first point
            \throws ompl_kef::util::Exception "SOURCE:LINE: ..." naming what was found and what was expected. */
        PathFile parsePathCsv(std::istream &in, const std::string &source, std::size_t expectedColumns = 0);

        /** \brief Reads and parses the file \p filename (see parsePathCsv()).
            \throws ompl_kef::util::Exception when the file cannot be opened or does not parse. */
        PathFile readPathCsv(const std::string &filename, std::size_t expectedColumns = 0);

        /** \brief Checks a parsed path against a robot: at least \p minPoints points, each with the robot's
            dimension and within its joint bounds.
            \throws ompl_kef::util::Exception "SOURCE:LINE: joint 'NAME' = v is outside its bounds [lo, hi]". */
        void checkPathForRobot(const PathFile &path, const robots::RobotModel &robot, std::size_t minPoints = 2);

        /** \brief Writes a path as CSV, one configuration per line, numbers in shortest round-trip form, so that
            readPathCsv() reads it back exactly.
            \param[in] header optional comment written first, each of its lines as "# line".
            \throws ompl_kef::util::Exception, before writing anything, when an entry is not finite. */
        void writePathCsv(std::ostream &out, const robots::JointPath &path, const std::string &header = "");

        /** \brief The shortest decimal text that reads back as exactly \p value (std::to_chars); "nan",
            "inf" and "-inf" for non-finite values. */
        std::string formatDouble(double value);
    }  // namespace robots
}  // namespace ompl_kef

#endif
