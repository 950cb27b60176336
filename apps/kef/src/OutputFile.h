/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_APPS_KEF_OUTPUT_FILE_H
#define OMPL_KEF_APPS_KEF_OUTPUT_FILE_H

#include <fstream>
#include <functional>
#include <ostream>
#include <string>

namespace kef
{
    /** \brief An output file of a kef command (--out, --path-out, --pairs-out): opened for writing, written by
        the caller, then closed with every failure named, "--out '/dev/full': cannot be written (No space left on
        device)" (a full disk, a missing folder, a directory), instead of a status 0 with a short or empty file. */
    class OutputFile
    {
    public:
        /** \brief Opens \p path for option \p option. \throws ompl_kef::util::Exception when it cannot be opened. */
        OutputFile(std::string option, std::string path);

        /** \brief The stream to write to. */
        std::ostream &stream() { return file_; }

        /** \brief Flushes and closes. \throws ompl_kef::util::Exception when any write failed. */
        void close();

    private:
        [[noreturn]] void fail(int error) const;

        std::string option_, path_;
        std::ofstream file_;
    };

    /** \brief Writes the file \p path of option \p option with \p write, then closes it (OutputFile). */
    void writeOutputFile(const std::string &option, const std::string &path,
                         const std::function<void(std::ostream &)> &write);
}  // namespace kef

#endif
