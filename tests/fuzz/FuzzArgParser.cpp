/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the kef command line parser (kef::ParsedArgs against the real option tables of every
// subcommand, then value(), number() and vector() of every option, as the commands read them). The first byte picks
// the subcommand; the rest is split into arguments at NUL bytes. Bad input must end in kef::UsageError.

#include <cstdint>
#include <string>
#include <vector>

#include "ArgParser.h"
#include "Command.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::vector<kef::Command> commands = kef::allCommands();
    if (size == 0)
    {
        return 0;
    }
    const kef::Command &command = commands[data[0] % commands.size()];
    std::vector<std::string> args(1);
    for (std::size_t i = 1; i < size; ++i)
    {
        if (data[i] == 0)
        {
            args.emplace_back();
        }
        else
        {
            args.back().push_back(static_cast<char>(data[i]));
        }
    }
    try
    {
        const kef::ParsedArgs parsed(args, command.options);
        for (const kef::OptionSpec &spec : command.options)
        {
            parsed.has(spec.name);
            parsed.value(spec.name);
            try
            {
                parsed.number(spec.name);
            }
            catch (const kef::UsageError &)
            {
            }
            try
            {
                parsed.vector(spec.name);
            }
            catch (const kef::UsageError &)
            {
            }
        }
    }
    catch (const kef::UsageError &)
    {
    }
    kef::formatHelp(command.name, command.summary, command.options);
    return 0;
}
