/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "OutputFile.h"

#include <ompl_kef/util/Exception.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace kef
{
    OutputFile::OutputFile(std::string option, std::string path) : option_(std::move(option)), path_(std::move(path))
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path_, ec))
        {
            fail(EISDIR);
        }
        errno = 0;
        file_.open(path_);
        if (!file_)
        {
            fail(errno);
        }
    }

    void OutputFile::close()
    {
        errno = 0;
        file_.flush();
        const int flushError = errno;
        file_.close();
        if (file_.fail())
        {
            fail(flushError != 0 ? flushError : errno);
        }
    }

    void OutputFile::fail(int error) const
    {
        throw ompl_kef::util::Exception(
            "--" + option_ + " '" + path_ + "'",
            std::string("cannot be written") +
                (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string()) +
                "; expected a writable file path");
    }

    void writeOutputFile(const std::string &option, const std::string &path,
                         const std::function<void(std::ostream &)> &write)
    {
        OutputFile file(option, path);
        write(file.stream());
        file.close();
    }
}  // namespace kef
