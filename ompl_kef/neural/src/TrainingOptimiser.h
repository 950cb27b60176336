/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_SRC_NEURAL_TRAINING_OPTIMISER_H
#define OMPL_KEF_SRC_NEURAL_TRAINING_OPTIMISER_H

#include <ompl_kef/neural/EikonalTrainer.h>

#include <Eigen/Core>

namespace ompl_kef
{
    namespace neural
    {
        namespace training
        {
            /** Learning rate of step \p step (1-based) of options.steps: linear warm-up over options.warmupSteps to
                options.learningRate, then cosine decay to options.finalLearningRate. */
            double learningRate(const TrainingOptions &options, unsigned int step);

            /** Adam (Kingma and Ba) with beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8 and bias correction. */
            class AdamOptimiser
            {
            public:
                /** Zero moments for \p parameters parameters. */
                explicit AdamOptimiser(Eigen::Index parameters);

                /** Step \p step (1-based) with learning rate \p lr: updates the moments and \p theta from
                    \p gradient; false (nothing changed) when the gradient is not finite. */
                bool step(Eigen::VectorXd &theta, const Eigen::VectorXd &gradient, double lr, unsigned int step);

            private:
                Eigen::VectorXd m1_, m2_;
            };
        }  // namespace training
    }      // namespace neural
}  // namespace ompl_kef

#endif
