/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <fcl/config.h>
#include <ompl/config.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Core>
#include <algorithm>
#include <ostream>

#include "Command.h"

namespace kef
{
    /** \brief `kef time`: time-optimal or constant-energy timing of a path, its figures and samples. */
    Command makeTimeCommand();

    std::vector<Command> allCommands()
    {
        return {makeEnergyCommand(),      makeFieldCommand(),      makePlanCommand(),   makeTrainCommand(),
                makeNeuralFieldCommand(), makeNeuralEvalCommand(), makeRefineCommand(), makeTimeCommand(),
                makeIkCommand(),          makeAcmCommand(),        makeBenchCommand()};
    }

    namespace
    {
        std::string programHelp(const std::vector<Command> &commands)
        {
            std::string text =
                "usage: kef COMMAND [OPTIONS]\n\n"
                "Minimal-kinetic-energy motion planning with OMPL (ompl_kef).\n\ncommands:\n";
            for (const Command &c : commands)
            {
                std::string left = "  " + c.name;
                left.resize(std::max<std::size_t>(left.size() + 2, 16), ' ');
                text += left + c.summary + "\n";
            }
            text +=
                "\n'kef COMMAND --help' describes a command's options; 'kef --version' prints the versions. Exit "
                "status: 0 success, 2 bad input.\n";
            return text;
        }

        /** `kef --version`: this build's version and the versions of the libraries it was compiled against. */
        std::string versionText()
        {
            return std::string("kef ") + OMPL_KEF_VERSION + " (ompl_kef; OMPL " + std::to_string(OMPL_MAJOR_VERSION) +
                   "." + std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) + ", FCL " +
                   FCL_VERSION + ", Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                   std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION) + ")\n";
        }
    }  // namespace

    int runKef(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
    {
        const std::vector<Command> commands = allCommands();
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
        {
            (args.empty() ? err : out) << programHelp(commands);
            return args.empty() ? EXIT_BAD_INPUT : EXIT_OK;
        }
        if (args[0] == "--version")
        {
            out << versionText();
            return EXIT_OK;
        }
        // `kef field --model M ...` is the neural field (any pair of states); without --model, fast marching.
        std::string name = args[0];
        if (name == "field")
        {
            for (const std::string &a : args)
            {
                if (a == "--model" || a.rfind("--model=", 0) == 0)
                {
                    name = "neural-field";
                }
            }
        }
        const Command *command = nullptr;
        for (const Command &c : commands)
        {
            if (c.name == name)
            {
                command = &c;
            }
        }
        if (command == nullptr)
        {
            err << "kef: error: unknown command '" << args[0] << "'; see 'kef --help'\n";
            return EXIT_BAD_INPUT;
        }
        const std::string prefix = "kef " + command->name + ": error: ";
        std::vector<std::string> rest(args.begin() + 1, args.end());
        if (command->name == "bench" && !rest.empty() && rest[0].rfind("-", 0) != 0)
        {
            rest[0] = "--suite=" + rest[0];  // kef bench SUITE ...
        }
        try
        {
            const ParsedArgs parsed(rest, command->options);
            if (parsed.helpRequested())
            {
                out << formatHelp(command->name, command->summary, command->options);
                return EXIT_OK;
            }
            return command->run(parsed, out);
        }
        catch (const UsageError &e)
        {
            err << prefix << e.what() << "\n";
            return EXIT_BAD_INPUT;
        }
        catch (const ompl_kef::util::Exception &e)
        {
            err << prefix << e.what() << "\n";
            return EXIT_BAD_INPUT;
        }
        catch (const std::exception &e)
        {
            err << "kef " << command->name << ": internal error: " << e.what() << "\n";
            return 1;
        }
    }
}  // namespace kef
