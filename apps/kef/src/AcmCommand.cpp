/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/collision/AllowedCollisionSampling.h>
#include <unistd.h>

#include <iomanip>
#include <iostream>
#include <limits>
#include <ostream>
#include <sstream>

#include "Command.h"
#include "OutputFile.h"
#include "Report.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

namespace kef
{
    namespace
    {
        /** What the sampled matrix made of a pair. */
        const char *verdict(ompl_kef::collision::AllowedCollisionMatrix::Reason reason)
        {
            using Reason = ompl_kef::collision::AllowedCollisionMatrix::Reason;
            return reason == Reason::NEVER    ? "never: disabled"
                   : reason == Reason::ALWAYS ? "always: disabled"
                                              : "checked";
        }

        /** The table of sampled pairs and the summary, or the JSON object of the figures. */
        void printAcmReport(const ompl_kef::collision::AllowedCollisionSamples &found, const std::string &robotName,
                            const std::vector<std::string> &names, std::uint64_t rarest, const ParsedArgs &args,
                            std::ostream &out)
        {
            namespace kc = ompl_kef::collision;
            Report report;
            report.json("robot", robotName)
                .json("samples", static_cast<unsigned long>(found.samples))
                .json("sampled_pairs", static_cast<unsigned long>(found.counts.size()))
                .json("disabled_pairs", static_cast<unsigned long>(found.matrix.disabledPairCount()))
                .json("rarest_checked_pair_collisions",
                      rarest > 0 ? static_cast<double>(rarest) : std::numeric_limits<double>::quiet_NaN())
                .json("out", args.value("out"));
            for (const kc::LinkPairCount &c : found.counts)
            {
                std::ostringstream row;
                row << std::left << std::setw(40)
                    << names[static_cast<std::size_t>(c.linkA)] + " - " + names[static_cast<std::size_t>(c.linkB)]
                    << std::right << std::setw(10) << c.collisions << " / " << found.samples << "  "
                    << verdict(found.matrix.reason(c.linkA, c.linkB));
                report.line(row.str());
            }
            report.line(std::to_string(found.counts.size()) + " pairs sampled over " + std::to_string(found.samples) +
                        " configurations; " + std::to_string(found.matrix.disabledPairCount()) +
                        " pairs disabled in all; " +
                        (rarest > 0 ? "the rarest pair still checked collided in " + std::to_string(rarest)
                                    : std::string("no pair is left checked")));
            report.line("wrote " + args.value("out"));
            report.print(out, args.has("json"));
        }

        int runAcm(const ParsedArgs &args, std::ostream &out)
        {
            namespace kc = ompl_kef::collision;
            // Every option is checked before the robot is loaded.
            kc::AllowedCollisionSampling sampling;
            sampling.samples = args.integer("samples");
            sampling.seed = args.integer("seed");
            kc::CollisionOptions margins;
            margins.selfPadding = args.real("self-padding");
            const auto robot = loadRobotFromArgs(args);
            const std::string spec = args.value("robot");
            auto start = std::make_shared<kc::AllowedCollisionMatrix>(*robot);
            if (args.has("srdf-in"))
            {
                start->loadSrdf(args.value("srdf-in"));
            }
            const kc::CollisionChecker checker(robot, ompl_kef::catalogue::loadRobotGeometry(spec, *robot), kc::Scene{},
                                               start, margins);
            // One line rewritten in place on a terminal; a line each 10% into a log.
            const bool terminal = isatty(STDERR_FILENO) != 0;
            sampling.progress = [terminal](std::uint64_t done, std::uint64_t total)
            {
                if (terminal)
                {
                    std::cerr << "\rkef acm: " << done << "/" << total << " configurations"
                              << (done == total ? "\n" : "") << std::flush;
                }
                else if (done == total || (done * 10) / total != ((done - 1) * 10) / total)
                {
                    std::cerr << "kef acm: " << done << "/" << total << " configurations\n" << std::flush;
                }
            };
            const kc::AllowedCollisionSamples found = kc::sampleAllowedCollisions(checker, sampling);
            writeOutputFile("out", args.value("out"),
                            [&](std::ostream &o) { found.matrix.writeSrdf(o, robot->name()); });
            const auto &names = robot->linkNames();
            // The fewest collisions of a pair that stays checked (0 < hits < samples); 0 when none does.
            std::uint64_t rarest = 0;
            for (const kc::LinkPairCount &c : found.counts)
            {
                if (c.collisions > 0 && c.collisions < found.samples && (rarest == 0 || c.collisions < rarest))
                {
                    rarest = c.collisions;
                }
            }
            printAcmReport(found, robot->name(), names, rarest, args, out);
            return EXIT_OK;
        }
    }  // namespace

    Command makeAcmCommand()
    {
        Command c;
        c.name = "acm";
        c.summary =
            "Compute a robot's allowed-collision matrix as MoveIt's Setup Assistant does and write it as an SRDF: "
            "link pairs never or always in collision over uniformly random configurations are disabled, adjacent "
            "links are never checked. Progress on stderr.";
        c.options = robotOptionSpecs();
        c.options.insert(
            c.options.end(),
            {
                {"srdf-in", "FILE",
                 "start from this SRDF: the pairs it disables stay disabled, the others are sampled"},
                {"self-padding", "METRES", "sample the links grown by this margin", false, "0", paddingMetres()},
                {"samples", "N", "random configurations, 100..100000000", false, "100000", integerIn(100, 100000000)},
                {"seed", "N", "random seed", false, "1", integerIn(0, 4294967295ull)},
                {"out", "FILE", "the SRDF to write", true},
                {"json", "", "print one JSON object instead of the table"},
            });
        c.run = runAcm;
        return c;
    }
}  // namespace kef
