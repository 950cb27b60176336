/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_JOINT_MOTION_VALIDITY_H
#define OMPL_KEF_BASE_JOINT_MOTION_VALIDITY_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/JointStateMap.h>

#include <Eigen/Core>
#include <functional>

namespace ompl_kef
{
    namespace base
    {
        /** \brief Whether the motion between two joint configurations is valid; the signature of
            trajectory::MotionValidity, so that a PathTimer checks its smoothed curve with it. */
        using JointMotionValidity = std::function<bool(const Eigen::VectorXd &, const Eigen::VectorXd &)>;

        /** \brief The motion validity of \p si over joint configurations: each configuration is written into a
            state by \p map (over a copy of \p reference, which gives the rest of a state whose joints are not the
            whole of it); a state outside the space's bounds (si->satisfiesBounds()) makes the motion invalid,
            otherwise both are mapped by enforceBounds() (in a RiemannianStateSpace a continuous joint has no
            bounds, and one unwrapped past pi is wrapped back into its period) and checked by si->checkMotion().
            A plain RealVectorStateSpace bounds a continuous joint too: a configuration unwrapped past its bounds
            is invalid there, as the space cannot move across the seam. Thread-safe where \p si's validity
            checker is (each call allocates its own two states).
            \throws ompl_kef::util::Exception on a null \p si or \p map, a map that cannot write states, or no
            \p reference where the map's joints are not the whole state. */
        JointMotionValidity jointMotionValidity(const ompl::base::SpaceInformationPtr &si, JointStateMapPtr map,
                                                const ompl::base::State *reference = nullptr);

        /** \brief jointMotionValidity() through defaultJointStateMap(si->getStateSpace(), \p robot): for a
            RiemannianStateSpace (KefSetup's) or a plain RealVectorStateSpace of the robot's joints.
            \throws ompl_kef::util::Exception as defaultJointStateMap() and on a null \p si. */
        JointMotionValidity jointMotionValidity(const ompl::base::SpaceInformationPtr &si,
                                                const robots::RobotModel &robot);
    }  // namespace base
}  // namespace ompl_kef

#endif
