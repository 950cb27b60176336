/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The hot paths of the kinematic tree allocate nothing: malloc and friends are interposed in this test executable
// (glibc: the executable's definitions win for every shared library, Eigen's and libstdc++'s allocations included)
// and counted while a flag is set.

#include <gtest/gtest.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/robots/KinematicTreeAlgorithms.h>
#include <ompl_kef/robots/MetricLength.h>

#include <atomic>
#include <cstddef>

#include "SanitizedBuild.h"  // OMPL_KEF_SANITIZED: no malloc interposition, counts skipped

#ifndef OMPL_KEF_SANITIZED
extern "C"
{
    void *__libc_malloc(std::size_t);
    void *__libc_calloc(std::size_t, std::size_t);
    void *__libc_realloc(void *, std::size_t);
    void *__libc_memalign(std::size_t, std::size_t);
}
#endif

namespace
{
    std::atomic<bool> counting{false};
    std::atomic<long> allocations{0};

    inline void count()
    {
        if (counting.load(std::memory_order_relaxed))
        {
            allocations.fetch_add(1, std::memory_order_relaxed);
        }
    }

    /** Number of allocations made by \p f. */
    template <typename F>
    long allocationsIn(F &&f)
    {
        allocations = 0;
        counting = true;
        f();
        counting = false;
        return allocations.load();
    }
}  // namespace

#ifndef OMPL_KEF_SANITIZED
extern "C"
{
    void *malloc(std::size_t n)
    {
        count();
        return __libc_malloc(n);
    }
    void *calloc(std::size_t n, std::size_t size)
    {
        count();
        return __libc_calloc(n, size);
    }
    void *realloc(void *p, std::size_t n)
    {
        count();
        return __libc_realloc(p, n);
    }
    void *aligned_alloc(std::size_t alignment, std::size_t n)
    {
        count();
        return __libc_memalign(alignment, n);
    }
    int posix_memalign(void **p, std::size_t alignment, std::size_t n)
    {
        count();
        *p = __libc_memalign(alignment, n);
        return *p == nullptr ? 12 /* ENOMEM */ : 0;
    }
}
#endif

TEST(AllocationFree, CounterSeesAllocations)
{
#ifdef OMPL_KEF_SANITIZED
    GTEST_SKIP() << "allocation counting is off under sanitizers";
#endif
    // The oracle can fail: a dynamic Eigen vector and a std::vector are counted.
    EXPECT_GE(allocationsIn(
                  []
                  {
                      Eigen::VectorXd v(100);
                      v.setZero();
                      std::vector<int> w(10);
                      (void)v;
                  }),
              2);
    // ... and so are allocations inside the shared library (a RobotData's Eigen buffers).
    const auto robot = ompl_kef::catalogue::loadRobot("planar2");
    EXPECT_GE(allocationsIn([&] { robot->createData(); }), 3);
}

TEST(AllocationFree, FrankaMetricKernels)
{
#ifdef OMPL_KEF_SANITIZED
    GTEST_SKIP() << "allocation counting is off under sanitizers";
#endif
    using namespace ompl_kef::robots;
    const auto robot = ompl_kef::catalogue::loadRobot("franka");
    const auto &tree = static_cast<const KinematicTree &>(*robot);
    auto data = robot->createData();
    auto &treeData = static_cast<KinematicTreeData &>(*data);
    Eigen::VectorXd a(7), b(7);
    a << 0.1, -0.5, 0.3, -2.0, 0.4, 1.5, -0.6;
    b << 0.8, 0.2, -0.4, -1.2, -0.3, 2.5, 0.9;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
    const int tcp = tree.linkIndex("panda_hand_tcp");
    double sink = 0.0;
    // Warm-up outside the counted region (nothing is lazily allocated, but be fair).
    computeMassMatrixDerivatives(*robot, *data, a);
    EXPECT_EQ(allocationsIn([&] { sink += computeMassMatrix(*robot, *data, a)(0, 0); }), 0);
    EXPECT_EQ(allocationsIn([&] { sink += computeMassMatrixDerivatives(*robot, *data, b)[3](1, 2); }), 0);
    EXPECT_EQ(allocationsIn(
                  [&]
                  {
                      computeForwardKinematics(tree, treeData, a);
                      computeLinkJacobian(tree, treeData, tcp, J);
                      sink += J(0, 0);
                  }),
              0);
    EXPECT_EQ(allocationsIn([&] { sink += segmentMetricLength(*robot, *data, a, b); }), 0);
    EXPECT_EQ(allocationsIn([&] { sink += computeKineticEnergyDerivatives(*robot, *data, a, b); }), 0);
    EXPECT_TRUE(std::isfinite(sink));
}
