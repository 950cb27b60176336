/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_COMMAND_H
#define OMPL_KEF_KEF_COMMAND_H

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "ArgParser.h"

namespace kef
{
    /** \brief Exit status of a command that succeeded. */
    constexpr int EXIT_OK = 0;
    /** \brief Exit status for bad input: a usage mistake, an unreadable or malformed file, a value out of range. */
    constexpr int EXIT_BAD_INPUT = 2;

    /** \brief One `kef` subcommand: its options and what it does. */
    struct Command
    {
        std::string name;
        std::string summary;
        std::vector<OptionSpec> options;
        /** \brief Runs the command; writes results to \p out. Throws UsageError or ompl_kef::util::Exception on bad
            input (reported by runKef() as one line with exit status 2). Returns the exit status. */
        std::function<int(const ParsedArgs &args, std::ostream &out)> run;
    };

    /** \brief `kef energy`: metric and Euclidean length of a joint-space path. */
    Command makeEnergyCommand();

    /** \brief `kef field`: the kinetic energy field by Riemannian fast marching, queries and geodesics. */
    Command makeFieldCommand();

    /** \brief `kef plan`: plan a minimal-kinetic-energy path with an OMPL planner. */
    Command makePlanCommand();

    /** \brief `kef train`: train a neural kinetic energy field and write a model file. */
    Command makeTrainCommand();

    /** \brief `kef neural-field`: U and the gradient-flow geodesic of a neural model (runNeuralField()). */
    Command makeNeuralFieldCommand();

    /** \brief Options of the neural field query, for a shared `kef field` that dispatches on --model. */
    std::vector<OptionSpec> neuralFieldOptions();

    /** \brief The neural field query on parsed neuralFieldOptions(): prints {"model", "geodesic": {...}}.
        Returns 0; a flow that stalls before the goal is reported as "reached": false. */
    int runNeuralField(const ParsedArgs &args, std::ostream &out);

    /** \brief `kef neural-eval`: residual and accuracy figures of a neural model on random pairs. */
    Command makeNeuralEvalCommand();

    /** \brief `kef refine`: metric-aware path refinement and the discrete-geodesic ground truth. */
    Command makeRefineCommand();

    /** \brief `kef ik`: inverse kinematics of a link to a pose (robots::solveInverseKinematics()). */
    Command makeIkCommand();

    /** \brief `kef acm`: an allowed-collision matrix by sampling, written as an SRDF. */
    Command makeAcmCommand();

    /** \brief `kef bench SUITE`: benchmark suites (collision). */
    Command makeBenchCommand();

    /** \brief The suites of `kef bench`. */
    std::vector<std::string> benchSuites();

    /** \brief Every subcommand, in the order `kef --help` lists them. */
    std::vector<Command> allCommands();

    /** \brief The whole `kef` program on explicit streams (main() calls it; tests and fuzzers too).
        \param[in] args the arguments after the program name
        \return the exit status: 0 on success, 2 on bad input, 1 on an internal error. */
    int runKef(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
}  // namespace kef

#endif
