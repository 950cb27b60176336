/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Template definitions of PlanarArm. Include this file only where a scalar type other than double is
   needed (automatic differentiation); the double instantiation is compiled once in PlanarArm.cpp. */

#ifndef OMPL_KEF_ROBOTS_PLANAR_ARM_HXX
#define OMPL_KEF_ROBOTS_PLANAR_ARM_HXX

#include <ompl_kef/robots/PlanarArm.h>

#include <cmath>

namespace ompl_kef
{
    namespace robots
    {
        template <typename Scalar, typename QVector>
        void PlanarArm::linkDirections(const QVector &q, Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &U) const
        {
            using std::cos;
            using std::sin;
            Scalar theta(0.0);
            for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(links_.size()); ++j)
            {
                theta = theta + q[j];
                U(0, j) = cos(theta);
                U(1, j) = sin(theta);
            }
        }

        template <typename Scalar>
        void PlanarArm::comLeverArms(Eigen::Index i, const Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &U,
                                     Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &P) const
        {
            P.col(i) = U.col(i) * Scalar(links_[static_cast<std::size_t>(i)].com);
            for (Eigen::Index c = i - 1; c >= 0; --c)
            {
                P.col(c) = P.col(c + 1) + U.col(c) * Scalar(links_[static_cast<std::size_t>(c)].length);
            }
        }

        template <typename Scalar, typename QVector>
        void PlanarArm::massMatrixKernel(const QVector &q, Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &U,
                                         Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &P,
                                         Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &M) const
        {
            const Eigen::Index n = static_cast<Eigen::Index>(links_.size());
            linkDirections<Scalar>(q, U);
            M.setZero();
            for (Eigen::Index i = 0; i < n; ++i)
            {
                comLeverArms<Scalar>(i, U, P);
                addLinkToMassMatrix<Scalar>(i, P, M);
            }
            symmetrizeFromLower<Scalar>(M);
        }

        template <typename Scalar>
        void PlanarArm::addLinkToMassMatrix(Eigen::Index i, const Eigen::Matrix<Scalar, 2, Eigen::Dynamic> &P,
                                            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &M) const
        {
            const PlanarLink &link = links_[static_cast<std::size_t>(i)];
            // J_i(:, c) is P(:, c) turned by 90 degrees, so J_i(:, a) . J_i(:, b) = P(:, a) . P(:, b).
            for (Eigen::Index a = 0; a <= i; ++a)
            {
                for (Eigen::Index b = 0; b <= a; ++b)
                {
                    M(a, b) = M(a, b) + Scalar(link.mass) * P.col(a).dot(P.col(b)) + Scalar(link.inertia);
                }
            }
        }

        template <typename Scalar>
        void PlanarArm::symmetrizeFromLower(Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &M)
        {
            for (Eigen::Index a = 0; a < M.rows(); ++a)
            {
                for (Eigen::Index b = 0; b < a; ++b)
                {
                    M(b, a) = M(a, b);
                }
            }
        }

        template <typename Scalar>
        Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> PlanarArm::massMatrixT(
            const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &q) const
        {
            const Eigen::Index n = static_cast<Eigen::Index>(links_.size());
            Eigen::Matrix<Scalar, 2, Eigen::Dynamic> U(2, n), P(2, n);
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> M(n, n);
            massMatrixKernel<Scalar>(q, U, P, M);
            return M;
        }
    }  // namespace robots
}  // namespace ompl_kef

#endif
