/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <gtest/gtest.h>

#include <ompl_kef/util/PerThread.h>

#include <atomic>
#include <set>
#include <thread>

TEST(PerThread, OneObjectPerThreadAndPerOwner)
{
    std::atomic<int> made{0};
    const ompl_kef::util::PerThread<int> a([&] { return std::make_unique<int>(++made); });
    const ompl_kef::util::PerThread<int> b([&] { return std::make_unique<int>(100 + ++made); });
    int &a1 = a.local();
    EXPECT_EQ(&a1, &a.local());  // the same object on every call from one thread
    EXPECT_NE(&a1, &b.local());  // another owner, another object
    int *other = nullptr;
    std::thread t([&] { other = &a.local(); });
    t.join();
    EXPECT_NE(other, &a1);  // another thread, another object
    EXPECT_EQ(made.load(), 3);
    const auto copy = a;  // copies share the slots
    EXPECT_EQ(&copy.local(), &a1);
}

TEST(PerThread, ConcurrentThreadsGetDistinctObjects)
{
    const ompl_kef::util::PerThread<std::thread::id> p(
        [] { return std::make_unique<std::thread::id>(std::this_thread::get_id()); });
    std::vector<std::thread> threads;
    std::atomic<int> mismatches{0};
    for (int i = 0; i < 4; ++i)
    {
        threads.emplace_back([&] {
            for (int k = 0; k < 1000; ++k)
            {
                if (p.local() != std::this_thread::get_id())
                {
                    ++mismatches;
                }
            }
        });
    }
    for (auto &t : threads)
    {
        t.join();
    }
    EXPECT_EQ(mismatches.load(), 0);
}
