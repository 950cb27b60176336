/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/PerThread.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <sstream>

#include "Command.h"
#include "NeuralModels.h"
#include "Report.h"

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

        /** The network of --hidden, --activation and --features for a robot of \p joints joints. */
        ompl_kef::neural::NetworkArchitecture readArchitecture(const ParsedArgs &args, unsigned int joints)
        {
            ompl_kef::neural::NetworkArchitecture arch;
            arch.joints = joints;
            arch.hidden.clear();
            const Eigen::VectorXd widths = args.vector("hidden");
            for (Eigen::Index i = 0; i < widths.size(); ++i)
            {
                if (!(widths[i] >= 1.0 && widths[i] <= ompl_kef::neural::MAX_NETWORK_WIDTH &&
                      std::floor(widths[i]) == widths[i]))
                {
                    throw UsageError("--hidden: expected integer widths in 1.." +
                                     std::to_string(ompl_kef::neural::MAX_NETWORK_WIDTH));
                }
                arch.hidden.push_back(static_cast<unsigned int>(widths[i]));
            }
            arch.activation = ompl_kef::neural::parseActivation(args.value("activation"));
            arch.features = ompl_kef::neural::parseInputFeatures(args.value("features"));
            return arch;
        }

        /** The training options of the command line (all but --init). */
        ompl_kef::neural::TrainingOptions readTrainingOptions(const ParsedArgs &args)
        {
            ompl_kef::neural::TrainingOptions options;
            options.steps = args.count("steps");
            options.batchSize = args.count("batch");
            options.seed = args.integer("seed");
            options.threads = args.count("threads");
            options.learningRate = args.number("lr");
            options.finalLearningRate = args.number("final-lr");
            options.malaFraction = args.real("mala-fraction");
            options.malaStepSize = args.real("mala-step");
            options.warmupSteps = std::min(100u, options.steps / 10);
            // Adam's steps are about the learning rate in size: above 1 (the weights are of order 1) the network
            // diverges (--lr 1e10 wrote a model with U = 0 everywhere, and status 0).
            if (!(options.learningRate > 0.0 && options.learningRate <= 1.0) ||
                !(options.finalLearningRate > 0.0 && options.finalLearningRate <= 1.0))
            {
                throw UsageError("--lr and --final-lr: expected learning rates in (0, 1], got '" + args.value("lr") +
                                 "' and '" + args.value("final-lr") + "'");
            }
            try
            {
                options.pairDistance = ompl_kef::neural::parsePairDistance(args.value("norm"));
            }
            catch (const ompl_kef::util::Exception &e)
            {
                throw UsageError(std::string("--norm: ") + e.what());
            }
            options.anchorGeodesics = args.count("anchors");
            options.anchorWeight = args.real("anchor-weight");
            options.anchorGradientWeight = args.real("anchor-gradient-weight");
            options.anchorBatch = args.count("anchor-batch");
            return options;
        }

        /** The parameters of the --init model, which must match \p arch and the pair distance of \p options. */
        Eigen::VectorXd initialParameters(const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot,
                                          const ompl_kef::neural::NetworkArchitecture &arch,
                                          const ompl_kef::neural::TrainingOptions &options)
        {
            const LoadedNeuralModel loaded = loadNeuralModelForKef(args.value("init"), robot);
            const std::string &path = loaded.path;
            const auto &init = loaded.model.field;
            const auto &a = init->network().architecture();
            const ompl_kef::neural::PairDistance d =
                init->midpointMetric()  ? ompl_kef::neural::PairDistance::MIDPOINT_MASS_MATRIX
                : init->euclideanNorm() ? ompl_kef::neural::PairDistance::EUCLIDEAN
                                        : ompl_kef::neural::PairDistance::MEAN_MASS_MATRIX;
            if (a.hidden != arch.hidden || a.activation != arch.activation || a.features != arch.features ||
                d != options.pairDistance)
            {
                std::string widths;
                for (unsigned int w : a.hidden)
                {
                    widths += (widths.empty() ? "" : ",") + std::to_string(w);
                }
                throw UsageError("--init: model '" + path + "' has --hidden " + widths + " --activation " +
                                 ompl_kef::neural::toString(a.activation) + " --features " +
                                 ompl_kef::neural::toString(a.features) + " --norm " + ompl_kef::neural::toString(d) +
                                 "; expected the same options here");
            }
            return init->network().parameters();
        }

        /** The collision checker of the speed model: the robot's collision geometry against the workspace obstacles
            of --scene, every pair of links disabled (link pairs that always nearly touch would slow the metric
            everywhere; docs/neural-solver.md, "An obstacle-aware field").
            \throws UsageError naming --scene for a scene that cannot be loaded or a robot without geometry. */
        std::shared_ptr<const ompl_kef::collision::CollisionChecker> obstacleChecker(
            const ParsedArgs &args, const ompl_kef::robots::RobotModelConstPtr &robot)
        {
            try
            {
                const ompl_kef::collision::Scene scene = ompl_kef::collision::loadScene(args.value("scene"));
                ompl_kef::collision::checkSceneForRobot(scene, *robot);
                ompl_kef::collision::RobotGeometry geometry =
                    ompl_kef::catalogue::loadRobotGeometry(args.value("robot"), *robot);
                if (geometry.shapes.empty())
                {
                    throw UsageError("--scene: robot '" + robot->name() +
                                     "' has no collision geometry; expected a robot with <collision> shapes");
                }
                auto acm = std::make_shared<ompl_kef::collision::AllowedCollisionMatrix>(*robot);
                const auto links = static_cast<int>(acm->size());
                for (int a = 0; a < links; ++a)
                {
                    for (int b = a + 1; b < links; ++b)
                    {
                        acm->set(a, b, ompl_kef::collision::AllowedCollisionMatrix::Reason::USER);
                    }
                }
                return std::make_shared<ompl_kef::collision::CollisionChecker>(robot, std::move(geometry), scene, acm);
            }
            catch (const ompl_kef::util::Exception &e)
            {
                throw UsageError(std::string("--scene: ") + e.what());
            }
        }

        /** The speed model of --scene: s(q) = clamp(clearance(q) / --clearance-max, --speed-min, 1), the clearance
            of obstacleChecker() (CollisionChecker::clearance(): a configuration touching an obstacle has clearance
            0, so speed-min), one CollisionData per training thread. Empty without --scene.
            \throws UsageError naming the option: --clearance-max or --speed-min without --scene, an anchor gradient
            weight with it, a scene that cannot be loaded or has no workspace obstacle, a robot without collision
            geometry. */
        ompl_kef::neural::SpeedModel sceneSpeedModel(const ParsedArgs &args,
                                                     const ompl_kef::robots::RobotModelConstPtr &robot,
                                                     const ompl_kef::neural::TrainingOptions &options)
        {
            if (!args.has("scene"))
            {
                for (const char *name : {"clearance-max", "speed-min"})
                {
                    if (args.has(name))
                    {
                        throw UsageError(std::string("--") + name +
                                         ": shapes the speed model of --scene; expected "
                                         "--scene");
                    }
                }
                return {};
            }
            if (options.anchorGeodesics > 0 && options.anchorGradientWeight != 0.0)
            {
                throw UsageError(
                    "--anchor-gradient-weight: the anchors' directions are the plain metric's, not the speed "
                    "model's of --scene; expected 0 with --scene");
            }
            const std::shared_ptr<const ompl_kef::collision::CollisionChecker> checker = obstacleChecker(args, robot);
            const double clearanceMax = args.real("clearance-max"), speedMin = args.real("speed-min");
            const Eigen::VectorXd middle = 0.5 * (robot->lowerBounds() + robot->upperBounds());
            if (!std::isfinite(checker->clearance(*checker->createData(), middle)))
            {
                throw UsageError("--scene: '" + args.value("scene") +
                                 "' has no workspace obstacle to measure a clearance from; expected at least one");
            }
            auto data = std::make_shared<ompl_kef::util::PerThread<ompl_kef::collision::CollisionData>>(
                [c = checker.get()] { return c->createData(); });
            return [checker, data, clearanceMax, speedMin](const Eigen::Ref<const Eigen::VectorXd> &q)
            {
                const double clearance = checker->clearance(data->local(), q);
                return std::clamp(clearance / clearanceMax, speedMin, 1.0);
            };
        }

        /** \throws UsageError when \p outFile cannot be written: found before training, not after. */
        void requireWritable(const std::string &outFile)
        {
            std::FILE *probe = std::fopen(outFile.c_str(), "ab");
            if (probe == nullptr)
            {
                throw UsageError("--out: cannot write '" + outFile + "'");
            }
            std::fclose(probe);
        }

        /** Training progress on stderr: a bar rewritten in place on a terminal, otherwise plain lines (every
            twentieth of the steps, a tenth of the anchor geodesics). Keeps the last report. */
        class TrainingProgressPrinter
        {
        public:
            TrainingProgressPrinter(unsigned int steps, bool quiet)
                : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), every_(std::max(1u, steps / 20))
            {
            }

            void operator()(const ompl_kef::neural::TrainingProgress &p)
            {
                last = p;
                if (quiet_)
                {
                    return;
                }
                if (p.step == 0)
                {
                    anchorPhase(p);
                }
                else
                {
                    trainingStep(p);
                }
            }

            /** The last progress reported. */
            ompl_kef::neural::TrainingProgress last;

        private:
            static std::string bar(double fraction)
            {
                const int width = 30;
                const int filled = static_cast<int>(width * fraction);
                std::string b(static_cast<std::size_t>(filled), '#');
                b.resize(width, '.');
                return b;
            }

            /** The anchor phase: a tenth at a time on plain output, every geodesic on a terminal. */
            void anchorPhase(const ompl_kef::neural::TrainingProgress &p)
            {
                char line[256];
                const unsigned int tenth = std::max(1u, p.anchorsTotal / 10);
                const bool done = p.anchorsDone == p.anchorsTotal;
                if (tty_)
                {
                    const std::string b = bar(static_cast<double>(p.anchorsDone) / std::max(1u, p.anchorsTotal));
                    std::snprintf(line, sizeof line, "\r[%s] anchor geodesics %u/%u  ETA %s ", b.c_str(), p.anchorsDone,
                                  p.anchorsTotal, formatDuration(p.eta).c_str());
                    std::cerr << line << (done ? "\n" : "") << std::flush;
                }
                else if (done || p.anchorsDone / tenth > anchorsReported_ / tenth)
                {
                    std::snprintf(line, sizeof line, "anchor geodesics %u/%u elapsed %s eta %s", p.anchorsDone,
                                  p.anchorsTotal, formatDuration(p.elapsed).c_str(), formatDuration(p.eta).c_str());
                    std::cerr << line << "\n" << std::flush;
                }
                anchorsReported_ = p.anchorsDone;
            }

            void trainingStep(const ompl_kef::neural::TrainingProgress &p)
            {
                char line[256];
                if (tty_)
                {
                    if (p.step % 10 != 0 && p.step != p.steps)
                    {
                        return;
                    }
                    const std::string b = bar(static_cast<double>(p.step) / p.steps);
                    std::snprintf(line, sizeof line,
                                  "\r[%s] %u/%u  loss %.4g  anchors %.3g  lr %.2e  %.0f pairs/s  ETA %s ", b.c_str(),
                                  p.step, p.steps, p.loss, p.anchorLoss, p.learningRate, p.pairsPerSecond,
                                  formatDuration(p.eta).c_str());
                    std::cerr << line << (p.step == p.steps ? "\n" : "") << std::flush;
                }
                else if (p.step % every_ == 0 || p.step == p.steps || p.step == 1)
                {
                    std::snprintf(
                        line, sizeof line,
                        "step %u/%u loss %.6g anchor_loss %.4g anchor_gradient_loss %.4g lr %.3e pairs/s %.0f "
                        "elapsed %s eta %s mala_acceptance %.3f",
                        p.step, p.steps, p.loss, p.anchorLoss, p.anchorGradientLoss, p.learningRate, p.pairsPerSecond,
                        formatDuration(p.elapsed).c_str(), formatDuration(p.eta).c_str(), p.malaAcceptance);
                    std::cerr << line << "\n" << std::flush;
                }
            }

            bool quiet_;
            bool tty_;
            unsigned int every_;
            unsigned int anchorsReported_{0};
        };

        /** The `kef train` command line that trains the same model, recorded in the model file. */
        std::string trainCommandLine(const ParsedArgs &args, const ompl_kef::neural::TrainingOptions &options,
                                     const std::string &outFile)
        {
            std::ostringstream command;
            command << "kef train --robot " << shellQuoted(args.value("robot")) << " --steps " << options.steps
                    << " --seed " << options.seed << " --batch " << options.batchSize << " --hidden "
                    << args.value("hidden") << " --activation " << args.value("activation") << " --features "
                    << args.value("features") << " --lr " << args.value("lr") << " --final-lr "
                    << args.value("final-lr") << " --mala-fraction " << args.value("mala-fraction") << " --mala-step "
                    << args.value("mala-step") << " --norm " << args.value("norm");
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
            if (args.has("scene"))
            {
                command << " --scene " << shellQuoted(args.value("scene")) << " --clearance-max "
                        << args.value("clearance-max") << " --speed-min " << args.value("speed-min");
            }
            command << " --out " << shellQuoted(outFile);
            return command.str();
        }

        /** The metadata of the model file: how it was trained and its final figures. */
        std::map<std::string, std::string> modelMetadata(const std::string &command,
                                                         const ompl_kef::neural::TrainingOptions &options,
                                                         const ompl_kef::neural::TrainingProgress &last)
        {
            std::map<std::string, std::string> meta = {
                {"command", command},
                {"final_loss", jsonNumber(last.loss)},
                {"training_seconds", jsonNumber(last.elapsed)},
                {"mala_acceptance", jsonNumber(last.malaAcceptance)},
            };
            if (options.anchorGeodesics > 0)
            {
                meta["final_anchor_loss"] = jsonNumber(last.anchorLoss);
                meta["final_anchor_gradient_loss"] = jsonNumber(last.anchorGradientLoss);
            }
            return meta;
        }

        /** `kef train`: every option checked, then the network trained and written. */
        int runTrain(const ParsedArgs &args, std::ostream &out)
        {
            const auto robot = ompl_kef::catalogue::loadRobot(args.value("robot"));
            const ompl_kef::neural::NetworkArchitecture arch = readArchitecture(args, robot->dimension());
            ompl_kef::neural::TrainingOptions options = readTrainingOptions(args);
            arch.check();
            if (!args.value("init").empty())
            {
                options.initialParameters = initialParameters(args, robot, arch, options);
            }
            options.speed = sceneSpeedModel(args, robot, options);
            const std::string outFile = args.value("out");
            requireWritable(outFile);

            const bool quiet = args.has("quiet");
            TrainingProgressPrinter progress(options.steps, quiet);
            if (!quiet && options.anchorGeodesics > 0)
            {
                std::cerr << "computing " << options.anchorGeodesics
                          << " discrete geodesics as distance anchors before the first step\n"
                          << std::flush;
            }
            const auto field = ompl_kef::neural::trainEikonalField(
                robot, arch, options, [&progress](const ompl_kef::neural::TrainingProgress &p) { progress(p); });
            const ompl_kef::neural::TrainingProgress &last = progress.last;
            ompl_kef::neural::saveNeuralModel(*field, outFile,
                                              modelMetadata(trainCommandLine(args, options, outFile), options, last));
            Report report;
            report.json("robot", robot->name())
                .json("out", outFile)
                .json("steps", options.steps)
                .json("seed", static_cast<unsigned long>(options.seed))
                .json("batch", options.batchSize)
                .json("parameters", static_cast<unsigned long>(field->network().parameters().size()))
                .json("loss", last.loss)
                .json("seconds", last.elapsed)
                .json("pairs_per_second", last.pairsPerSecond)
                .json("mala_fraction", options.malaFraction)
                .json("mala_acceptance", last.malaAcceptance)
                .json("anchor_geodesics", options.anchorGeodesics)
                .json("anchor_loss", last.anchorLoss)
                .json("anchor_gradient_loss", last.anchorGradientLoss)
                .line("wrote " + outFile + " (loss " + numberText(last.loss, 6) + ", " + formatDuration(last.elapsed) +
                      ")");
            report.print(out, args.has("json"));
            return EXIT_OK;
        }
    }  // namespace

    Command makeTrainCommand()
    {
        Command c;
        c.name = "train";
        c.summary =
            "Train a neural kinetic energy field U(q1, q2) (Eq. (6) of the KEF paper) on the eikonal loss of "
            "Eq. (7) with Adam, mixing uniform and Riemannian-MALA pairs (Sec. III-C); writes a model file. With "
            "--scene, a speed model from the scene's clearance slows the metric near obstacles (fine-tune a shipped "
            "field with --init).";
        c.options = {
            {"robot", "NAME", "robot model: planar2, franka, franka_nohand or FILE.urdf", true},
            {"steps", "N", "Adam steps", true, "", integerIn(1, 100000000)},
            {"out", "FILE", "model file to write", true},
            {"seed", "S", "seed of weights, pairs and chains (the result is identical for a seed)", false, "1",
             integerIn(0, (std::uint64_t{1} << 53) - 1)},
            {"threads", "T", "worker threads, 0 = all cores (does not change the result)", false, "0",
             integerIn(0, 1024)},
            {"batch", "B", "pairs per step (two residuals each)", false, "256", integerIn(1, 1000000)},
            {"hidden", "W,W,...", "hidden layer widths", false, "64,64"},
            {"activation", "NAME", "tanh, softplus or silu", false, "tanh"},
            {"features", "NAME", "joints or joints-sin-cos", false, "joints-sin-cos"},
            {"lr", "RATE", "peak learning rate (linear warm-up, cosine decay)", false, "0.003"},
            {"final-lr", "RATE", "learning rate at the last step", false, "0.00005"},
            {"mala-fraction", "F", "fraction of pairs drawn from the Riemannian MALA chains", false, "0.5",
             realIn(0.0, 1.0, false, false, "a number in [0, 1]")},
            {"mala-step", "EPS", "MALA step size of Eq. (12)", false, "0.5",
             realIn(0.0, NO_LIMIT, true, false, "a positive number")},
            {"norm", "NAME",
             "pair distance of Eq. (6): euclidean (the paper's), mean-metric (|q1-q2| in the mean mass matrix) or "
             "midpoint-metric (in the mass matrix at (q1+q2)/2)",
             false, "euclidean"},
            {"anchors", "N",
             "discrete geodesics computed before training as distance anchors (0: the paper's eikonal loss alone)",
             false, "0", integerIn(0, 1000000)},
            {"anchor-weight", "W", "weight of the anchors' RMS relative error of U in the loss", false, "1",
             realIn(0.0, NO_LIMIT, false, false, "a non-negative number")},
            {"anchor-gradient-weight", "W",
             "weight of the anchors' gradient error (grad_q1 U against the geodesic's direction, M^-1 norm)", false,
             "0", realIn(0.0, NO_LIMIT, false, false, "a non-negative number")},
            {"anchor-batch", "B", "anchors per step", false, "64", integerIn(1, 1000000)},
            {"init", "FILE|NAME",
             "start from this model's parameters (same robot, --hidden, --activation, --features and --norm) "
             "instead of a random initialisation",
             false, ""},
            {"scene", "FILE",
             "YAML scene (as kef plan --scene): a speed model from the clearance to its workspace obstacles slows "
             "the metric near them (fine-tune a field for the scene with --init)"},
            {"clearance-max", "M",
             "with --scene: clearance (m) from the scene's obstacles at and above which the speed model is 1; "
             "below it the speed is clearance / M (NTFields' speed for time fields, on the kinetic-energy metric: "
             "||grad U||_{M^-1} = 1 / s)",
             false, "0.1", realIn(0.0, NO_LIMIT, true, false, "a positive distance in metres")},
            {"speed-min", "S", "with --scene: the speed model's floor, and its speed where a link touches an obstacle",
             false, "0.05", realIn(0.0, 1.0, true, false, "a number in (0, 1]")},
            {"quiet", "", "no progress output"},
            {"json", "",
             "print one JSON object {robot, out, steps, seed, batch, parameters, loss, seconds, pairs_per_second, "
             "mala_fraction, mala_acceptance, anchor_geodesics, anchor_loss, anchor_gradient_loss}"},
        };
        c.run = runTrain;
        return c;
    }
}  // namespace kef
