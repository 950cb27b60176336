/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/neural/EikonalTrainer.h>
#include <ompl_kef/field/neural/NeuralModelFile.h>
#include <ompl_kef/robots/RobotLibrary.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <sstream>

#include "Command.h"
#include "Json.h"
#include "NeuralModels.h"

namespace kef
{
    namespace
    {
        std::string formatDuration(double seconds)
        {
            const long s = std::lround(std::max(0.0, seconds));
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
            return buffer;
        }
    }  // namespace

    Command makeTrainCommand()
    {
        Command c;
        c.name = "train";
        c.summary =
            "Train a neural kinetic energy field U(q1, q2) (Eq. (6) of the KEF paper) on the eikonal loss of "
            "Eq. (7) with Adam, mixing uniform and Riemannian-MALA pairs (Sec. III-C); writes a model file.";
        c.options = {
            {"robot", "NAME", "robot model: planar2, franka, franka_nohand or FILE.urdf", true},
            {"steps", "N", "Adam steps", true},
            {"out", "FILE", "model file to write", true},
            {"seed", "S", "seed of weights, pairs and chains (the result is identical for a seed)", false, "1"},
            {"threads", "T", "worker threads, 0 = all cores (does not change the result)", false, "0"},
            {"batch", "B", "pairs per step (two residuals each)", false, "256"},
            {"hidden", "W,W,...", "hidden layer widths", false, "64,64"},
            {"activation", "NAME", "tanh, softplus or silu", false, "tanh"},
            {"features", "NAME", "joints or joints-sin-cos", false, "joints-sin-cos"},
            {"lr", "RATE", "peak learning rate (linear warm-up, cosine decay)", false, "0.003"},
            {"final-lr", "RATE", "learning rate at the last step", false, "0.00005"},
            {"mala-fraction", "F", "fraction of pairs drawn from the Riemannian MALA chains", false, "0.5"},
            {"mala-step", "EPS", "MALA step size of Eq. (12)", false, "0.5"},
            {"norm", "NAME",
             "pair distance of Eq. (6): euclidean (the paper's), mean-metric (|q1-q2| in the mean mass matrix) or "
             "midpoint-metric (in the mass matrix at (q1+q2)/2)",
             false, "euclidean"},
            {"anchors", "N",
             "discrete geodesics computed before training as distance anchors (0: the paper's eikonal loss alone)",
             false, "0"},
            {"anchor-weight", "W", "weight of the anchors' RMS relative error of U in the loss", false, "1"},
            {"anchor-gradient-weight", "W",
             "weight of the anchors' gradient error (grad_q1 U against the geodesic's direction, M^-1 norm)", false,
             "0"},
            {"anchor-batch", "B", "anchors per step", false, "64"},
            {"init", "FILE|NAME",
             "start from this model's parameters (same robot, --hidden, --activation, --features and --norm) "
             "instead of a random initialisation",
             false, ""},
            {"quiet", "", "no progress output"},
            {"json", "",
             "print one JSON object {robot, out, steps, seed, batch, parameters, loss, seconds, pairs_per_second, "
             "mala_fraction, mala_acceptance, anchor_geodesics, anchor_loss, anchor_gradient_loss}"},
        };
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = ompl_kef::robots::loadRobot(args.value("robot"));
            ompl_kef::field::NetworkArchitecture arch;
            arch.joints = robot->dimension();
            arch.hidden.clear();
            const Eigen::VectorXd widths = args.vector("hidden");
            for (Eigen::Index i = 0; i < widths.size(); ++i)
            {
                if (!(widths[i] >= 1.0 && widths[i] <= ompl_kef::field::MAX_NETWORK_WIDTH &&
                      std::floor(widths[i]) == widths[i]))
                {
                    throw UsageError("--hidden: expected integer widths in 1.." +
                                     std::to_string(ompl_kef::field::MAX_NETWORK_WIDTH));
                }
                arch.hidden.push_back(static_cast<unsigned int>(widths[i]));
            }
            arch.activation = ompl_kef::field::parseActivation(args.value("activation"));
            arch.features = ompl_kef::field::parseInputFeatures(args.value("features"));
            ompl_kef::field::TrainingOptions options;
            options.steps = countOption(args, "steps", 1, 100000000);
            options.batchSize = countOption(args, "batch", 1, 1000000);
            const double seed = args.number("seed");
            if (!(seed >= 0.0 && seed < 9.007199254740992e15 && std::floor(seed) == seed))
            {
                throw UsageError("--seed: expected a non-negative integer, got '" + args.value("seed") + "'");
            }
            options.seed = static_cast<std::uint64_t>(seed);
            const double threads = args.number("threads");
            if (!(threads >= 0.0 && threads <= 1024.0 && std::floor(threads) == threads))
            {
                throw UsageError("--threads: expected an integer in 0..1024, got '" + args.value("threads") + "'");
            }
            options.threads = static_cast<unsigned int>(threads);
            options.learningRate = args.number("lr");
            options.finalLearningRate = args.number("final-lr");
            options.malaFraction = args.number("mala-fraction");
            options.malaStepSize = args.number("mala-step");
            options.warmupSteps = std::min(100u, options.steps / 10);
            // Adam's steps are about the learning rate in size: above 1 (the weights are of order 1) the network
            // diverges (--lr 1e10 wrote a model with U = 0 everywhere, and status 0).
            if (!(options.learningRate > 0.0 && options.learningRate <= 1.0) ||
                !(options.finalLearningRate > 0.0 && options.finalLearningRate <= 1.0))
            {
                throw UsageError("--lr and --final-lr: expected learning rates in (0, 1], got '" + args.value("lr") +
                                 "' and '" + args.value("final-lr") + "'");
            }
            if (!(options.malaFraction >= 0.0 && options.malaFraction <= 1.0))
            {
                throw UsageError("--mala-fraction: expected a number in [0, 1], got '" + args.value("mala-fraction") +
                                 "'");
            }
            if (!(options.malaStepSize > 0.0))
            {
                throw UsageError("--mala-step: expected a positive number, got '" + args.value("mala-step") + "'");
            }
            const std::string norm = args.value("norm");
            try
            {
                options.pairDistance = ompl_kef::field::parsePairDistance(norm);
            }
            catch (const ompl_kef::Exception &e)
            {
                throw UsageError(std::string("--norm: ") + e.what());
            }
            const double anchorGeodesics = args.number("anchors");
            if (!(anchorGeodesics >= 0.0 && anchorGeodesics <= 1e6 && std::floor(anchorGeodesics) == anchorGeodesics))
            {
                throw UsageError("--anchors: expected an integer in 0..1000000, got '" + args.value("anchors") + "'");
            }
            options.anchorGeodesics = static_cast<unsigned int>(anchorGeodesics);
            options.anchorWeight = args.number("anchor-weight");
            if (!(options.anchorWeight >= 0.0 && std::isfinite(options.anchorWeight)))
            {
                throw UsageError("--anchor-weight: expected a non-negative number, got '" +
                                 args.value("anchor-weight") + "'");
            }
            options.anchorGradientWeight = args.number("anchor-gradient-weight");
            if (!(options.anchorGradientWeight >= 0.0 && std::isfinite(options.anchorGradientWeight)))
            {
                throw UsageError("--anchor-gradient-weight: expected a non-negative number, got '" +
                                 args.value("anchor-gradient-weight") + "'");
            }
            options.anchorBatch = countOption(args, "anchor-batch", 1, 1000000);
            arch.check();
            if (!args.value("init").empty())
            {
                const LoadedNeuralModel loaded = loadNeuralModelForKef(args.value("init"), robot);
                const std::string &path = loaded.path;
                const auto &init = loaded.model.field;
                const auto &a = init->network().architecture();
                const ompl_kef::field::PairDistance d =
                    init->midpointMetric() ? ompl_kef::field::PairDistance::MIDPOINT_MASS_MATRIX
                    : init->euclideanNorm() ? ompl_kef::field::PairDistance::EUCLIDEAN
                                            : ompl_kef::field::PairDistance::MEAN_MASS_MATRIX;
                if (a.hidden != arch.hidden || a.activation != arch.activation || a.features != arch.features ||
                    d != options.pairDistance)
                {
                    std::string widths;
                    for (unsigned int w : a.hidden)
                    {
                        widths += (widths.empty() ? "" : ",") + std::to_string(w);
                    }
                    throw UsageError("--init: model '" + path + "' has --hidden " + widths + " --activation " +
                                     ompl_kef::field::toString(a.activation) + " --features " +
                                     ompl_kef::field::toString(a.features) + " --norm " +
                                     ompl_kef::field::toString(d) + "; expected the same options here");
                }
                options.initialParameters = init->network().parameters();
            }
            const std::string outFile = args.value("out");
            {
                // Fail before training, not after, when the output cannot be written.
                std::FILE *probe = std::fopen(outFile.c_str(), "ab");
                if (probe == nullptr)
                {
                    throw UsageError("--out: cannot write '" + outFile + "'");
                }
                std::fclose(probe);
            }

            const bool quiet = args.has("quiet");
            const bool tty = isatty(STDERR_FILENO) != 0;
            const unsigned int every = std::max(1u, options.steps / 20);
            ompl_kef::field::TrainingProgress last;
            unsigned int anchorsReported = 0;
            auto progress = [&](const ompl_kef::field::TrainingProgress &p)
            {
                last = p;
                if (quiet)
                {
                    return;
                }
                char line[256];
                if (p.step == 0)
                {
                    // The anchor phase: a tenth at a time on plain output, every geodesic on a terminal.
                    const unsigned int tenth = std::max(1u, p.anchorsTotal / 10);
                    const bool last = p.anchorsDone == p.anchorsTotal;
                    if (tty)
                    {
                        const int width = 30;
                        const int filled =
                            static_cast<int>(width * static_cast<double>(p.anchorsDone) / std::max(1u, p.anchorsTotal));
                        std::string bar(static_cast<std::size_t>(filled), '#');
                        bar.resize(width, '.');
                        std::snprintf(line, sizeof line, "\r[%s] anchor geodesics %u/%u  ETA %s ", bar.c_str(),
                                      p.anchorsDone, p.anchorsTotal, formatDuration(p.eta).c_str());
                        std::cerr << line << (last ? "\n" : "") << std::flush;
                    }
                    else if (last || p.anchorsDone / tenth > anchorsReported / tenth)
                    {
                        std::snprintf(line, sizeof line, "anchor geodesics %u/%u elapsed %s eta %s", p.anchorsDone,
                                      p.anchorsTotal, formatDuration(p.elapsed).c_str(), formatDuration(p.eta).c_str());
                        std::cerr << line << "\n" << std::flush;
                    }
                    anchorsReported = p.anchorsDone;
                    return;
                }
                if (tty)
                {
                    if (p.step % 10 != 0 && p.step != p.steps)
                    {
                        return;
                    }
                    const int width = 30;
                    const int filled = static_cast<int>(width * static_cast<double>(p.step) / p.steps);
                    std::string bar(static_cast<std::size_t>(filled), '#');
                    bar.resize(width, '.');
                    std::snprintf(line, sizeof line,
                                  "\r[%s] %u/%u  loss %.4g  anchors %.3g  lr %.2e  %.0f pairs/s  ETA %s ", bar.c_str(),
                                  p.step, p.steps, p.loss, p.anchorLoss, p.learningRate, p.pairsPerSecond,
                                  formatDuration(p.eta).c_str());
                    std::cerr << line << (p.step == p.steps ? "\n" : "") << std::flush;
                }
                else if (p.step % every == 0 || p.step == p.steps || p.step == 1)
                {
                    std::snprintf(
                        line, sizeof line,
                        "step %u/%u loss %.6g anchor_loss %.4g anchor_gradient_loss %.4g lr %.3e pairs/s %.0f "
                        "elapsed %s eta %s mala_acceptance %.3f",
                        p.step, p.steps, p.loss, p.anchorLoss, p.anchorGradientLoss, p.learningRate, p.pairsPerSecond,
                        formatDuration(p.elapsed).c_str(), formatDuration(p.eta).c_str(), p.malaAcceptance);
                    std::cerr << line << "\n" << std::flush;
                }
            };
            if (!quiet && options.anchorGeodesics > 0)
            {
                std::cerr << "computing " << options.anchorGeodesics
                          << " discrete geodesics as distance anchors before the first step\n"
                          << std::flush;
            }
            const auto field = ompl_kef::field::trainEikonalField(robot, arch, options, progress);

            std::ostringstream command;
            command << "kef train --robot " << shellQuoted(args.value("robot")) << " --steps " << options.steps
                    << " --seed " << options.seed << " --batch " << options.batchSize << " --hidden "
                    << args.value("hidden") << " --activation " << args.value("activation") << " --features "
                    << args.value("features") << " --lr " << args.value("lr") << " --final-lr "
                    << args.value("final-lr") << " --mala-fraction " << args.value("mala-fraction") << " --mala-step "
                    << args.value("mala-step") << " --norm " << norm;
            if (options.anchorGeodesics > 0)
            {
                command << " --anchors " << options.anchorGeodesics << " --anchor-weight "
                        << args.value("anchor-weight") << " --anchor-gradient-weight "
                        << args.value("anchor-gradient-weight") << " --anchor-batch " << options.anchorBatch;
            }
            if (!args.value("init").empty())
            {
                command << " --init " << shellQuoted(args.value("init"));
            }
            command << " --out " << shellQuoted(outFile);
            std::map<std::string, std::string> meta = {
                {"command", command.str()},
                {"final_loss", jsonNumber(last.loss)},
                {"training_seconds", jsonNumber(last.elapsed)},
                {"mala_acceptance", jsonNumber(last.malaAcceptance)},
            };
            if (options.anchorGeodesics > 0)
            {
                meta["final_anchor_loss"] = jsonNumber(last.anchorLoss);
                meta["final_anchor_gradient_loss"] = jsonNumber(last.anchorGradientLoss);
            }
            ompl_kef::field::saveNeuralModel(*field, outFile, meta);
            if (args.has("json"))
            {
                JsonObject json;
                json.add("robot", robot->name())
                    .add("out", outFile)
                    .add("steps", options.steps)
                    .add("seed", static_cast<unsigned long>(options.seed))
                    .add("batch", options.batchSize)
                    .add("parameters", static_cast<unsigned long>(field->network().parameters().size()))
                    .add("loss", last.loss)
                    .add("seconds", last.elapsed)
                    .add("pairs_per_second", last.pairsPerSecond)
                    .add("mala_fraction", options.malaFraction)
                    .add("mala_acceptance", last.malaAcceptance)
                    .add("anchor_geodesics", options.anchorGeodesics)
                    .add("anchor_loss", last.anchorLoss)
                    .add("anchor_gradient_loss", last.anchorGradientLoss);
                out << json.str() << "\n";
            }
            else
            {
                out << "wrote " << outFile << " (loss " << last.loss << ", " << formatDuration(last.elapsed) << ")\n";
            }
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
