/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/RobotDataPool.h>
#include <ompl_kef/util/Exception.h>

#include <limits>

namespace ompl_kef
{
    namespace base
    {
        RobotDataPool::RobotDataPool(robots::RobotModelConstPtr model)
            : model_(std::move(model)),
              workspaces_(
                  [m = model_.get()]
                  {
                      auto w = std::make_unique<RobotWorkspace>();
                      w->data = m->createData();
                      w->a = Eigen::VectorXd::Zero(m->dimension());
                      w->b = Eigen::VectorXd::Zero(m->dimension());
                      w->memoKeys.assign(MEMO_SLOTS * 2 * m->dimension(), std::numeric_limits<double>::quiet_NaN());
                      w->memoValues.assign(MEMO_SLOTS, 0.0);
                      return w;
                  })
        {
            if (!model_)
            {
                throw util::Exception("RobotDataPool", "null robot model; expected a model");
            }
        }

        RobotWorkspace &RobotDataPool::local() const
        {
            return workspaces_.local();
        }
    }  // namespace base
}  // namespace ompl_kef
