/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "ArgParser.h"

#include <ompl_kef/catalogue/PlannerFactory.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace kef
{
    ParsedArgs::ParsedArgs(const std::vector<std::string> &args, const std::vector<OptionSpec> &specs) : specs_(specs)
    {
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &token = args[i];
            if (token == "--help" || token == "-h")
            {
                help_ = true;
                continue;
            }
            if (token.size() < 3 || token.compare(0, 2, "--") != 0)
            {
                throw UsageError("unexpected argument '" + token + "'; options start with --");
            }
            const auto eq = token.find('=');
            const std::string name = token.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
            const OptionSpec &s = spec(name);
            if (values_.count(name))
            {
                throw UsageError("option --" + name + " given twice");
            }
            if (s.valueName.empty())
            {
                if (eq != std::string::npos)
                {
                    throw UsageError("option --" + name + " is a flag and takes no value");
                }
                values_[name] = "";
                continue;
            }
            if (eq != std::string::npos)
            {
                values_[name] = token.substr(eq + 1);
            }
            else if (i + 1 < args.size())
            {
                values_[name] = args[++i];
            }
            else
            {
                throw UsageError("option --" + name + " needs a value (" + s.valueName + ")");
            }
        }
        if (!help_)
        {
            for (const OptionSpec &s : specs_)
            {
                if (s.required && !values_.count(s.name))
                {
                    throw UsageError("missing required option --" + s.name + " " + s.valueName);
                }
            }
        }
    }

    const OptionSpec &ParsedArgs::spec(const std::string &name) const
    {
        for (const OptionSpec &s : specs_)
        {
            if (s.name == name)
            {
                return s;
            }
        }
        throw UsageError("unknown option --" + name + " (see --help)");
    }

    bool ParsedArgs::has(const std::string &name) const
    {
        spec(name);
        return values_.count(name) != 0;
    }

    std::string ParsedArgs::value(const std::string &name) const
    {
        const OptionSpec &s = spec(name);
        const auto it = values_.find(name);
        return it == values_.end() ? s.defaultValue : it->second;
    }

    double ParsedArgs::number(const std::string &name) const
    {
        return parseNumber(value(name), "--" + name);
    }

    Eigen::VectorXd ParsedArgs::vector(const std::string &name) const
    {
        return parseVector(value(name), "--" + name);
    }

    double parseNumber(const std::string &text, const std::string &what)
    {
        const bool plus = !text.empty() && text[0] == '+';
        const char *begin = text.data() + (plus ? 1 : 0);
        const char *end = text.data() + text.size();
        double value = 0.0;
        const auto r = std::from_chars(begin, end, value);
        // from_chars takes a leading '-' but no '+': one '+' is skipped above, and a second sign after it
        // ("+-1") is refused rather than read as -1.
        const bool secondSign = plus && text.size() > 1 && (text[1] == '-' || text[1] == '+');
        if (text.empty() || secondSign || r.ec != std::errc() || r.ptr != end || !std::isfinite(value))
        {
            throw UsageError(what + ": '" + text + "' is not a finite number");
        }
        return value;
    }

    namespace
    {
        /** \throws UsageError unless \p v (the text \p text of option \p name) lies in the range of \p numeric. */
        void checkNumeric(const std::string &name, const std::string &text, double v, const NumericSpec &numeric)
        {
            using Kind = NumericSpec::Kind;
            switch (numeric.kind)
            {
                case Kind::INTEGER:
                    if (!(v >= static_cast<double>(numeric.lo) && v <= static_cast<double>(numeric.hi) &&
                          std::floor(v) == v))
                    {
                        throw UsageError("--" + name + ": expected an integer in " + std::to_string(numeric.lo) + ".." +
                                         std::to_string(numeric.hi) + ", got '" + text + "'");
                    }
                    return;
                case Kind::REAL:
                    if (!((numeric.minOpen ? v > numeric.min : v >= numeric.min) &&
                          (numeric.maxOpen ? v < numeric.max : v <= numeric.max)))
                    {
                        throw UsageError("--" + name + " " + text + ": expected " + numeric.expected);
                    }
                    return;
                case Kind::TIME:
                    if (!((numeric.allowZero ? v >= 0.0 : v > 0.0) && v <= MAX_TIME_SECONDS))
                    {
                        throw UsageError("--" + name + " " + text + ": expected " +
                                         (numeric.allowZero ? "a number of seconds in [0, "
                                                            : "a positive number of seconds, at most ") +
                                         std::to_string(static_cast<long>(MAX_TIME_SECONDS)) +
                                         (numeric.allowZero ? "]" : ""));
                    }
                    return;
                case Kind::RESOLUTION:
                    if (!(v >= MIN_RESOLUTION && v < 1.0))
                    {
                        throw UsageError("--" + name + " " + text +
                                         ": expected a fraction of the joint-space extent in [1e-05, 1)" +
                                         (v < MIN_RESOLUTION ? " (finer checks would run past any --time)" : ""));
                    }
                    return;
                case Kind::NONE:
                    return;
            }
        }
    }  // namespace

    NumericSpec integerIn(std::uint64_t lo, std::uint64_t hi)
    {
        NumericSpec n;
        n.kind = NumericSpec::Kind::INTEGER;
        n.lo = lo;
        n.hi = hi;
        return n;
    }

    NumericSpec realIn(double min, double max, bool minOpen, bool maxOpen, std::string expected)
    {
        NumericSpec n;
        n.kind = NumericSpec::Kind::REAL;
        n.min = min;
        n.max = max;
        n.minOpen = minOpen;
        n.maxOpen = maxOpen;
        n.expected = std::move(expected);
        return n;
    }

    NumericSpec timeSeconds(bool allowZero)
    {
        NumericSpec n;
        n.kind = NumericSpec::Kind::TIME;
        n.allowZero = allowZero;
        return n;
    }

    NumericSpec resolutionFraction()
    {
        NumericSpec n;
        n.kind = NumericSpec::Kind::RESOLUTION;
        return n;
    }

    std::uint64_t ParsedArgs::integer(const std::string &name) const
    {
        const NumericSpec &numeric = spec(name).numeric;
        if (numeric.kind != NumericSpec::Kind::INTEGER)
        {
            throw std::logic_error("option --" + name + " is not declared an integer");
        }
        return integer(name, numeric);
    }

    std::uint64_t ParsedArgs::integer(const std::string &name, const NumericSpec &range) const
    {
        if (range.kind != NumericSpec::Kind::INTEGER)
        {
            throw std::logic_error("option --" + name + " is not read as an integer");
        }
        const double v = number(name);
        checkNumeric(name, value(name), v, range);
        return static_cast<std::uint64_t>(v);
    }

    unsigned int ParsedArgs::count(const std::string &name) const
    {
        if (spec(name).numeric.hi > std::numeric_limits<unsigned int>::max())
        {
            throw std::logic_error("option --" + name + " is not declared a count below 2^32");
        }
        return static_cast<unsigned int>(integer(name));
    }

    double ParsedArgs::real(const std::string &name) const
    {
        const NumericSpec &numeric = spec(name).numeric;
        if (numeric.kind != NumericSpec::Kind::REAL && numeric.kind != NumericSpec::Kind::TIME &&
            numeric.kind != NumericSpec::Kind::RESOLUTION)
        {
            throw std::logic_error("option --" + name + " is not declared a real number");
        }
        const double v = number(name);
        checkNumeric(name, value(name), v, numeric);
        return v;
    }

    double timeOption(const ParsedArgs &args, const std::string &name, bool allowZero)
    {
        const double v = args.number(name);
        checkNumeric(name, args.value(name), v, timeSeconds(allowZero));
        return v;
    }

    void refuseOptionsThatDoNotApply(const ParsedArgs &args, std::initializer_list<const char *> names, bool applies,
                                     const std::string &where)
    {
        for (const char *name : names)
        {
            if (!applies && args.has(name))
            {
                throw UsageError(std::string("--") + name + ": " + where);
            }
        }
    }

    std::string shellQuoted(const std::string &value)
    {
        const bool plain = !value.empty() && value.find_first_not_of(
                                                 "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                 "0123456789_+-.,/:@%") == std::string::npos;
        if (plain)
        {
            return value;
        }
        std::string quoted = "'";
        for (char ch : value)
        {
            quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
        }
        return quoted + "'";
    }

    void requireKnownName(const std::string &name, const std::vector<std::string> &known, const std::string &what)
    {
        if (std::find(known.begin(), known.end(), name) != known.end())
        {
            return;
        }
        throw UsageError(what + " '" + name +
                         "': unknown; expected one of: " + ompl_kef::catalogue::joinedNames(known));
    }

    std::vector<std::string> splitCommaList(const std::string &text, const std::string &what,
                                            const std::string &expected, bool distinct)
    {
        std::vector<std::string> out;
        std::size_t start = 0;
        while (true)
        {
            const std::size_t comma = text.find(',', start);
            std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (item.empty())
            {
                throw UsageError(what + ": empty entry in '" + text + "'; expected " + expected);
            }
            if (distinct && std::find(out.begin(), out.end(), item) != out.end())
            {
                throw UsageError(what + ": '" + item + "' is given twice in '" + text + "'; expected each once");
            }
            out.push_back(std::move(item));
            if (comma == std::string::npos)
            {
                return out;
            }
            start = comma + 1;
        }
    }

    Eigen::VectorXd parseVector(const std::string &text, const std::string &what)
    {
        std::vector<double> values;
        std::size_t start = 0;
        while (true)
        {
            const auto comma = text.find(',', start);
            const std::string entry =
                text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            values.push_back(parseNumber(entry, what + " entry " + std::to_string(values.size() + 1)));
            if (comma == std::string::npos)
            {
                break;
            }
            start = comma + 1;
        }
        return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }

    std::string formatHelp(const std::string &command, const std::string &summary, const std::vector<OptionSpec> &specs)
    {
        std::ostringstream out;
        out << "usage: kef " << command;
        for (const OptionSpec &s : specs)
        {
            const std::string item = "--" + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
            out << " " << (s.required ? item : "[" + item + "]");
        }
        out << "\n\n" << summary << "\n\noptions:\n";
        for (const OptionSpec &s : specs)
        {
            std::string left = "  --" + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
            if (left.size() < 28)
            {
                left.resize(28, ' ');
            }
            else
            {
                left += "  ";
            }
            out << left << s.help;
            if (!s.defaultValue.empty())
            {
                out << " (default: " << s.defaultValue << ")";
            }
            if (s.required)
            {
                out << " (required)";
            }
            out << "\n";
        }
        out << "  --help                    show this help and exit\n"
            << "Options take '--name value' or '--name=value'; vectors are comma-separated (--start=-0.5,-0.8).\n";
        return out.str();
    }
}  // namespace kef
