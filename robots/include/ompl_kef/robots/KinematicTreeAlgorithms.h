/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_KINEMATIC_TREE_ALGORITHMS_H
#define OMPL_KEF_ROBOTS_KINEMATIC_TREE_ALGORITHMS_H

#include <ompl_kef/robots/KinematicTree.h>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief Forward kinematics of every body and link frame: fills data.bodyRotation/bodyTranslation,
            data.motion and data.linkRotation/linkTranslation. Allocation-free. Throws ompl_kef::util::Exception only on
           a programming error: \p data made by another model, or q without model.dimension() entries. */
        void computeForwardKinematics(const KinematicTree &model, KinematicTreeData &data,
                                      const Eigen::Ref<const Eigen::VectorXd> &q);

        /** \brief Geometric Jacobian of link \p link at the configuration of the last computeForwardKinematics()
            call: rows 0-2 the linear velocity of the link frame's origin, rows 3-5 its angular velocity, both in
            world coordinates, per unit joint velocity of each planned joint (mimic joints add into their source
            column).
            \param[out] J a 6 x model.dimension() matrix, overwritten. Allocation-free; throws only on a
            programming error (data of another model, a link index out of range, J of the wrong width). */
        void computeLinkJacobian(const KinematicTree &model, const KinematicTreeData &data, int link,
                                 Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

        /** \brief M(q) by the composite rigid body algorithm (Featherstone), in world coordinates: the kinetic
            energy metric of Eq. (2) of the KEF paper. Updates the body frames and motion axes (not the link
            frames: call computeForwardKinematics() for those), fills data.H over the bodies, projects it onto the
            planned joints (mimic joints) and adds the armature.
            \return data.M. Allocation-free. */
        const Eigen::MatrixXd &computeCompositeRigidBodyMassMatrix(const KinematicTree &model, KinematicTreeData &data,
                                                                   const Eigen::Ref<const Eigen::VectorXd> &q);

        /** \brief M(q) and its partial derivatives dM/dq_k (data.dM[k]; the Christoffel symbols of Eq. (3) of the KEF
            paper are built from them), analytically: with M_ij = S_j . Ic_i S_i
            (j an ancestor of i or i itself), the derivative by joint k is S_j . (S_k x* Ic_i S_i) when j < k <= i
            in the tree, S_j . (S_k x* Ic_k - Ic_k S_k x) S_i when k lies strictly below i, and 0 otherwise
            (x and x* are the spatial motion and force cross products).
            \return data.dM. Allocation-free. */
        const std::vector<Eigen::MatrixXd> &computeCompositeRigidBodyMassMatrixDerivatives(
            const KinematicTree &model, KinematicTreeData &data, const Eigen::Ref<const Eigen::VectorXd> &q);

        /** \brief The kinetic energy T = 1/2 v^T M(q) v with dT/dv = M v (data.momentum) and
            dT/dq_k = 1/2 v^T (dM/dq_k) v (data.kineticEnergyGradient) in one O(n) pass, without M or dM/dq.
            Body twists V_b = V_parent + S_b thetadot_b go down the tree, spatial momenta h_b of the subtrees come
            back up; then (M v)_b = S_b . h_b and, since turning joint k moves its subtree rigidly about S_k while V_k
            stays, dT/dtheta_k = -h_k . (S_k x V_k) (x the spatial motion cross product). Mimic joints and the
            armature enter as in computeCompositeRigidBodyMassMatrix(). Also updates the body frames and motion
            axes. \return T. Allocation-free; throws ompl_kef::util::Exception only on a programming error (data of
            another model, q or v without model.dimension() entries). */
        double computeKineticEnergyRecursive(const KinematicTree &model, KinematicTreeData &data,
                                             const Eigen::Ref<const Eigen::VectorXd> &q,
                                             const Eigen::Ref<const Eigen::VectorXd> &v);
    }  // namespace robots
}  // namespace ompl_kef

#endif
