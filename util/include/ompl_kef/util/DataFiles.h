/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_DATA_FILES_H
#define OMPL_KEF_UTIL_DATA_FILES_H

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace util
    {
        /** \brief The folders searched for ompl_kef's data files (robot descriptions, meshes), in order:
            1. $OMPL_KEF_DATA_DIR, when set;
            2. the installed data folder, found relative to the ompl_kef_robots library at run time
               (LIBDIR/../share/ompl_kef for the default layout);
            3. the source tree the library was built from (a build-tree fallback);
            4. the installed data folder as configured (CMAKE_INSTALL_FULL_DATADIR/ompl_kef): for a static
               library, whose code is found inside the executable (2 is then relative to the executable), once
               its source tree is gone. After 3, so that an older install never overrides a build tree's data.
            Each holds the shipped files under the same relative paths, e.g. robots/franka_panda/franka_panda.urdf. */
        std::vector<std::string> dataSearchPath();

        /** \brief The first existing file \p relative (e.g. "robots/franka_panda/franka_panda.urdf") under
            dataSearchPath(). \throws ompl_kef::util::Exception naming the file and every folder searched. */
        std::string findDataFile(const std::string &relative);

        /** \brief For the readers of input files (URDF, scene, path CSV, neural model): \throws
            ompl_kef::util::Exception(where, "is a directory; expected " + expected) when \p path names a directory,
            which std::ifstream opens without an error and reads as empty (each reader then blamed the content). */
        void refuseDirectory(const std::string &path, const std::string &where, const std::string &expected);

        /** \brief The whole text of the file \p path, for a reader of \p kind ("scene file", "SRDF file"). A pipe
            (`<(command)`) is read like a file; a device (/dev/zero) is refused, and so is a text longer than
            \p maxBytes (it would be read for ever or fill the memory).
            \throws ompl_kef::util::Exception(path, ...) naming what is wrong: a directory, a device, a file that cannot
            be opened (with the system's reason), a text longer than \p maxBytes. */
        std::string readTextFile(const std::string &path, const std::string &kind, std::size_t maxBytes);
    }  // namespace util
}  // namespace ompl_kef

#endif
