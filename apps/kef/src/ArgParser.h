/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_ARG_PARSER_H
#define OMPL_KEF_KEF_ARG_PARSER_H

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kef
{
    /** \brief A command-line mistake: printed as one line, exit status 2. */
    class UsageError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** \brief What a numeric option accepts: its kind and range. ParsedArgs::integer() and ParsedArgs::real()
        read an option declared with one and check its value against it, each error naming the option and the
        range: "--seed: expected an integer in 0..4294967295, got '1.5'", "--margin -1: expected a number >= 0
        (rad)", "--time 0: expected a positive number of seconds, at most 1000000". */
    struct NumericSpec
    {
        /** \brief The kinds of numeric option. */
        enum class Kind
        {
            NONE,        ///< not numeric (or checked by its command)
            INTEGER,     ///< an integer in lo..hi
            REAL,        ///< a number in the interval from min to max, each end open or closed
            TIME,        ///< a time budget in seconds, (0, MAX_TIME_SECONDS] or [0, MAX_TIME_SECONDS]
            RESOLUTION,  ///< a validity checking resolution in [MIN_RESOLUTION, 1)
        };
        /** \brief The kind; NONE for an option that is not numeric. */
        Kind kind{Kind::NONE};
        /** \brief INTEGER: the range lo..hi (hi at most 2^53 - 1, so that every value is read exactly). */
        std::uint64_t lo{0}, hi{0};
        /** \brief REAL: the interval's ends and whether each is open. */
        double min{0.0}, max{0.0};
        bool minOpen{false}, maxOpen{false};
        /** \brief TIME: whether 0 seconds is accepted. */
        bool allowZero{false};
        /** \brief REAL: what the error message says is expected ("a scale in (0, 1]"). */
        std::string expected{};
    };

    /** \brief The upper end of a real option without one. */
    constexpr double NO_LIMIT = std::numeric_limits<double>::infinity();

    /** \brief An integer option in \p lo..\p hi. */
    NumericSpec integerIn(std::uint64_t lo, std::uint64_t hi);

    /** \brief A real option in [\p min, \p max] (an end open with \p minOpen, \p maxOpen); the error says
        "--name text: expected <expected>". */
    NumericSpec realIn(double min, double max, bool minOpen, bool maxOpen, std::string expected);

    /** \brief A time budget option in seconds (MAX_TIME_SECONDS at most; 0 accepted with \p allowZero). */
    NumericSpec timeSeconds(bool allowZero = false);

    /** \brief A state validity checking resolution option (a fraction of the joint-space extent). */
    NumericSpec resolutionFraction();

    /** \brief One option of a subcommand. */
    struct OptionSpec
    {
        /** \brief Name without the leading dashes ("robot" for --robot). */
        std::string name;
        /** \brief Placeholder of the value in the help ("NAME", "FILE"); empty for a flag. */
        std::string valueName;
        /** \brief One-line description. */
        std::string help;
        /** \brief Whether the subcommand needs it. */
        bool required{false};
        /** \brief Default value shown in the help and returned by value() when the option is absent. */
        std::string defaultValue{};
        /** \brief The kind and range of a numeric option, checked by ParsedArgs::integer() and ParsedArgs::real(). */
        NumericSpec numeric{};
    };

    /** \brief Parsed options of one subcommand. Accepts `--name value` and `--name=value`; the token after an
        option that takes a value is always its value, even when it starts with '-' (`--start -0.5,-0.8`). */
    class ParsedArgs
    {
    public:
        /** \brief Parses \p args (the tokens after the subcommand name) against \p specs.
            \throws UsageError on an unknown option, a missing value, a repeated option, a stray positional
            argument, or a missing required option (unless --help is given). */
        ParsedArgs(const std::vector<std::string> &args, const std::vector<OptionSpec> &specs);

        /** \brief Whether the flag or option was given. */
        bool has(const std::string &name) const;

        /** \brief The option's value, or its default when absent. */
        std::string value(const std::string &name) const;

        /** \brief The option's value as a double. \throws UsageError naming the option. */
        double number(const std::string &name) const;

        /** \brief The value of an option declared with integerIn(), checked against its range.
            \throws UsageError "--name: expected an integer in lo..hi, got 'text'" (or "--name: 'text' is not a
            finite number"); std::logic_error when the option is not declared an integer. */
        std::uint64_t integer(const std::string &name) const;

        /** \brief integer() checked against \p range instead of the declared one: for an option that two uses of a
            command read with different ranges (`kef bench`'s --seed, which the planner suites take from 1). */
        std::uint64_t integer(const std::string &name, const NumericSpec &range) const;

        /** \brief integer() of an option whose range lies below 2^32. */
        unsigned int count(const std::string &name) const;

        /** \brief The value of an option declared with realIn(), timeSeconds() or resolutionFraction(), checked
            against it. \throws UsageError naming the option and the range; std::logic_error when the option is
            not declared so. */
        double real(const std::string &name) const;

        /** \brief The option's value as a comma-separated vector of finite doubles.
            \throws UsageError naming the option and the bad entry. */
        Eigen::VectorXd vector(const std::string &name) const;

        /** \brief Whether --help (or -h) was given. */
        bool helpRequested() const { return help_; }

    private:
        const OptionSpec &spec(const std::string &name) const;

        std::vector<OptionSpec> specs_;
        std::map<std::string, std::string> values_;
        bool help_{false};
    };

    /** \brief Parses a finite double; \throws UsageError "what: 'text' is not a finite number". */
    double parseNumber(const std::string &text, const std::string &what);

    /** \brief The largest time budget a `kef` option takes, in seconds (about 11.6 days). OMPL 1.5's
        ompl::time::seconds() turns a duration into a 64-bit count of nanoseconds, which overflows above about
        9.2e9 s; this cap keeps every --time well inside it. */
    constexpr double MAX_TIME_SECONDS = 1e6;

    /** \brief The option \p name as a time budget (the check of timeSeconds(), for an option not declared with it):
        seconds in (0, MAX_TIME_SECONDS], or [0, MAX_TIME_SECONDS] with \p allowZero. \throws UsageError "--name text:
       expected a positive number of seconds, at most 1000000". */
    double timeOption(const ParsedArgs &args, const std::string &name, bool allowZero = false);

    /** \brief Refuses an option that would do nothing: \throws UsageError "--name: <where>" for the first of
        \p names given in \p args when \p applies is false, e.g. "--refine-time: applies with --refine; ...". */
    void refuseOptionsThatDoNotApply(const ParsedArgs &args, std::initializer_list<const char *> names, bool applies,
                                     const std::string &where);

    /** \brief The smallest --resolution: finer checks than 1e-5 of the joint-space extent (a check every 0.13 mrad
        on the Franka) would make one motion check run for seconds, past any --time, and an interpolated --out path
        grow to gigabytes. */
    constexpr double MIN_RESOLUTION = 1e-5;

    /** \brief \p value as one word of a POSIX shell command: unchanged when it has only letters, digits and
        _+-.,/:@%, else in single quotes (also '=': a first word with one is an assignment) (a quote inside written
       '\\''). For commands that record how to run them again. */
    std::string shellQuoted(const std::string &value);

    /** \brief Splits "a,b,c" into its entries. \throws UsageError "what: empty entry in 'text'; expected
        <expected>" when one is empty (a leading, trailing or doubled comma), and with \p distinct "what: 'a' is
        given twice in 'a,b,a'; expected each once" when an entry repeats. */
    std::vector<std::string> splitCommaList(const std::string &text, const std::string &what,
                                            const std::string &expected, bool distinct = false);

    /** \brief Refuses a name that is not one of \p known: \throws UsageError "what 'name': unknown; expected one
        of: a, b, c". */
    void requireKnownName(const std::string &name, const std::vector<std::string> &known, const std::string &what);

    /** \brief Parses comma-separated finite doubles; \throws UsageError naming \p what and the entry. */
    Eigen::VectorXd parseVector(const std::string &text, const std::string &what);

    /** \brief The help text of a subcommand: usage line, summary and option table. */
    std::string formatHelp(const std::string &command, const std::string &summary,
                           const std::vector<OptionSpec> &specs);
}  // namespace kef

#endif
