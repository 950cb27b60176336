/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/RiemannianMala.h>
#include <ompl_kef/util/EnumNames.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "EikonalChunks.h"
#include "TrainingOptimiser.h"
#include "TrainingThreads.h"

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            constexpr util::EnumName<PairDistance> PAIR_DISTANCE_NAMES[] = {
                {PairDistance::EUCLIDEAN, "euclidean"},
                {PairDistance::MEAN_MASS_MATRIX, "mean-metric"},
                {PairDistance::MIDPOINT_MASS_MATRIX, "midpoint-metric"}};
        }  // namespace

        std::string toString(PairDistance d)
        {
            return util::enumName(PAIR_DISTANCE_NAMES, d);
        }

        PairDistance parsePairDistance(const std::string &text)
        {
            return util::parseEnumName(PAIR_DISTANCE_NAMES, text, "pair distance");
        }

        double typicalMetricSpeed(const robots::RobotModel &robot)
        {
            util::SplitMix64 rng(0x6b6566ULL);
            auto data = robot.createData();
            const unsigned int n = robot.dimension();
            Eigen::VectorXd q(n);
            double sum = 0.0;
            constexpr int SAMPLES = 256;
            for (int s = 0; s < SAMPLES; ++s)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    q[i] = robot.lowerBounds()[i] + rng.uniform() * (robot.upperBounds()[i] - robot.lowerBounds()[i]);
                }
                sum += std::sqrt(robots::computeMassMatrix(robot, *data, q).trace() / n);
            }
            return sum / SAMPLES;
        }

        Eigen::MatrixXd meanMassMatrix(const robots::RobotModel &robot)
        {
            util::SplitMix64 rng(0x6b6566ULL);
            auto data = robot.createData();
            const unsigned int n = robot.dimension();
            Eigen::VectorXd q(n);
            Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
            constexpr int SAMPLES = 256;
            for (int s = 0; s < SAMPLES; ++s)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    q[i] = robot.lowerBounds()[i] + rng.uniform() * (robot.upperBounds()[i] - robot.lowerBounds()[i]);
                }
                sum += robots::computeMassMatrix(robot, *data, q);
            }
            sum /= SAMPLES;
            return 0.5 * (sum + sum.transpose());
        }

        namespace
        {
            /** \throws ompl_kef::util::Exception unless \p robot is given and has the architecture's joint count. */
            void checkTrainingRobot(const robots::RobotModelConstPtr &robot, const NetworkArchitecture &architecture)
            {
                if (!robot)
                {
                    throw util::Exception("training", "no robot model");
                }
                if (architecture.joints != robot->dimension())
                {
                    throw util::Exception("training architecture", std::to_string(architecture.joints) +
                                                                       " joints; robot '" + robot->name() + "' has " +
                                                                       std::to_string(robot->dimension()));
                }
            }

            /** \throws ompl_kef::util::Exception for options with which training cannot run (infinite rates or weights
               would make every step's gradient or update non-finite: Adam would skip them all and return the untrained
                network without a word). */
            void checkTrainingOptions(const TrainingOptions &options)
            {
                const auto finite = [](double v) { return std::isfinite(v); };
                if (options.batchSize == 0 || !(options.malaFraction >= 0.0 && options.malaFraction <= 1.0) ||
                    !(options.learningRate > 0.0 && finite(options.learningRate)) ||
                    !(options.finalLearningRate > 0.0 && finite(options.finalLearningRate)) ||
                    (options.malaFraction > 0.0 && options.malaChains == 0) ||
                    (options.anchorGeodesics > 0 &&
                     (!(options.anchorWeight >= 0.0 && finite(options.anchorWeight)) ||
                      !(options.anchorGradientWeight >= 0.0 && finite(options.anchorGradientWeight)) ||
                      options.anchorBatch == 0 || (options.speed && options.anchorGradientWeight != 0.0))))
                {
                    throw util::Exception(
                        "training options",
                        "expected batch size >= 1, MALA fraction in [0, 1], finite positive "
                        "learning rates, at least one MALA chain, and with anchors finite non-negative "
                        "anchor weights and an anchor batch >= 1 (with a speed model, no anchor gradient weight)");
                }
            }

            /** \throws ompl_kef::util::Exception when the batch's pair coordinates (two n x B matrices, allocated at
               once) cannot fit in half the available memory: refused before allocating, as a huge batch would otherwise
               end in bad_alloc, or in the kernel's out-of-memory killer. */
            void checkBatchMemory(unsigned int n, const TrainingOptions &options)
            {
                const double batchBytes = 2.0 * n * static_cast<double>(options.batchSize) * sizeof(double);
                const std::size_t available = field::availableMemory();
                if (available != 0 && batchBytes > 0.5 * static_cast<double>(available))
                {
                    std::ostringstream what;
                    what << "a batch of " << options.batchSize << " pairs needs " << batchBytes
                         << " bytes of pair coordinates; expected at most half of the " << available
                         << " bytes of available memory";
                    throw util::Exception("training options", what.str());
                }
            }

            /** \throws ompl_kef::util::Exception unless every joint of \p robot has finite bounds. */
            void checkFiniteBounds(const robots::RobotModel &robot)
            {
                const unsigned int n = robot.dimension();
                const Eigen::VectorXd &lower = robot.lowerBounds(), &upper = robot.upperBounds();
                for (unsigned int i = 0; i < n; ++i)
                {
                    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]))
                    {
                        throw util::Exception("training", "joint " + std::to_string(i) + " of robot '" + robot.name() +
                                                              "' has no finite bounds");
                    }
                }
            }

            /** The first parameters: \p network initialised from one draw of \p rng with softplus(u) = 1, or
                options.initialParameters when given; set on \p network and returned. */
            Eigen::VectorXd initialParameters(EikonalNetwork &network, util::SplitMix64 &rng,
                                              const TrainingOptions &options)
            {
                network.initialise(rng.next());
                Eigen::VectorXd theta = network.parameters();
                theta[theta.size() - 1] = std::log(std::exp(1.0) - 1.0);  // softplus(u) = 1 at the start
                if (options.initialParameters.size() > 0)
                {
                    if (options.initialParameters.size() != theta.size() || !options.initialParameters.allFinite())
                    {
                        throw util::Exception("training initial parameters",
                                              std::to_string(options.initialParameters.size()) +
                                                  " values; expected the architecture's " +
                                                  std::to_string(theta.size()) + ", all finite");
                    }
                    theta = options.initialParameters;
                }
                network.setParameters(theta);
                return theta;
            }

            /** The field trained: \p network with the pair distance and output scale of options.pairDistance. */
            std::shared_ptr<NeuralEnergyField> makeField(const robots::RobotModelConstPtr &robot,
                                                         const EikonalNetwork &network, const TrainingOptions &options)
            {
                const Eigen::VectorXd &lower = robot->lowerBounds(), &upper = robot->upperBounds();
                std::shared_ptr<NeuralEnergyField> field;
                switch (options.pairDistance)
                {
                    case PairDistance::EUCLIDEAN:
                        field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network,
                                                                    typicalMetricSpeed(*robot));
                        break;
                    case PairDistance::MEAN_MASS_MATRIX:
                        field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network, 1.0,
                                                                    meanMassMatrix(*robot));
                        break;
                    case PairDistance::MIDPOINT_MASS_MATRIX:
                        field = std::make_shared<NeuralEnergyField>(robot->name(), lower, upper, network, 1.0, robot);
                        break;
                }
                return field;
            }

            /** \p q uniform in the joint box [lower, upper], joint by joint. */
            void uniformConfiguration(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper, util::SplitMix64 &rng,
                                      Eigen::Ref<Eigen::VectorXd> q)
            {
                for (Eigen::Index i = 0; i < q.size(); ++i)
                {
                    q[i] = lower[i] + rng.uniform() * (upper[i] - lower[i]);
                }
            }

            /** The Riemannian MALA chains (Sec. III-C), started uniformly and burnt in (none when
                options.malaFraction is 0). */
            std::vector<RiemannianMala::Chain> startChains(RiemannianMala &mala, const robots::RobotModel &robot,
                                                           const TrainingOptions &options, util::SplitMix64 &rng)
            {
                std::vector<RiemannianMala::Chain> chains;
                const unsigned int chainCount = options.malaFraction > 0.0 ? options.malaChains : 0;
                Eigen::VectorXd q(robot.dimension());
                for (unsigned int c = 0; c < chainCount; ++c)
                {
                    uniformConfiguration(robot.lowerBounds(), robot.upperBounds(), rng, q);
                    chains.push_back(mala.start(q));
                    for (int s = 0; s < 50; ++s)
                    {
                        mala.step(chains.back(), rng);
                    }
                }
                return chains;
            }

            /** The distance anchors (none without options.anchorGeodesics), from a generator of their own so that
                the training pairs do not depend on them; their progress is reported through \p p. */
            DistanceAnchors trainingAnchors(const robots::RobotModel &robot, const TrainingOptions &options,
                                            unsigned int threads, TrainingProgress &p,
                                            const std::function<void(const TrainingProgress &)> &progress)
            {
                const auto anchorStart = std::chrono::steady_clock::now();
                auto anchorProgress = [&](unsigned int done)
                {
                    if (progress)
                    {
                        p.anchorsDone = done;
                        p.elapsed =
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - anchorStart).count();
                        p.eta = done > 0 ? p.elapsed / done * (options.anchorGeodesics - done) : 0.0;
                        progress(p);
                    }
                };
                return options.anchorGeodesics > 0
                           ? geodesicAnchors(robot, options.anchorGeodesics, options.anchorMargin,
                                             options.seed ^ ANCHOR_SEED_SALT, threads, anchorProgress)
                           : DistanceAnchors{};
            }

            /** The anchors of one step: columns drawn uniformly, with replacement, from all anchors. */
            struct AnchorBatch
            {
                Eigen::MatrixXd a1, a2, ag;
                Eigen::VectorXd ad;

                AnchorBatch(unsigned int n, unsigned int size) : a1(n, size), a2(n, size), ag(n, size), ad(size) {}

                /** Fills every column from \p anchors (one draw of \p rng per column). */
                void draw(const DistanceAnchors &anchors, util::SplitMix64 &rng)
                {
                    const Eigen::Index anchorCount = anchors.distance.size();
                    for (Eigen::Index k = 0; k < ad.size(); ++k)
                    {
                        const auto col = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(anchorCount)));
                        a1.col(k) = anchors.q1.col(col);
                        a2.col(k) = anchors.q2.col(col);
                        ad[k] = anchors.distance[col];
                        ag.col(k) = anchors.gradient1.col(col);
                    }
                }
            };

            /** The loss of the last batch and its anchor terms (0 when off). */
            struct BatchLoss
            {
                double loss{0.0}, anchorValue{0.0}, anchorGradientValue{0.0};
            };

            /** One training run of trainEikonalField(), its options already checked: the generator, network,
                chains and anchors are made in that order on construction, train() runs the Adam steps. */
            class TrainingRun
            {
            public:
                TrainingRun(const robots::RobotModelConstPtr &robot, const NetworkArchitecture &architecture,
                            const TrainingOptions &options,
                            const std::function<void(const TrainingProgress &)> &progress)
                    : robot_(robot),
                      options_(options),
                      progress_(progress),
                      rng_(options.seed),
                      network_(architecture),
                      theta_(initialParameters(network_, rng_, options)),
                      field_(makeField(robot, network_, options)),
                      mala_(robot, options.malaStepSize),
                      chains_(startChains(mala_, *robot, options, rng_)),
                      threads_(training::resolveThreads(options.threads)),
                      progressReport_(initialProgress(options)),
                      anchors_(trainingAnchors(*robot, options, threads_, progressReport_, progress)),
                      anchorBatch_(robot->dimension(), options.anchorBatch),
                      q1_(robot->dimension(), options.batchSize),
                      q2_(robot->dimension(), options.batchSize),
                      adam_(theta_.size())
                {
                }

                /** Runs options.steps Adam steps and returns the field. */
                std::shared_ptr<NeuralEnergyField> train()
                {
                    const unsigned int B = options_.batchSize;
                    const unsigned int malaPairs =
                        static_cast<unsigned int>(std::lround(options_.malaFraction * static_cast<double>(B)));
                    const auto t0 = std::chrono::steady_clock::now();
                    for (unsigned int step = 1; step <= options_.steps; ++step)
                    {
                        drawPairs(malaPairs);
                        for (auto &chain : chains_)
                        {
                            mala_.step(chain, rng_);
                        }
                        if (anchors_.distance.size() > 0)
                        {
                            anchorBatch_.draw(anchors_, rng_);
                        }
                        const BatchLoss loss = batchLoss();
                        const double lr = training::learningRate(options_, step);
                        if (adam_.step(theta_, grad_, lr, step))
                        {
                            field_->setParameters(theta_);
                        }
                        if (progress_)
                        {
                            report(step, loss, lr, t0);
                        }
                    }
                    return field_;
                }

            private:
                static TrainingProgress initialProgress(const TrainingOptions &options)
                {
                    TrainingProgress p;
                    p.steps = options.steps;
                    p.anchorsTotal = options.anchorGeodesics;
                    return p;
                }

                /** The batch's pairs: the first \p malaPairs from the chains, the others uniform. */
                void drawPairs(unsigned int malaPairs)
                {
                    const Eigen::VectorXd &lower = robot_->lowerBounds(), &upper = robot_->upperBounds();
                    for (unsigned int k = 0; k < options_.batchSize; ++k)
                    {
                        if (k < malaPairs)
                        {
                            // Wrapped: on a continuous joint a chain runs on the real line, the field's domain is
                            // the joint box (a no-op for bounded joints).
                            q1_.col(k) = mala_.wrapped(chains_[rng_.below(chains_.size())].q);
                            q2_.col(k) = mala_.wrapped(chains_[rng_.below(chains_.size())].q);
                        }
                        else
                        {
                            uniformConfiguration(lower, upper, rng_, q1_.col(k));
                            uniformConfiguration(lower, upper, rng_, q2_.col(k));
                        }
                    }
                }

                /** The loss of the batch and its gradient into grad_. The anchors' two terms run beside the eikonal
                    loss's chunks, each whole on one thread (items 0 and 1, so that the longest starts first); every
                    term is summed on its own and added in a fixed order, so the step does not depend on the thread
                    count. */
                BatchLoss batchLoss()
                {
                    const bool valueTerm = anchors_.distance.size() > 0;
                    const bool gradientTerm = valueTerm && options_.anchorGradientWeight > 0.0;
                    BatchLoss out;
                    training::EikonalChunks chunks(*field_, *robot_, q1_, q2_, true, options_.speed);
                    training::parallelItems(static_cast<int>(training::LOSS_CHUNKS) + 2, threads_,
                                            [&](int item)
                                            {
                                                if (item == 0)
                                                {
                                                    if (gradientTerm)
                                                    {
                                                        out.anchorGradientValue = anchorGradientLoss(
                                                            *field_, *robot_, anchorBatch_.a1, anchorBatch_.a2,
                                                            anchorBatch_.ag, &anchorGradientGrad_);
                                                    }
                                                }
                                                else if (item == 1)
                                                {
                                                    if (valueTerm)
                                                    {
                                                        out.anchorValue = anchorLoss(
                                                            *field_, anchorBatch_.a1, anchorBatch_.a2, anchorBatch_.ad,
                                                            &anchorGrad_, static_cast<bool>(options_.speed));
                                                    }
                                                }
                                                else
                                                {
                                                    chunks.run(static_cast<unsigned int>(item - 2));
                                                }
                                            });
                    out.loss = chunks.finish(&grad_);
                    if (valueTerm)
                    {
                        grad_ += options_.anchorWeight * anchorGrad_;
                    }
                    if (gradientTerm)
                    {
                        grad_ += options_.anchorGradientWeight * anchorGradientGrad_;
                    }
                    return out;
                }

                void report(unsigned int step, const BatchLoss &loss, double lr,
                            std::chrono::steady_clock::time_point t0)
                {
                    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    unsigned long acc = 0, prop = 0;
                    for (const auto &chain : chains_)
                    {
                        acc += chain.accepted;
                        prop += chain.proposed;
                    }
                    TrainingProgress &p = progressReport_;
                    p.step = step;
                    p.loss = loss.loss;
                    p.learningRate = lr;
                    p.elapsed = elapsed;
                    p.pairsPerSecond = elapsed > 0.0 ? step * static_cast<double>(options_.batchSize) / elapsed : 0.0;
                    p.eta = elapsed / step * (options_.steps - step);
                    p.malaAcceptance = prop > 0 ? static_cast<double>(acc) / prop : 0.0;
                    p.anchorLoss = loss.anchorValue;
                    p.anchorGradientLoss = loss.anchorGradientValue;
                    progress_(p);
                }

                const robots::RobotModelConstPtr robot_;
                const TrainingOptions &options_;
                const std::function<void(const TrainingProgress &)> &progress_;
                util::SplitMix64 rng_;
                EikonalNetwork network_;
                Eigen::VectorXd theta_;
                std::shared_ptr<NeuralEnergyField> field_;
                RiemannianMala mala_;
                std::vector<RiemannianMala::Chain> chains_;
                const unsigned int threads_;
                TrainingProgress progressReport_;
                const DistanceAnchors anchors_;
                AnchorBatch anchorBatch_;
                Eigen::MatrixXd q1_, q2_;
                training::AdamOptimiser adam_;
                Eigen::VectorXd grad_, anchorGrad_, anchorGradientGrad_;
            };
        }  // namespace

        std::shared_ptr<NeuralEnergyField> trainEikonalField(
            const robots::RobotModelConstPtr &robot, const NetworkArchitecture &architecture,
            const TrainingOptions &options, const std::function<void(const TrainingProgress &)> &progress)
        {
            checkTrainingRobot(robot, architecture);
            checkTrainingOptions(options);
            checkBatchMemory(robot->dimension(), options);
            checkFiniteBounds(*robot);
            TrainingRun run(robot, architecture, options, progress);
            return run.train();
        }
    }  // namespace neural
}  // namespace ompl_kef
