/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_KEF_RUNNER_H
#define OMPL_KEF_TESTS_KEF_RUNNER_H

// Runs the kef program in-process, as the kef tests do.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "Command.h"

namespace kef_test
{
    /** \brief What one kef run returned and printed. */
    struct KefRun
    {
        int status;
        std::string out;
        std::string err;
    };

    /** \brief kef with \p args (the words after the program name). */
    inline KefRun kefRun(const std::vector<std::string> &args)
    {
        std::ostringstream out, err;
        const int status = kef::runKef(args, out, err);
        return {status, out.str(), err.str()};
    }

    /** \brief Writes \p text to the file \p name in the test's temporary directory and returns its path. */
    inline std::string writeTempFile(const std::string &name, const std::string &text)
    {
        const std::string path = testing::TempDir() + name;
        std::ofstream(path) << text;
        return path;
    }

    /** \brief Expects kef with \p args to fail as a usage error does: status 2, nothing on stdout, one error line
        that contains \p needle. */
    inline void expectUsageError(const std::vector<std::string> &args, const std::string &needle)
    {
        const KefRun r = kefRun(args);
        std::string command = "kef";
        for (const std::string &a : args)
        {
            command += " " + a;
        }
        EXPECT_EQ(r.status, 2) << command;
        EXPECT_TRUE(r.out.empty()) << command << ": " << r.out;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << command << ": " << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << command << ": '" << needle << "' not in " << r.err;
    }

    /** \brief The number after the first "key": in a JSON text; NaN, and a test failure, when there is none. */
    inline double jsonNumber(const std::string &json, const std::string &key)
    {
        std::smatch m;
        if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9][0-9.eE+-]*)")))
        {
            ADD_FAILURE() << "no number \"" << key << "\" in " << json;
            return std::nan("");
        }
        return std::stod(m[1]);
    }

    /** \brief The numbers of the first JSON array "key": [...] in \p json (null, a number that is not finite, read as
        +infinity); empty, and a test failure, when there is none. */
    inline Eigen::VectorXd jsonVector(const std::string &json, const std::string &key)
    {
        std::smatch m;
        if (!std::regex_search(json, m, std::regex("\"" + key + "\": \\[([^\\]]*)\\]")))
        {
            ADD_FAILURE() << "no array \"" << key << "\" in " << json;
            return {};
        }
        std::vector<double> values;
        std::stringstream items(m[1].str());
        for (std::string item; std::getline(items, item, ',');)
        {
            values.push_back(item.find("null") != std::string::npos ? std::numeric_limits<double>::infinity()
                                                                    : std::stod(item));
        }
        return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }
}  // namespace kef_test

#endif
