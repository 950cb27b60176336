/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "Report.h"

#include <iomanip>
#include <sstream>

namespace kef
{
    Report &Report::row(const std::string &label, const std::string &text)
    {
        std::string padded = label;
        if (padded.size() < labelWidth_)
        {
            padded.resize(labelWidth_, ' ');
        }
        return line(padded + text);
    }

    Report &Report::line(const std::string &text)
    {
        lines_.push_back(text);
        return *this;
    }

    void Report::print(std::ostream &out, bool asJson) const
    {
        if (asJson)
        {
            out << json_.str() << "\n";
            return;
        }
        for (const std::string &l : lines_)
        {
            out << l << "\n";
        }
    }

    std::string numberText(double value, int precision)
    {
        std::ostringstream s;
        s << std::setprecision(precision) << value;
        return s.str();
    }
}  // namespace kef
