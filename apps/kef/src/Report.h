/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_REPORT_H
#define OMPL_KEF_KEF_REPORT_H

#include <ostream>
#include <string>
#include <vector>

#include "Json.h"

namespace kef
{
    /** \brief The result of a `kef` command, printed either as one JSON object (`--json`) or as text: ordered
        rows, each a JSON field (key, value), a table row (label padded to the label width, then its text), or
        both. A row given both keeps one place in the two outputs; a row of one output only (a JSON figure the
        table leaves out, a line of prose) is skipped by the other. */
    class Report
    {
    public:
        /** \brief A report whose table labels are padded to \p labelWidth characters. */
        explicit Report(std::size_t labelWidth = 24) : labelWidth_(labelWidth) {}

        /** \brief A row of both outputs: JSON field \p key = \p value, table row \p label, \p text. */
        template <typename T>
        Report &add(const std::string &key, const T &value, const std::string &label, const std::string &text)
        {
            json_.add(key, value);
            return row(label, text);
        }

        /** \brief A JSON field only. */
        template <typename T>
        Report &json(const std::string &key, const T &value)
        {
            json_.add(key, value);
            return *this;
        }

        /** \brief A table row only: \p label padded to the label width, then \p text. */
        Report &row(const std::string &label, const std::string &text);

        /** \brief A line of the text output only, written as given. */
        Report &line(const std::string &text);

        /** \brief The JSON object of the report's fields. */
        JsonObject &object() { return json_; }

        /** \brief Writes the JSON object on one line with \p asJson, else the text lines. */
        void print(std::ostream &out, bool asJson) const;

    private:
        std::size_t labelWidth_;
        JsonObject json_;
        std::vector<std::string> lines_;
    };

    /** \brief \p value as an ostream writes it with std::setprecision(\p precision) (default float format). */
    std::string numberText(double value, int precision);
}  // namespace kef

#endif
