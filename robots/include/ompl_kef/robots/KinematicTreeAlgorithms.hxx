/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Template definitions of the kinematic-tree kernels (forward kinematics of the bodies and the composite rigid
   body algorithm) for any scalar type. Include this file only where a scalar type other than double is needed
   (automatic differentiation, e.g. Eigen::AutoDiffScalar); the double path is compiled once in
   KinematicTreeAlgorithms.cpp and runs through the same kernels. */

#ifndef OMPL_KEF_ROBOTS_KINEMATIC_TREE_ALGORITHMS_HXX
#define OMPL_KEF_ROBOTS_KINEMATIC_TREE_ALGORITHMS_HXX

#include <ompl_kef/robots/KinematicTreeAlgorithms.h>

#include <Eigen/Geometry>
#include <cmath>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief The workspace of the templated kernels for a scalar type other than double (KinematicTreeData
            has the same members for double). */
        template <typename Scalar>
        struct KinematicTreeWorkspace
        {
            /** \brief Sizes every buffer for \p model. */
            explicit KinematicTreeWorkspace(const KinematicTree &model)
                : bodyRotation(model.bodies().size()),
                  bodyTranslation(model.bodies().size()),
                  motion(model.bodies().size()),
                  compositeMass(model.bodies().size()),
                  compositeMoment(model.bodies().size()),
                  compositeInertia(model.bodies().size()),
                  force(model.bodies().size()),
                  H(model.bodies().size(), model.bodies().size()),
                  M(model.dimension(), model.dimension())
            {
            }
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 3, 3>> bodyRotation;
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 3, 1>> bodyTranslation;
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 6, 1>> motion;
            /** \brief See KinematicTreeData. */
            std::vector<Scalar> compositeMass;
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 3, 1>> compositeMoment;
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 3, 3>> compositeInertia;
            /** \brief See KinematicTreeData. */
            std::vector<Eigen::Matrix<Scalar, 6, 1>> force;
            /** \brief See KinematicTreeData. */
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> H;
            /** \brief See KinematicTreeData. */
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> M;
        };

        namespace detail
        {
            /** \brief sin and cos of \p angle (any scalar type). */
            template <typename Scalar>
            inline void sinCos(const Scalar &angle, Scalar &s, Scalar &c)
            {
                using std::cos;
                using std::sin;
                s = sin(angle);
                c = cos(angle);
            }

            /** \brief sin and cos of a double by glibc's sincos: one argument reduction, the same values as
                std::sin and std::cos. */
            inline void sinCos(const double &angle, double &s, double &c)
            {
                ::sincos(angle, &s, &c);
            }

            /** \brief Rotation by \p angle about the unit axis \p a: c I + s [a]x + (1 - c) a a^T (Rodrigues). */
            template <typename Scalar>
            inline Eigen::Matrix<Scalar, 3, 3> axisRotation(const Eigen::Vector3d &a, const Scalar &angle)
            {
                Scalar s, c;
                sinCos(angle, s, c);
                const Scalar t = Scalar(1.0) - c;
                Eigen::Matrix<Scalar, 3, 3> R;
                R(0, 0) = c + t * (a.x() * a.x());
                R(1, 1) = c + t * (a.y() * a.y());
                R(2, 2) = c + t * (a.z() * a.z());
                const Scalar xy = t * (a.x() * a.y());
                const Scalar xz = t * (a.x() * a.z());
                const Scalar yz = t * (a.y() * a.z());
                R(0, 1) = xy - s * a.z();
                R(1, 0) = xy + s * a.z();
                R(0, 2) = xz + s * a.y();
                R(2, 0) = xz - s * a.y();
                R(1, 2) = yz - s * a.x();
                R(2, 1) = yz + s * a.x();
                return R;
            }

            /** \brief Spatial force F = I S of a rigid-body inertia about the world origin (mass m, first moment
                h = m c, rotational inertia I about the origin) moving with twist S = (w, v): moment h x v + I w,
                force m v + w x h. */
            template <typename Scalar>
            inline Eigen::Matrix<Scalar, 6, 1> applyInertia(const Scalar &m, const Eigen::Matrix<Scalar, 3, 1> &h,
                                                            const Eigen::Matrix<Scalar, 3, 3> &I,
                                                            const Eigen::Matrix<Scalar, 6, 1> &S)
            {
                const Eigen::Matrix<Scalar, 3, 1> w = S.template head<3>();
                const Eigen::Matrix<Scalar, 3, 1> v = S.template tail<3>();
                Eigen::Matrix<Scalar, 6, 1> F;
                F.template head<3>() = h.cross(v) + I * w;
                F.template tail<3>() = m * v + w.cross(h);
                return F;
            }

            /** \brief Forward kinematics of the bodies: world frame of each body and its joint's motion subspace
                S = (axis, p x axis) (revolute) or (0, axis) (prismatic), about the world origin. */
            template <typename Scalar, typename QVector, typename Workspace>
            void bodyKinematics(const KinematicTree &model, const QVector &q, Workspace &w)
            {
                using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
                using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
                const std::vector<TreeBody> &bodies = model.bodies();
                for (std::size_t b = 0; b < bodies.size(); ++b)
                {
                    const TreeBody &B = bodies[b];
                    const Scalar theta = q[B.coordinate] * B.multiplier + B.offset;
                    Matrix3 Rj;
                    Vector3 pj;
                    if (B.parent < 0)
                    {
                        Rj = B.rotation.template cast<Scalar>();
                        pj = B.translation.template cast<Scalar>();
                    }
                    else
                    {
                        const auto p = static_cast<std::size_t>(B.parent);
                        Rj.noalias() = w.bodyRotation[p] * B.rotation.template cast<Scalar>();
                        pj = w.bodyTranslation[p];
                        pj.noalias() += w.bodyRotation[p] * B.translation.template cast<Scalar>();
                    }
                    const Vector3 axis = Rj * B.axis.template cast<Scalar>();
                    Eigen::Matrix<Scalar, 6, 1> &S = w.motion[b];
                    if (B.prismatic)
                    {
                        w.bodyRotation[b] = Rj;
                        w.bodyTranslation[b] = pj + axis * theta;
                        S.template head<3>().setZero();
                        S.template tail<3>() = axis;
                    }
                    else if (B.axis.x() == 0.0 && B.axis.y() == 0.0 && B.axis.z() == 1.0)
                    {
                        // The common z axis (modified-DH frames): Rj Rz(theta) mixes two columns.
                        Scalar s, c;
                        sinCos(theta, s, c);
                        w.bodyRotation[b].col(0) = Rj.col(0) * c + Rj.col(1) * s;
                        w.bodyRotation[b].col(1) = Rj.col(1) * c - Rj.col(0) * s;
                        w.bodyRotation[b].col(2) = Rj.col(2);
                        w.bodyTranslation[b] = pj;
                        S.template head<3>() = axis;
                        S.template tail<3>() = pj.cross(axis);
                    }
                    else
                    {
                        w.bodyRotation[b].noalias() = Rj * axisRotation<Scalar>(B.axis, theta);
                        w.bodyTranslation[b] = pj;
                        S.template head<3>() = axis;
                        S.template tail<3>() = pj.cross(axis);  // velocity of the point at the world origin
                    }
                }
            }

            /** \brief Composite rigid body algorithm after bodyKinematics(): composite inertias about the world
                origin, F_i = Ic_i S_i, H over the bodies (H_ij = S_j . F_i for j an ancestor of i or i itself), then
                M = G^T H G over the planned coordinates (mimic joints) plus the armature. */
            template <typename Scalar, typename Workspace>
            void compositeRigidBody(const KinematicTree &model, Workspace &w)
            {
                using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
                using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
                const std::vector<TreeBody> &bodies = model.bodies();
                const int nb = static_cast<int>(bodies.size());
                for (int b = 0; b < nb; ++b)
                {
                    const auto bs = static_cast<std::size_t>(b);
                    const TreeBody &B = bodies[bs];
                    const Matrix3 &R = w.bodyRotation[bs];
                    const Vector3 c = w.bodyTranslation[bs] + R * B.com.template cast<Scalar>();
                    w.compositeMass[bs] = Scalar(B.mass);
                    w.compositeMoment[bs] = c * B.mass;
                    Matrix3 I = R * B.inertia.template cast<Scalar>() * R.transpose();
                    I.diagonal().array() += c.squaredNorm() * B.mass;
                    I.noalias() -= (c * B.mass) * c.transpose();
                    w.compositeInertia[bs] = I;
                }
                for (int b = nb - 1; b >= 0; --b)
                {
                    const int p = bodies[static_cast<std::size_t>(b)].parent;
                    if (p >= 0)
                    {
                        const auto ps = static_cast<std::size_t>(p);
                        const auto bs = static_cast<std::size_t>(b);
                        w.compositeMass[ps] += w.compositeMass[bs];
                        w.compositeMoment[ps] += w.compositeMoment[bs];
                        w.compositeInertia[ps] += w.compositeInertia[bs];
                    }
                }
                w.H.setZero();
                for (int i = 0; i < nb; ++i)
                {
                    const auto is = static_cast<std::size_t>(i);
                    w.force[is] = applyInertia<Scalar>(w.compositeMass[is], w.compositeMoment[is],
                                                       w.compositeInertia[is], w.motion[is]);
                    w.H(i, i) = w.motion[is].dot(w.force[is]);
                    for (int j = bodies[is].parent; j >= 0; j = bodies[static_cast<std::size_t>(j)].parent)
                    {
                        const Scalar v = w.motion[static_cast<std::size_t>(j)].dot(w.force[is]);
                        w.H(i, j) = v;
                        w.H(j, i) = v;
                    }
                }
                // M = G^T H G: a body's joint velocity is multiplier * qdot[coordinate] (G = I without mimic joints).
                if (model.identityProjection())
                {
                    w.M = w.H;
                    w.M.diagonal() += model.armature().template cast<Scalar>();
                    return;
                }
                w.M.setZero();
                for (int a = 0; a < nb; ++a)
                {
                    const TreeBody &A = bodies[static_cast<std::size_t>(a)];
                    for (int b = 0; b < nb; ++b)
                    {
                        const TreeBody &B = bodies[static_cast<std::size_t>(b)];
                        w.M(A.coordinate, B.coordinate) += w.H(a, b) * (A.multiplier * B.multiplier);
                    }
                }
                for (Eigen::Index c = 0; c < w.M.rows(); ++c)
                {
                    w.M(c, c) += model.armature()[c];
                }
            }
        }  // namespace detail

        /** \brief M(q) for any scalar type (for automatic differentiation, e.g. Eigen::AutoDiffScalar): the
            kernels of computeCompositeRigidBodyMassMatrix() on a workspace of that type. Allocates; the double
            hot path is computeMassMatrix(). */
        template <typename Scalar>
        Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> compositeRigidBodyMassMatrixT(
            const KinematicTree &model, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &q)
        {
            KinematicTreeWorkspace<Scalar> w(model);
            detail::bodyKinematics<Scalar>(model, q, w);
            detail::compositeRigidBody<Scalar>(model, w);
            return w.M;
        }
    }  // namespace robots
}  // namespace ompl_kef

#endif
