/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            std::string trim(const std::string &s)
            {
                const char *ws = " \t\r\n\v\f";
                const auto first = s.find_first_not_of(ws);
                if (first == std::string::npos)
                {
                    return "";
                }
                const auto last = s.find_last_not_of(ws);
                return s.substr(first, last - first + 1);
            }

            /** \brief Shortens a field for an error message, so that a binary blob does not flood the terminal. */
            std::string quoted(const std::string &field)
            {
                std::string shown = field.size() > 32 ? field.substr(0, 32) + "..." : field;
                for (char &c : shown)
                {
                    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                    {
                        c = '?';
                    }
                }
                return "'" + shown + "'";
            }

            std::vector<std::string> splitFields(const std::string &line)
            {
                std::vector<std::string> fields;
                std::size_t start = 0;
                while (true)
                {
                    const auto comma = line.find(',', start);
                    fields.push_back(
                        trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
                    if (comma == std::string::npos)
                    {
                        return fields;
                    }
                    start = comma + 1;
                }
            }
        }  // namespace

        PathFile parsePathCsv(std::istream &in, const std::string &source, std::size_t expectedColumns)
        {
            PathFile result;
            result.source = source;
            std::string raw;
            std::size_t lineNo = 0;
            std::size_t columns = expectedColumns;
            while (std::getline(in, raw))
            {
                ++lineNo;
                if (lineNo == 1 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0)
                {
                    raw.erase(0, 3);  // a UTF-8 byte order mark (editors on Windows write one): not part of the data
                }
                const auto hash = raw.find('#');
                const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
                if (line.empty())
                {
                    continue;
                }
                const std::string where = source + ":" + std::to_string(lineNo);
                const std::vector<std::string> fields = splitFields(line);
                if (columns == 0)
                {
                    columns = fields.size();
                }
                if (fields.size() != columns)
                {
                    throw util::Exception(where, "expected " + std::to_string(columns) +
                                                     " comma-separated numbers (one per joint), got " +
                                                     std::to_string(fields.size()) + " fields");
                }
                Eigen::VectorXd q(static_cast<Eigen::Index>(columns));
                for (std::size_t k = 0; k < columns; ++k)
                {
                    const std::string &f = fields[k];
                    const char *begin = f.data() + (!f.empty() && f[0] == '+' ? 1 : 0);
                    const char *end = f.data() + f.size();
                    double value = 0.0;
                    const auto parsed = std::from_chars(begin, end, value);
                    const std::string field = "field " + std::to_string(k + 1) + " " + quoted(f);
                    if (f.empty() || parsed.ec == std::errc::invalid_argument || parsed.ptr != end)
                    {
                        throw util::Exception(where, field + " is not a number; expected a finite decimal number");
                    }
                    if (parsed.ec == std::errc::result_out_of_range)
                    {
                        // Too large (1e400) or too small (1e-400) for a double: say which.
                        const bool tiny = std::abs(std::strtod(f.c_str(), nullptr)) < 1.0;  // 0 (or subnormal)
                        throw util::Exception(where, field +
                                                         (tiny ? " is too small for a double (it would underflow to 0)"
                                                               : " is not finite (beyond the range of a double)") +
                                                         "; expected a finite decimal number");
                    }
                    if (!std::isfinite(value))
                    {
                        throw util::Exception(where, field + " is not finite; expected a finite decimal number");
                    }
                    q[static_cast<Eigen::Index>(k)] = value;
                }
                result.points.push_back(std::move(q));
                result.lines.push_back(lineNo);
            }
            if (in.bad())
            {
                throw util::Exception(source, "read error after line " + std::to_string(lineNo));
            }
            return result;
        }

        PathFile readPathCsv(const std::string &filename, std::size_t expectedColumns)
        {
            util::refuseDirectory(filename, filename, "a readable CSV of joint configurations");
            std::ifstream in(filename);
            if (!in)
            {
                throw util::Exception(filename, std::string("cannot open path file (") + std::strerror(errno) +
                                                    "); expected a readable CSV of joint configurations");
            }
            return parsePathCsv(in, filename, expectedColumns);
        }

        void checkPathForRobot(const PathFile &path, const robots::RobotModel &robot, std::size_t minPoints)
        {
            if (path.points.size() < minPoints)
            {
                throw util::Exception(path.source, std::to_string(path.points.size()) + " point" +
                                                       (path.points.size() == 1 ? "" : "s") + "; expected at least " +
                                                       std::to_string(minPoints) + " configurations");
            }
            const auto n = static_cast<Eigen::Index>(robot.dimension());
            for (std::size_t i = 0; i < path.points.size(); ++i)
            {
                const Eigen::VectorXd &q = path.points[i];
                const std::string where = path.source + ":" + std::to_string(path.lines[i]);
                if (q.size() != n)
                {
                    throw util::Exception(where, "expected " + std::to_string(n) +
                                                     " comma-separated numbers (one per joint of '" + robot.name() +
                                                     "'), got " + std::to_string(q.size()) + " fields");
                }
                for (Eigen::Index k = 0; k < n; ++k)
                {
                    const auto j = static_cast<unsigned int>(k);
                    if (!robot.isContinuous(j) && (q[k] < robot.lowerBounds()[k] || q[k] > robot.upperBounds()[k]))
                    {
                        throw util::Exception(
                            where, "joint '" + robot.jointNames()[j] + "' = " + formatDouble(q[k]) +
                                       " is outside its bounds [" + formatDouble(robot.lowerBounds()[k]) + ", " +
                                       formatDouble(robot.upperBounds()[k]) + "] of robot '" + robot.name() + "'");
                    }
                }
            }
        }

        void writePathCsv(std::ostream &out, const robots::JointPath &path, const std::string &header)
        {
            // Checked before anything is written: parsePathCsv() refuses non-finite entries, so such a file
            // could not be read back.
            for (std::size_t i = 0; i < path.size(); ++i)
            {
                for (Eigen::Index k = 0; k < path[i].size(); ++k)
                {
                    if (!std::isfinite(path[i][k]))
                    {
                        throw util::Exception("path CSV output",
                                              "point " + std::to_string(i) + ", entry " + std::to_string(k) + " is " +
                                                  formatDouble(path[i][k]) + "; expected finite joint values");
                    }
                }
            }
            // Every line of the header is a comment line.
            std::size_t begin = 0;
            while (!header.empty() && begin <= header.size())
            {
                const std::size_t end = std::min(header.find('\n', begin), header.size());
                out << "# " << header.substr(begin, end - begin) << "\n";
                begin = end + 1;
            }
            for (const Eigen::VectorXd &q : path)
            {
                for (Eigen::Index k = 0; k < q.size(); ++k)
                {
                    out << (k ? "," : "") << formatDouble(q[k]);
                }
                out << "\n";
            }
        }

        std::string formatDouble(double value)
        {
            if (std::isnan(value))
            {
                return "nan";
            }
            if (std::isinf(value))
            {
                return value > 0 ? "inf" : "-inf";
            }
            char buffer[64];
            const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value);
            return std::string(buffer, r.ptr);
        }
    }  // namespace robots
}  // namespace ompl_kef
