/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_UTIL_PER_THREAD_H
#define OMPL_KEF_UTIL_PER_THREAD_H

#include <cstdint>
#include <functional>
#include <memory>

namespace ompl_kef
{
    namespace util
    {
        namespace detail
        {
            /** \brief The calling thread's slot for the owner \p id, made by \p make on the thread's first call.
                Slots of owners that no longer exist (expired \p alive tokens) are freed when a thread makes a
                new slot. */
            void *perThreadSlot(std::uint64_t id, const std::weak_ptr<void> &alive,
                                const std::function<std::shared_ptr<void>()> &make);

            /** \brief A process-wide unique id for a new PerThread object. */
            std::uint64_t newPerThreadId();
        }  // namespace detail

        /** \brief One T per calling thread, for the workspaces (RobotData, collision objects) of objects that
            OMPL calls from several threads at once (Benchmark, ParallelPlan, CForest) through const methods.

            local() returns the calling thread's T, made by the factory on that thread's first call; later calls
            from the same thread take no lock and allocate nothing. Copies share the same slots. */
        template <typename T>
        class PerThread
        {
        public:
            /** \brief \p factory makes a thread's T. */
            explicit PerThread(std::function<std::unique_ptr<T>()> factory)
                : factory_(std::move(factory)), id_(detail::newPerThreadId()), alive_(std::make_shared<char>(0))
            {
            }

            /** \brief The calling thread's T. */
            T &local() const
            {
                return *static_cast<T *>(detail::perThreadSlot(
                    id_, alive_, [this]() -> std::shared_ptr<void> { return std::shared_ptr<T>(factory_()); }));
            }

        private:
            std::function<std::unique_ptr<T>()> factory_;
            std::uint64_t id_;
            std::shared_ptr<char> alive_;
        };
    }  // namespace util
}  // namespace ompl_kef

#endif
