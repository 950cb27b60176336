/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "Command.h"
#include "Json.h"
#include "RobotOptions.h"
#include "SceneOptions.h"

#include <ompl_kef/Exception.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <random>

namespace kef
{
    namespace
    {
        /** `kef bench collision`: validity checks per second on uniformly random configurations. */
        int benchCollision(const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = loadRobotFromArgs(args);
            const auto checker = loadCollisionFromArgs(args, robot);
            const double samplesValue = args.number("samples");
            if (!(samplesValue >= 1 && samplesValue <= 1e8) || samplesValue != std::floor(samplesValue))
            {
                throw UsageError("--samples " + args.value("samples") + ": expected an integer in [1, 100000000]");
            }
            const auto samples = static_cast<std::size_t>(samplesValue);
            const double seedValue = args.number("seed");
            if (!(seedValue >= 0 && seedValue <= 4294967295.0) || seedValue != std::floor(seedValue))
            {
                throw UsageError("--seed " + args.value("seed") + ": expected an integer in [0, 4294967295]");
            }
            std::mt19937_64 rng(static_cast<std::uint64_t>(seedValue));
            std::vector<Eigen::VectorXd> qs(samples, Eigen::VectorXd(robot->dimension()));
            for (Eigen::VectorXd &q : qs)
            {
                for (unsigned int k = 0; k < robot->dimension(); ++k)
                {
                    q[k] = std::uniform_real_distribution<double>(robot->lowerBounds()[k], robot->upperBounds()[k])(rng);
                }
            }
            auto data = checker->createData();
            std::size_t colliding = 0;
            const auto t0 = std::chrono::steady_clock::now();
            for (const Eigen::VectorXd &q : qs)
            {
                colliding += checker->isColliding(*data, q) ? 1 : 0;
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double rate = static_cast<double>(samples) / seconds;
            const double fraction = static_cast<double>(colliding) / static_cast<double>(samples);
            if (args.has("json"))
            {
                JsonObject json;
                json.add("suite", "collision")
                    .add("robot", robot->name())
                    .add("scene", args.has("scene") ? args.value("scene") : std::string())
                    .add("samples", static_cast<unsigned long>(samples))
                    .add("seconds", seconds)
                    .add("checks_per_s", rate)
                    .add("us_per_check", 1e6 * seconds / static_cast<double>(samples))
                    .add("colliding_fraction", fraction);
                out << json.str() << "\n";
            }
            else
            {
                out << std::left << std::setw(22) << "robot" << robot->name() << "\n"
                    << std::setw(22) << "samples" << samples << "\n"
                    << std::setw(22) << "checks per second" << std::setprecision(6) << rate << "\n"
                    << std::setw(22) << "us per check" << 1e6 * seconds / static_cast<double>(samples) << "\n"
                    << std::setw(22) << "colliding fraction" << fraction << "\n";
            }
            return EXIT_OK;
        }
    }  // namespace

    std::vector<std::string> benchSuites()
    {
        return {"collision"};
    }

    Command makeBenchCommand()
    {
        Command c;
        c.name = "bench";
        c.summary =
            "Run a benchmark suite: 'kef bench SUITE [options]'. Suites: collision (validity checks per second of "
            "--robot in --scene over uniformly random configurations, one thread). 'kef bench --list' lists them.";
        c.options = {{"suite", "NAME", "the suite (also the first word after 'bench')"},
                     {"list", "", "list the suites and exit"}};
        const std::vector<OptionSpec> robot = robotOptionSpecs();
        for (OptionSpec s : robot)
        {
            s.required = false;  // --robot is required by the suites that need it, not by --list
            c.options.push_back(s);
        }
        c.options.push_back(sceneOptionSpec());
        c.options.push_back({"samples", "N", "random configurations", false, "10000"});
        c.options.push_back({"seed", "N", "random seed", false, "1"});
        c.options.push_back({"json", "", "print one JSON object {suite, robot, scene, samples, seconds, checks_per_s, "
                                         "us_per_check, colliding_fraction}"});
        c.run = [](const ParsedArgs &args, std::ostream &out) {
            if (args.has("list"))
            {
                for (const std::string &s : benchSuites())
                {
                    out << s << "\n";
                }
                return EXIT_OK;
            }
            const std::string suite = args.value("suite");
            if (suite == "collision")
            {
                if (!args.has("robot"))
                {
                    throw UsageError("missing required option --robot NAME|FILE");
                }
                return benchCollision(args, out);
            }
            std::string names;
            for (const std::string &s : benchSuites())
            {
                names += (names.empty() ? "" : ", ") + s;
            }
            throw UsageError(suite.empty() ? "which suite? expected 'kef bench SUITE' with SUITE one of: " + names
                                           : "unknown suite '" + suite + "'; expected one of: " + names);
        };
        return c;
    }
}  // namespace kef
