/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_NEURAL_PARAMETER_GRADIENT_CHECK_H
#define OMPL_KEF_TESTS_NEURAL_PARAMETER_GRADIENT_CHECK_H

#include <gtest/gtest.h>
#include <ompl_kef/neural/NeuralEnergyField.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace kef_test
{
    /** \brief Expects \p grad to be the gradient of \p loss with respect to the network parameters of \p field
        (central differences, step 1e-6; agreement to 1e-7 of the largest entry, which must exceed 1e-3). The
        parameters are restored afterwards. */
    inline void expectParameterGradient(ompl_kef::neural::NeuralEnergyField &field, const Eigen::VectorXd &grad,
                                        const std::function<double()> &loss)
    {
        const Eigen::VectorXd theta = field.network().parameters();
        ASSERT_EQ(grad.size(), theta.size());
        const double h = 1e-6;
        double maxError = 0.0, maxGrad = 0.0;
        for (Eigen::Index k = 0; k < theta.size(); ++k)
        {
            Eigen::VectorXd tp = theta, tm = theta;
            tp[k] += h;
            tm[k] -= h;
            field.setParameters(tp);
            const double lp = loss();
            field.setParameters(tm);
            const double lm = loss();
            maxError = std::max(maxError, std::abs((lp - lm) / (2 * h) - grad[k]));
            maxGrad = std::max(maxGrad, std::abs(grad[k]));
        }
        field.setParameters(theta);
        EXPECT_GT(maxGrad, 1e-3);
        EXPECT_LT(maxError, 1e-7 * std::max(1.0, maxGrad));
    }
}  // namespace kef_test

#endif
