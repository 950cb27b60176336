/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_SRC_NEURAL_TRAINING_THREADS_H
#define OMPL_KEF_SRC_NEURAL_TRAINING_THREADS_H

#include <algorithm>
#include <exception>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ompl_kef
{
    namespace neural
    {
        /** Threading helpers of the eikonal training (internal). */
        namespace training
        {
            /** work(i) for every i in [0, count) on \p threads OpenMP threads, one item at a time in order of
                arrival; the first exception an item throws is rethrown once all have stopped (an exception must
                not leave the parallel region: std::terminate). */
            template <class Work>
            void parallelItems(int count, unsigned int threads, const Work &work)
            {
                std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
                for (int i = 0; i < count; ++i)
                {
                    try
                    {
                        work(i);
                    }
                    catch (...)
                    {
#pragma omp critical(ompl_kef_training_failure)
                        if (!failure)
                        {
                            failure = std::current_exception();
                        }
                    }
                }
                if (failure)
                {
                    std::rethrow_exception(failure);
                }
            }

            /** \p threads, or the number of hardware threads (at least 1) when it is 0. */
            inline unsigned int resolveThreads(unsigned int threads)
            {
                if (threads == 0)
                {
                    threads = std::max(1u, std::thread::hardware_concurrency());
                }
                return threads;
            }

            /** True on the thread that entered the parallel region (OpenMP's thread 0), or without OpenMP. */
            inline bool isCallingThread()
            {
#ifdef _OPENMP
                return omp_get_thread_num() == 0;
#else
                return true;
#endif
            }
        }  // namespace training
    }      // namespace neural
}  // namespace ompl_kef

#endif
