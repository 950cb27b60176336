/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "TrainingOptimiser.h"

#include <algorithm>
#include <cmath>

namespace ompl_kef
{
    namespace neural
    {
        namespace training
        {
            double learningRate(const TrainingOptions &options, unsigned int step)
            {
                double lr;
                if (step <= options.warmupSteps)
                {
                    lr = options.learningRate * step / std::max(1u, options.warmupSteps);
                }
                else
                {
                    const double span = std::max(1u, options.steps - options.warmupSteps);
                    const double x = std::min(1.0, (step - options.warmupSteps) / span);
                    lr = options.finalLearningRate +
                         0.5 * (options.learningRate - options.finalLearningRate) * (1.0 + std::cos(M_PI * x));
                }
                return lr;
            }

            AdamOptimiser::AdamOptimiser(Eigen::Index parameters)
                : m1_(Eigen::VectorXd::Zero(parameters)), m2_(Eigen::VectorXd::Zero(parameters))
            {
            }

            bool AdamOptimiser::step(Eigen::VectorXd &theta, const Eigen::VectorXd &gradient, double lr,
                                     unsigned int step)
            {
                constexpr double BETA1 = 0.9, BETA2 = 0.999, ADAM_EPS = 1e-8;
                if (!gradient.allFinite())
                {
                    return false;
                }
                m1_ = BETA1 * m1_ + (1.0 - BETA1) * gradient;
                m2_ = BETA2 * m2_ + (1.0 - BETA2) * gradient.cwiseAbs2();
                const double c1 = 1.0 - std::pow(BETA1, step), c2 = 1.0 - std::pow(BETA2, step);
                theta.array() -= lr * (m1_.array() / c1) / ((m2_.array() / c2).sqrt() + ADAM_EPS);
                return true;
            }
        }  // namespace training
    }      // namespace neural
}  // namespace ompl_kef
