/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_KEF_RUNNER_H
#define OMPL_KEF_TESTS_KEF_RUNNER_H

// Runs the kef program in-process, as the kef tests do.

#include <gtest/gtest.h>

#include "Command.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
}  // namespace kef_test

#endif
