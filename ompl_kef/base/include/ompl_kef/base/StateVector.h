/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_STATE_VECTOR_H
#define OMPL_KEF_BASE_STATE_VECTOR_H

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_kef/robots/MetricLength.h>

#include <Eigen/Core>

namespace ompl_kef
{
    namespace base
    {
        /** \brief The \p n joint values of \p state, a state of a RealVectorStateSpace (RiemannianStateSpace's
            states are), seen as an Eigen vector without a copy. */
        inline Eigen::Map<const Eigen::VectorXd> stateVector(const ompl::base::State *state, unsigned int n)
        {
            return {state->as<ompl::base::RealVectorStateSpace::StateType>()->values, static_cast<Eigen::Index>(n)};
        }

        /** \brief The \p n joint values of \p state as a writable Eigen vector (no copy): assigning to it sets the
            state. */
        inline Eigen::Map<Eigen::VectorXd> stateVector(ompl::base::State *state, unsigned int n)
        {
            return {state->as<ompl::base::RealVectorStateSpace::StateType>()->values, static_cast<Eigen::Index>(n)};
        }

        /** \brief The states of \p path (over such a space, \p n joints) as a joint path. */
        inline robots::JointPath jointPath(const ompl::geometric::PathGeometric &path, unsigned int n)
        {
            robots::JointPath joints;
            joints.reserve(path.getStateCount());
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                joints.emplace_back(stateVector(path.getState(i), n));
            }
            return joints;
        }

        /** \brief \p joints (\p n joints each) as a path of states of \p si, whose space is such a space; the inverse
            of jointPath(). */
        inline ompl::geometric::PathGeometric geometricPath(const ompl::base::SpaceInformationPtr &si,
                                                            const robots::JointPath &joints, unsigned int n)
        {
            ompl::geometric::PathGeometric path(si);
            ompl::base::State *state = si->allocState();
            for (const Eigen::VectorXd &q : joints)
            {
                stateVector(state, n) = q;
                path.append(state);
            }
            si->freeState(state);
            return path;
        }
    }  // namespace base
}  // namespace ompl_kef

#endif
