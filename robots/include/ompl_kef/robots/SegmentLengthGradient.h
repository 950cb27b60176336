/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_SEGMENT_LENGTH_GRADIENT_H
#define OMPL_KEF_ROBOTS_SEGMENT_LENGTH_GRADIENT_H

#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief The gradient in the end point \p b of the metric length of the straight segment a -> b,
            L(b) = int_0^1 sqrt(2 T(a + t dq, dq)) dt with dq = b - a (continuous joints wrapped into [-pi, pi), as
            segmentMetricLength() does) and T = 1/2 dq^T M dq: the integrand's derivative is
            (M dq + t dT/dq) / sqrt(2 T) (computeKineticEnergyDerivatives()), integrated by the 8-point
            Gauss-Legendre rule (exact for polynomials of degree 15; segmentMetricLength() is the accurate value).
            \param[out] gradient resized to model.dimension()
            \return the 8-point approximation of L (0 for b = a, where the gradient is set to zero)
            \throws ompl_kef::util::Exception for \p a or \p b of the wrong size or not finite, or \p data of another
            model. */
        double segmentMetricLengthGradient(const RobotModel &model, RobotData &data,
                                           const Eigen::Ref<const Eigen::VectorXd> &a,
                                           const Eigen::Ref<const Eigen::VectorXd> &b, Eigen::VectorXd &gradient);
    }  // namespace robots
}  // namespace ompl_kef

#endif
