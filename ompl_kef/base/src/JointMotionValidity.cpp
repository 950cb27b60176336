/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/ScopedState.h>
#include <ompl_kef/base/JointMotionValidity.h>
#include <ompl_kef/util/Exception.h>

#include <memory>
#include <utility>

namespace ompl_kef
{
    namespace base
    {
        JointMotionValidity jointMotionValidity(const ompl::base::SpaceInformationPtr &si, JointStateMapPtr map,
                                                const ompl::base::State *reference)
        {
            if (!si || !map)
                throw util::Exception("jointMotionValidity", "needs a SpaceInformation and a JointStateMap");
            if (!map->canWriteStates())
                throw util::Exception("jointMotionValidity", "the JointStateMap cannot write states");
            if (!reference && !map->jointsAreWholeState())
                throw util::Exception("jointMotionValidity",
                                      "the joints are not the whole state; give a reference state for the rest");
            // The reference is copied now: the callback may outlive the caller's state.
            auto base = std::make_shared<ompl::base::ScopedState<>>(si->getStateSpace());
            if (reference)
                *base = reference;
            return [si, map = std::move(map), base](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
            {
                ompl::base::ScopedState<> from(*base), to(*base);
                map->fromJoints(a, from.get());
                map->fromJoints(b, to.get());
                // Outside a joint's bounds is invalid, not clamped into them; a continuous joint has none in a
                // RiemannianStateSpace, and enforceBounds() then wraps it into its period.
                if (!si->satisfiesBounds(from.get()) || !si->satisfiesBounds(to.get()))
                    return false;
                si->enforceBounds(from.get());
                si->enforceBounds(to.get());
                return si->checkMotion(from.get(), to.get());
            };
        }

        JointMotionValidity jointMotionValidity(const ompl::base::SpaceInformationPtr &si,
                                                const robots::RobotModel &robot)
        {
            if (!si)
                throw util::Exception("jointMotionValidity", "needs a SpaceInformation");
            return jointMotionValidity(si, defaultJointStateMap(si->getStateSpace(), robot));
        }
    }  // namespace base
}  // namespace ompl_kef
