/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_LINK_JACOBIAN_H
#define OMPL_KEF_ROBOTS_LINK_JACOBIAN_H

#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief A geometric Jacobian: rows 0-2 the linear velocity of a link frame's origin, rows 3-5 its angular
            velocity, world coordinates, one column per planned joint. */
        using LinkJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

        /** \brief Step of the central differences of computeGeometricJacobian() on a model without an analytic
            Jacobian (rad or m): the truncation error is of order step^2, the rounding error of order 1e-16 / step,
            both near 1e-10 here. */
        constexpr double JACOBIAN_DIFFERENCE_STEP = 1e-6;

        /** \brief The geometric Jacobian of link \p link (an index of model.linkNames()) at \p q, for any model
            with links: computeLinkJacobian() on a KinematicTree (exact), central differences of
            computeLinkFrames() with JACOBIAN_DIFFERENCE_STEP on other models (such as PlanarArm), the angular
            columns from the rotation vector of R(q + h e_k) R(q - h e_k)^T / 2h. Leaves the link frames at \p q in
            data.linkFrames. Thread-safe with one \p data per thread.
            \param[out] J resized to 6 x model.dimension()
            \throws ompl_kef::util::Exception for a link index out of range, a \p q of the wrong size or not finite,
            \p data of another model, or a model without links. */
        void computeGeometricJacobian(const RobotModel &model, RobotData &data, int link,
                                      const Eigen::Ref<const Eigen::VectorXd> &q, LinkJacobian &J);
    }  // namespace robots
}  // namespace ompl_kef

#endif
