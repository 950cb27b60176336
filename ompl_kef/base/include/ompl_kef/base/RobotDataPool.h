/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BASE_ROBOT_DATA_POOL_H
#define OMPL_KEF_BASE_ROBOT_DATA_POOL_H

#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/PerThread.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_kef
{
    namespace base
    {
        /** \brief The per-thread workspace of a RobotDataPool: a RobotData and two joint vectors of scratch. */
        struct RobotWorkspace
        {
            /** \brief The robot's workspace for the metric core (mass matrix, quadrature scratch). */
            std::unique_ptr<robots::RobotData> data;
            /** \brief Scratch joint vector (n entries). */
            Eigen::VectorXd a;
            /** \brief Scratch joint vector (n entries). */
            Eigen::VectorXd b;
            /** \brief Keys of the distance memo of RiemannianStateSpace: per slot, both end points (2n values;
                NaN marks an empty slot). Exact: a hit compares every coordinate. */
            std::vector<double> memoKeys;
            /** \brief Values of the distance memo, one per slot. */
            std::vector<double> memoValues;
        };

        /** \brief One RobotData per thread for a shared robot model.

            OMPL calls state-space distances and objective costs from several threads at once (Benchmark,
            ParallelPlan, CForest), while a RobotData is a mutable workspace that must never be shared. A pool
            hands each calling thread its own workspace, created on the thread's first call and reused after
            that (no allocation on later calls). Workspaces live in thread-local storage (util::PerThread), so a
            pool may be copied freely between objects (copies share the workspaces); a thread's workspaces are
            freed when the thread ends, and those of pools that no longer exist when the thread next makes one. */
        class RobotDataPool
        {
        public:
            /** \brief Slots of each workspace's distance memo (a power of two). */
            static constexpr std::size_t MEMO_SLOTS = 4096;

            /** \brief A pool for \p model (not null). */
            explicit RobotDataPool(robots::RobotModelConstPtr model);

            /** \brief The calling thread's workspace (created on its first call from this thread). */
            RobotWorkspace &local() const;

            /** \brief The model. */
            const robots::RobotModel &model() const { return *model_; }

            /** \brief The model as a shared pointer. */
            const robots::RobotModelConstPtr &modelPtr() const { return model_; }

        private:
            robots::RobotModelConstPtr model_;
            util::PerThread<RobotWorkspace> workspaces_;
        };
    }  // namespace base
}  // namespace ompl_kef

#endif
