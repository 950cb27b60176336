/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_STATE_VECTOR_H
#define OMPL_KEF_BASE_STATE_VECTOR_H

#include <ompl/base/spaces/RealVectorStateSpace.h>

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
    }  // namespace base
}  // namespace ompl_kef

#endif
