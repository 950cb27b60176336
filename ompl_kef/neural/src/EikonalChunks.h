/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_SRC_NEURAL_EIKONAL_CHUNKS_H
#define OMPL_KEF_SRC_NEURAL_EIKONAL_CHUNKS_H

#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/NeuralEnergyField.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_kef
{
    namespace neural
    {
        namespace training
        {
            /** Fixed number of loss chunks: each is summed on its own and the chunks are added in order, so
                that the loss and its gradient do not depend on the thread count. */
            constexpr unsigned int LOSS_CHUNKS = 16;

            /** The eikonal loss of one batch in LOSS_CHUNKS chunks: run() sums chunk k on its own (any thread, in
                any order), finish() adds the chunks in order, so that the loss and its gradient do not depend on
                the thread count or on what else the threads compute meanwhile (the training step runs the
                anchors' terms beside the chunks). */
            class EikonalChunks
            {
            public:
                /** Holds references to all four arguments and a copy of \p speed (TrainingOptions::speed; empty: none).
                   \throws ompl_kef::util::Exception when the batch's shapes do
                   not match the field and the robot. */
                EikonalChunks(const NeuralEnergyField &field, const robots::RobotModel &robot,
                              const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                              bool wantGradient, const SpeedModel &speed = {});

                /** Sums the squared residuals (and their gradient) of chunk \p k < LOSS_CHUNKS. */
                void run(unsigned int k);

                /** The loss of the batch from the chunks run, and its gradient into \p gradient when not null. */
                double finish(Eigen::VectorXd *gradient) const;

            private:
                const NeuralEnergyField &field_;
                const robots::RobotModel &robot_;
                const Eigen::Ref<const Eigen::MatrixXd> q1_, q2_;
                const bool wantGradient_;
                const SpeedModel speed_;
                std::vector<Eigen::VectorXd> chunkGrad_;
                std::vector<double> chunkSum_;
                std::vector<long> chunkCount_;
            };
        }  // namespace training
    }      // namespace neural
}  // namespace ompl_kef

#endif
