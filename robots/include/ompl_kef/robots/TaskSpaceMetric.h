/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_TASK_SPACE_METRIC_H
#define OMPL_KEF_ROBOTS_TASK_SPACE_METRIC_H

#include <ompl_kef/robots/LinkJacobian.h>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief Which motion of a link a task-space velocity x' describes. */
        enum class TaskSpace
        {
            POSITION,  ///< x' = v, the linear velocity of the link origin (3 entries, m/s)
            POSE,      ///< x' = (v, w), linear then angular velocity (6 entries, m/s and rad/s), world frame
        };

        /** \brief Number of entries of a task-space velocity: 3 for POSITION, 6 for POSE. */
        inline int taskSpaceDimension(TaskSpace space)
        {
            return space == TaskSpace::POSITION ? 3 : 6;
        }

        /** \brief The kinetic-energy metric pulled back to the task space of link \p link at \p q (the paper's
            task-space metric, Sec. IV): Lambda(q) = (J M^-1 J^T)^-1, with J the rows of the geometric Jacobian
            that \p space names and M = M(q). It is J#^T M J# for the M-weighted pseudo-inverse
            J# = M^-1 J^T (J M^-1 J^T)^-1, so 1/2 x'^T Lambda x' is the kinetic energy of the joint velocity
            q' = J# x', the least kinetic energy of all q' with J q' = x' (the Lagrange condition
            M q' = J^T mu of minimising 1/2 q'^T M q' subject to J q' = x'); it is Khatib's operational-space
            inertia. The Euclidean pseudo-inverse J+ = J^T (J J^T)^-1 would give J+^T M J+ >= Lambda, the energy of
            the joint motion of least joint-space speed, which depends on the joints' units and is not the least
            energy. Thread-safe with one \p data per thread; allocates.
            \return a symmetric positive definite taskSpaceDimension() square matrix
            \throws ompl_kef::util::Exception as computeGeometricJacobian(), and at a kinematic singularity (J M^-1 J^T
            not positive definite to working precision: rank of J below the task dimension, as for POSE on a
            robot of fewer than six joints). */
        Eigen::MatrixXd computeTaskSpaceMetric(const RobotModel &model, RobotData &data, int link,
                                               const Eigen::Ref<const Eigen::VectorXd> &q, TaskSpace space);

        /** \brief The joint velocity of least kinetic energy that moves link \p link with task-space velocity
            \p taskVelocity at \p q: q' = M^-1 J^T (J M^-1 J^T)^-1 x' (see computeTaskSpaceMetric()), so that
            J q' = x' and q'^T M q' = x'^T Lambda x'.
            \throws ompl_kef::util::Exception as computeTaskSpaceMetric(), and for a \p taskVelocity without
            taskSpaceDimension() finite entries. */
        Eigen::VectorXd minimumEnergyJointVelocity(const RobotModel &model, RobotData &data, int link,
                                                   const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &taskVelocity,
                                                   TaskSpace space);
    }  // namespace robots
}  // namespace ompl_kef

#endif
