/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_EIKONAL_TRAINER_H
#define OMPL_KEF_NEURAL_EIKONAL_TRAINER_H

#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/robots/RobotModel.h>

#include <cstdint>
#include <functional>
#include <memory>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief The pair distance |q1 - q2| of Eq. (6) that training gives a field (TrainingOptions). */
        enum class PairDistance
        {
            EUCLIDEAN,
            MEAN_MASS_MATRIX,
            MIDPOINT_MASS_MATRIX
        };

        /** \brief Name of a pair distance as `kef train --norm` spells it: euclidean, mean-metric, midpoint-metric. */
        std::string toString(PairDistance d);
        /** \brief Parses toString(PairDistance). \throws ompl_kef::util::Exception naming \p text. */
        PairDistance parsePairDistance(const std::string &text);

        /** \brief A speed model s(q) in (0, 1] (NTFields' speed for time fields, here on the kinetic-energy metric):
            the eikonal equation becomes ||grad U||_{M^-1(q)} = 1 / s(q), so that a motion costs more where s is
            small (near obstacles, for a speed made from the clearance). It is called concurrently from the
            training threads and must be thread-safe; a value outside (0, 1] (or not finite) skips that residual. */
        using SpeedModel = std::function<double(const Eigen::Ref<const Eigen::VectorXd> &)>;

        /** \brief Settings of the eikonal training (Sec. III-B and III-C of the KEF paper). */
        struct TrainingOptions
        {
            /** \brief Adam steps. */
            unsigned int steps{2000};
            /** \brief Pairs per step; each pair gives two residuals (at q1 and, by symmetry, at q2). */
            unsigned int batchSize{256};
            /** \brief Peak learning rate (after a linear warm-up of warmupSteps). */
            double learningRate{3e-3};
            /** \brief Learning rate at the last step (cosine decay from the peak). */
            double finalLearningRate{5e-5};
            /** \brief Steps of linear warm-up. */
            unsigned int warmupSteps{100};
            /** \brief Fraction of the pairs whose two ends come from the Riemannian MALA chains; the others are
                uniform in the joint box. */
            double malaFraction{0.5};
            /** \brief MALA step size eps of Eq. (12). */
            double malaStepSize{0.5};
            /** \brief Number of MALA chains (each advances one step per training step). */
            unsigned int malaChains{128};
            /** \brief Seed of everything random (initial weights, pairs, chains). */
            std::uint64_t seed{1};
            /** \brief Worker threads (0: all hardware threads). The result does not depend on it. */
            unsigned int threads{0};
            /** \brief Pair distance of Eq. (6): EUCLIDEAN, the paper's |q1 - q2| with the output scale
                typicalMetricSpeed(); MEAN_MASS_MATRIX, |q1 - q2|_A with A = meanMassMatrix() and output scale 1,
                so that the network's output is nearly constant even where the metric is strongly anisotropic;
                MIDPOINT_MASS_MATRIX, |q1 - q2|_{M((q1 + q2) / 2)} with output scale 1 (the robot's own metric at
                the segment's midpoint: exact as q2 -> q1, see NeuralEnergyField). */
            PairDistance pairDistance{PairDistance::EUCLIDEAN};
            /** \brief Distance anchors (geodesicAnchors()): discrete geodesics computed before training, 0 for
                none (the paper's purely physics-informed loss). The eikonal residual alone also vanishes for
                fields that are not the distance: on the Franka a field trained on it alone reached a median
                residual of 0.015 while its U stayed far below the geodesic distance (its flow 2.25x the discrete
                geodesic). Anchors pin U to measured distances; the eikonal term still shapes it between them. */
            unsigned int anchorGeodesics{0};
            /** \brief Weight w of the anchor term: the loss is the eikonal RMS residual + w times the RMS relative
                error of U on the step's anchors (anchorLoss()). */
            double anchorWeight{1.0};
            /** \brief Weight of the anchors' gradient term (anchorGradientLoss()): the geodesic's direction at
                q1 fixes grad_{q1} U there, which is what the gradient flow follows. */
            double anchorGradientWeight{0.0};
            /** \brief Anchors drawn (with replacement) per step. */
            unsigned int anchorBatch{64};
            /** \brief The anchor geodesics' end points are uniform this far (joint units) inside each limit. */
            double anchorMargin{0.1};
            /** \brief The network's parameters at the start (a trained model's, to train it on, for more steps or
                for a robot that differs from its own in its inertials or limits); empty: a seeded random
                initialisation. Its size must be the architecture's parameter count. */
            Eigen::VectorXd initialParameters;
            /** \brief The speed model (empty: s = 1, the plain eikonal equation, and exactly the training without
                one). With one, each residual is s(a) ||grad_a U||_{M^-1(a)} - 1 = s(a) (||grad_a U|| - 1 / s(a)),
                bounded where s is small, and the anchors, discrete geodesics of the plain metric, become lower
                bounds (as s <= 1, the distance under the speed is at least theirs): anchorLoss() with lowerBound.
                Their directions say nothing of the speed's geodesics, so anchorGradientWeight must be 0. */
            SpeedModel speed;
        };

        /** \brief trainEikonalField() draws its anchors from geodesicAnchors(robot, anchorGeodesics, anchorMargin,
            seed ^ ANCHOR_SEED_SALT, threads): a generator of their own, so that the training pairs do not depend
            on them. */
        constexpr std::uint64_t ANCHOR_SEED_SALT = 0x616e63686f72ULL;

        /** \brief Pairs with known metric distances: column k of q1 and q2 is a pair at distance distance[k]. */
        struct DistanceAnchors
        {
            Eigen::MatrixXd q1, q2;
            Eigen::VectorXd distance;
            /** \brief grad_{q1} U of each pair, -M(q1) t / |t|_M(q1) with t the geodesic's direction at q1
                towards q2 (unit M^-1-norm, so consistent with the eikonal equation). */
            Eigen::MatrixXd gradient1;
        };

        /** \brief Distance anchors from \p geodesics discrete geodesics (robots::minimizeDiscreteGeodesic() from the
            straight line, 32 segments then 64) between end points uniform \p margin inside the joint limits:
            a sub-path of a geodesic is a geodesic, so each gives its end pair and the pairs from its start to
            every 8th point and from every 8th point to its goal, with their metric lengths along the path (15
            anchors a geodesic). Deterministic for \p seed whatever \p threads (0: all cores).
            \param[in] progress when not empty, called with the number of geodesics done, from one thread at a time
                (the calling thread), at least once at the end with \p geodesics; it must not throw and does not change
                the result.
            \throws ompl_kef::util::Exception on a joint without finite bounds or a margin that leaves no room. */
        DistanceAnchors geodesicAnchors(const robots::RobotModel &robot, unsigned int geodesics, double margin,
                                        std::uint64_t seed, unsigned int threads = 0,
                                        const std::function<void(unsigned int)> &progress = {});

        /** \brief The anchors' gradient loss: sqrt(mean over the columns of |grad_{q1} U(q1, q2) - g|^2 in the
            M^-1(q1) norm), g the column of \p target; columns with a non-finite target are skipped.
            \param[in] gradient when not null, receives its parameter gradient (second-order back-propagation). */
        double anchorGradientLoss(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                  const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                  const Eigen::Ref<const Eigen::MatrixXd> &q2,
                                  const Eigen::Ref<const Eigen::MatrixXd> &target, Eigen::VectorXd *gradient);

        /** \brief The anchor loss: A = sqrt(mean over the columns of e^2), e = U(q1, q2) / d - 1, or min(e, 0) when
            \p lowerBound (d is then a lower bound of U's target: only U below it is penalised); columns with
            d <= 0 are skipped. \param[in] gradient when not null, receives dA/dtheta. */
        double anchorLoss(const NeuralEnergyField &field, const Eigen::Ref<const Eigen::MatrixXd> &q1,
                          const Eigen::Ref<const Eigen::MatrixXd> &q2,
                          const Eigen::Ref<const Eigen::VectorXd> &distance, Eigen::VectorXd *gradient,
                          bool lowerBound = false);

        /** \brief Progress of a training run, reported every step, and before the first step while the distance
            anchors are computed (then step is 0). */
        struct TrainingProgress
        {
            /** \brief Steps done and total. */
            unsigned int step{0}, steps{0};
            /** \brief Anchor geodesics computed so far and in all (0 and 0 without anchors). */
            unsigned int anchorsDone{0}, anchorsTotal{0};
            /** \brief Loss of the last batch: the root-mean-square eikonal residual (Eq. (7) / sqrt(2 n)). */
            double loss{0.0};
            /** \brief Learning rate of the last step. */
            double learningRate{0.0};
            /** \brief Pairs per second so far. */
            double pairsPerSecond{0.0};
            /** \brief Seconds elapsed and estimated to go. */
            double elapsed{0.0}, eta{0.0};
            /** \brief Acceptance rate of the MALA chains so far. */
            double malaAcceptance{0.0};
            /** \brief Anchor loss of the last batch (anchorLoss()), 0 without anchors. */
            double anchorLoss{0.0};
            /** \brief Anchor gradient loss of the last batch (anchorGradientLoss()), 0 without that term. */
            double anchorGradientLoss{0.0};
        };

        /** \brief The eikonal loss of Eq. (7) on a batch: for every column k of \p q1, \p q2 the residuals
            ||grad_{q1} U(q1, q2)||_{M^-1(q1)} - 1 and ||grad_{q2} U(q1, q2)||_{M^-1(q2)} - 1, and
            L = sqrt(mean of the squared residuals) (Eq. (7) divided by the constant sqrt(2 n), which leaves
            Adam's steps unchanged). Pairs closer than 1e-9 are skipped.
            \param[in] gradient when not null, receives dL/dtheta (the second-order back-propagation of
                EikonalNetwork::backwardFromTape()).
            \param[in] threads worker threads; the result is bit-identical for every thread count.
            \param[in] speed when not empty, each residual is s(a) ||grad_a U||_{M^-1(a)} - 1 at its end a
                (TrainingOptions::speed); empty: exactly the residuals above.
            \return L. */
        double eikonalLoss(const NeuralEnergyField &field, const robots::RobotModel &robot,
                           const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                           Eigen::VectorXd *gradient, unsigned int threads = 1, const SpeedModel &speed = {});

        /** \brief The residuals |(||grad_{q1} U(q1, q2)||_{M^-1(q1)}) - 1| of each column (no training); with a
            \p speed, |s(q1) ||grad_{q1} U||_{M^-1(q1)} - 1| (NaN where s is outside (0, 1]). */
        Eigen::VectorXd eikonalResiduals(const NeuralEnergyField &field, const robots::RobotModel &robot,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q1,
                                         const Eigen::Ref<const Eigen::MatrixXd> &q2, const SpeedModel &speed = {});

        /** \brief A typical metric speed of \p robot, the output scale c of U: the mean over a fixed set of
            configurations of sqrt(trace(M(q)) / n). */
        double typicalMetricSpeed(const robots::RobotModel &robot);

        /** \brief The mean of M(q) over the same fixed configurations as typicalMetricSpeed() (symmetric
            positive definite): the matrix A of the pair distance PairDistance::MEAN_MASS_MATRIX. */
        Eigen::MatrixXd meanMassMatrix(const robots::RobotModel &robot);

        /** \brief Trains a NeuralEnergyField for \p robot with Adam on the loss of Eq. (7), mixing uniform
            and Riemannian MALA pairs (Sec. III-C), plus the anchor term when options.anchorGeodesics > 0.
            Deterministic for options.seed, whatever the thread count.
            \param[in] progress called after every step, and while the anchors are computed with step 0 (may be
                empty).
            \throws ompl_kef::util::Exception on bad options, or when the batch (16 n bytes per pair) would need more
           than half of the available memory (refused before allocating). */
        std::shared_ptr<NeuralEnergyField> trainEikonalField(
            const robots::RobotModelConstPtr &robot, const NetworkArchitecture &architecture,
            const TrainingOptions &options, const std::function<void(const TrainingProgress &)> &progress = {});
    }  // namespace neural
}  // namespace ompl_kef

#endif
