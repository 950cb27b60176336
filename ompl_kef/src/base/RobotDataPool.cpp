/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/base/RobotDataPool.h>

#include <atomic>
#include <limits>
#include <unordered_map>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            std::atomic<std::uint64_t> nextPoolId{1};

            struct LastUsed
            {
                std::uint64_t id{0};
                RobotWorkspace *workspace{nullptr};
            };
        }  // namespace

        RobotDataPool::RobotDataPool(robots::RobotModelConstPtr model) : model_(std::move(model)), id_(nextPoolId++)
        {
            if (!model_)
            {
                throw Exception("RobotDataPool", "null robot model; expected a model");
            }
        }

        RobotWorkspace &RobotDataPool::local() const
        {
            thread_local std::unordered_map<std::uint64_t, RobotWorkspace> workspaces;
            thread_local LastUsed last;
            if (last.id == id_)
            {
                return *last.workspace;
            }
            auto it = workspaces.find(id_);
            if (it == workspaces.end())
            {
                RobotWorkspace w;
                w.data = model_->createData();
                w.a = Eigen::VectorXd::Zero(model_->dimension());
                w.b = Eigen::VectorXd::Zero(model_->dimension());
                w.memoKeys.assign(MEMO_SLOTS * 2 * model_->dimension(), std::numeric_limits<double>::quiet_NaN());
                w.memoValues.assign(MEMO_SLOTS, 0.0);
                it = workspaces.emplace(id_, std::move(w)).first;
            }
            last = {id_, &it->second};
            return it->second;
        }
    }  // namespace base
}  // namespace ompl_kef
