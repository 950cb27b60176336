/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/util/PerThread.h>

#include <atomic>
#include <unordered_map>

namespace ompl_kef
{
    namespace util
    {
        namespace detail
        {
            namespace
            {
                struct Slot
                {
                    std::weak_ptr<void> alive;
                    std::shared_ptr<void> value;
                };

                struct ThreadSlots
                {
                    std::unordered_map<std::uint64_t, Slot> slots;
                    std::uint64_t lastId{0};
                    void *lastValue{nullptr};
                };
            }  // namespace

            std::uint64_t newPerThreadId()
            {
                static std::atomic<std::uint64_t> next{1};
                return next++;
            }

            void *perThreadSlot(std::uint64_t id, const std::weak_ptr<void> &alive,
                                const std::function<std::shared_ptr<void>()> &make)
            {
                thread_local ThreadSlots local;
                if (local.lastId == id)
                {
                    return local.lastValue;
                }
                auto it = local.slots.find(id);
                if (it == local.slots.end())
                {
                    for (auto s = local.slots.begin(); s != local.slots.end();)
                    {
                        s = s->second.alive.expired() ? local.slots.erase(s) : std::next(s);
                    }
                    it = local.slots.emplace(id, Slot{alive, make()}).first;
                }
                local.lastId = id;
                local.lastValue = it->second.value.get();
                return local.lastValue;
            }
        }  // namespace detail
    }      // namespace util
}  // namespace ompl_kef
