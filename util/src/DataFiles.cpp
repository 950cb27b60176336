/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <dlfcn.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ompl_kef
{
    namespace util
    {
        namespace
        {
            /** \brief Folder of the shared object (or executable) that holds this function. */
            std::string libraryDirectory()
            {
                Dl_info info;
                if (dladdr(reinterpret_cast<void *>(&libraryDirectory), &info) == 0 || info.dli_fname == nullptr)
                {
                    return "";
                }
                const std::string file = info.dli_fname;
                const auto slash = file.find_last_of('/');
                return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
            }

            bool isReadableFile(const std::string &path)
            {
                return static_cast<bool>(std::ifstream(path));
            }
        }  // namespace

        std::vector<std::string> dataSearchPath()
        {
            std::vector<std::string> dirs;
            if (const char *env = std::getenv("OMPL_KEF_DATA_DIR"))
            {
                if (*env != '\0')
                {
                    dirs.emplace_back(env);
                }
            }
            const std::string lib = libraryDirectory();
            if (!lib.empty())
            {
                dirs.push_back(lib + "/" + OMPL_KEF_DATA_DIR_FROM_LIBRARY);
            }
            dirs.emplace_back(OMPL_KEF_SOURCE_DATA_DIR);
            // Last: an older install must not override the source tree of a build-tree binary.
            dirs.emplace_back(OMPL_KEF_INSTALL_DATA_DIR);
            return dirs;
        }

        std::string findDataFile(const std::string &relative)
        {
            std::string searched;
            for (const std::string &dir : dataSearchPath())
            {
                const std::string path = dir + "/" + relative;
                if (isReadableFile(path))
                {
                    return path;
                }
                searched += (searched.empty() ? "" : ", ") + dir;
            }
            throw Exception("data file '" + relative + "'",
                            "not found; searched " + searched + " (set OMPL_KEF_DATA_DIR to the folder that holds it)");
        }

        void refuseDirectory(const std::string &path, const std::string &where, const std::string &expected)
        {
            std::error_code ec;
            if (std::filesystem::is_directory(path, ec))
            {
                throw Exception(where, "is a directory; expected " + expected);
            }
        }

        std::string readTextFile(const std::string &path, const std::string &kind, std::size_t maxBytes)
        {
            refuseDirectory(path, path, "a readable " + kind);
            std::error_code ec;
            const auto type = std::filesystem::status(path, ec).type();
            if (type == std::filesystem::file_type::character || type == std::filesystem::file_type::block)
            {
                throw Exception(path, "is not a regular file (a device); expected a readable " + kind);
            }
            std::ifstream in(path, std::ios::binary);
            if (!in)
            {
                throw Exception(path,
                                "cannot open " + kind + " (" + std::strerror(errno) + "); expected a readable " + kind);
            }
            std::string text;
            char buffer[65536];
            while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
            {
                text.append(buffer, static_cast<std::size_t>(in.gcount()));
                if (text.size() > maxBytes)
                {
                    throw Exception(path, "is longer than " + std::to_string(maxBytes) + " bytes; expected a " + kind +
                                              " of at most that size");
                }
            }
            return text;
        }
    }  // namespace util
}  // namespace ompl_kef
