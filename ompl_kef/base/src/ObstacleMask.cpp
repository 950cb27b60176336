/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/util/Console.h>
#include <ompl_kef/base/ObstacleMask.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

#include <atomic>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            /** \brief The shared state of fillMask(): the mask, the workers' count of nodes done, their stop
                flag and failures, and the condition the calling thread waits on. */
            class MaskWorkers
            {
            public:
                MaskWorkers(const field::Grid &grid, unsigned int threads)
                    : grid_(grid), workers_(std::max(1u, threads)), mask_(grid.size(), 0), failures_(workers_)
                {
                }

                unsigned int workers() const { return workers_; }

                /** \brief Worker \p w: the predicate made by \p makeWorker on nodes w, w + workers, ... until done
                    or stopped; an exception stops every worker and is kept. */
                template <typename MakeWorker>
                void run(unsigned int w, const MakeWorker &makeWorker)
                {
                    try
                    {
                        auto isValid = makeWorker();
                        int multi[field::Grid::MAX_DIMENSION];
                        Eigen::VectorXd q(grid_.dimension());
                        for (std::size_t i = w; i < grid_.size() && !stop_.load(std::memory_order_relaxed);
                             i += workers_)
                        {
                            grid_.multiIndex(i, multi);
                            for (unsigned int k = 0; k < grid_.dimension(); ++k)
                            {
                                q[k] = grid_.coordinate(k, multi[k]);
                            }
                            mask_[i] = isValid(q) ? 0 : 1;
                            done_.fetch_add(1, std::memory_order_relaxed);
                        }
                    }
                    catch (...)
                    {
                        failures_[w] = std::current_exception();
                        stop_ = true;
                    }
                    {
                        const std::lock_guard<std::mutex> lock(endMutex_);
                        ++endedWorkers_;
                    }
                    ended_.notify_all();
                }

                /** \brief On the calling thread while the workers run: reports progress, waking when a worker
                    ends (or every 250 ms), so that a finished mask is returned at once, not after a whole period.
                    An exception of \p progress stops the workers and is returned. */
                std::exception_ptr watch(const ObstacleMask::Progress &progress)
                {
                    try
                    {
                        while (progress && !stop_.load() && done_.load() < grid_.size())
                        {
                            progress(done_.load(), grid_.size());
                            std::unique_lock<std::mutex> lock(endMutex_);
                            ended_.wait_for(lock, std::chrono::milliseconds(250),
                                            [&] { return endedWorkers_ == workers_ || stop_.load(); });
                        }
                    }
                    catch (...)
                    {
                        stop_ = true;
                        return std::current_exception();
                    }
                    return nullptr;
                }

                /** \brief After the workers are joined: rethrows \p progressFailure, else the first worker's
                    failure, else reports the end and returns the mask. */
                std::vector<std::uint8_t> finish(const std::exception_ptr &progressFailure,
                                                 const ObstacleMask::Progress &progress)
                {
                    if (progressFailure)
                    {
                        std::rethrow_exception(progressFailure);
                    }
                    for (const std::exception_ptr &failure : failures_)
                    {
                        if (failure)
                        {
                            std::rethrow_exception(failure);
                        }
                    }
                    if (progress)
                    {
                        progress(grid_.size(), grid_.size());
                    }
                    return std::move(mask_);
                }

            private:
                const field::Grid &grid_;
                const unsigned int workers_;
                std::vector<std::uint8_t> mask_;
                std::atomic<std::size_t> done_{0};
                std::atomic<bool> stop_{false};
                std::vector<std::exception_ptr> failures_;
                std::mutex endMutex_;
                std::condition_variable ended_;
                unsigned int endedWorkers_{0};
            };

            /** \brief Runs one predicate per worker thread (made by \p makeWorker on that thread) over strided
                nodes; the calling thread reports progress. An exception of a predicate, of a worker's set-up or of
                \p progress stops every worker, and the first one propagates once all have been joined. */
            template <typename MakeWorker>
            std::vector<std::uint8_t> fillMask(const field::Grid &grid, unsigned int threads,
                                               const ObstacleMask::Progress &progress, const MakeWorker &makeWorker)
            {
                MaskWorkers workers(grid, threads);
                std::vector<std::thread> pool;
                for (unsigned int w = 0; w < workers.workers(); ++w)
                {
                    pool.emplace_back([&workers, &makeWorker, w] { workers.run(w, makeWorker); });
                }
                const std::exception_ptr progressFailure = workers.watch(progress);
                for (std::thread &t : pool)
                {
                    t.join();
                }
                return workers.finish(progressFailure, progress);
            }
        }  // namespace

        std::vector<std::uint8_t> ObstacleMask::compute(const field::Grid &grid,
                                                        const std::function<bool(const Eigen::VectorXd &)> &isValid,
                                                        unsigned int threads, const Progress &progress)
        {
            return fillMask(grid, threads, progress, [&] { return std::cref(isValid); });
        }

        std::vector<std::uint8_t> ObstacleMask::compute(const field::Grid &grid, const ompl::base::StateSpacePtr &space,
                                                        const ompl::base::StateValidityChecker &checker,
                                                        unsigned int threads, const Progress &progress)
        {
            if (space->getDimension() != grid.dimension())
            {
                throw util::Exception("ObstacleMask", "state space dimension " + std::to_string(space->getDimension()) +
                                                          " differs from the grid's " +
                                                          std::to_string(grid.dimension()));
            }
            if (space->getValueLocations().size() != grid.dimension())
            {
                throw util::Exception("ObstacleMask", "state space '" + space->getName() +
                                                          "' is not set up; call SpaceInformation::setup() first");
            }
            return fillMask(grid, threads, progress,
                            [&]
                            {
                                // One state per worker thread, freed when the worker ends.
                                std::shared_ptr<ompl::base::State> state(
                                    space->allocState(), [&space](ompl::base::State *s) { space->freeState(s); });
                                std::vector<double> reals(grid.dimension());
                                return [state, reals, &space, &checker](const Eigen::VectorXd &q) mutable
                                {
                                    std::copy(q.data(), q.data() + q.size(), reals.begin());
                                    space->copyFromReals(state.get(), reals);
                                    return checker.isValid(state.get());
                                };
                            });
        }

        std::string ObstacleMask::describe(const field::Grid &grid)
        {
            std::ostringstream out;
            out << "grid";
            for (unsigned int k = 0; k < grid.dimension(); ++k)
            {
                out << " [" << robots::formatDouble(grid.lower(k)) << "," << robots::formatDouble(grid.upper(k)) << "]x"
                    << grid.count(k) << (grid.periodic(k) ? "p" : "");
            }
            return out.str();
        }

        namespace
        {
            /** \brief 64-bit FNV-1a. */
            std::uint64_t fnv1a(const void *bytes, std::size_t size, std::uint64_t h = 1469598103934665603ULL)
            {
                const auto *p = static_cast<const unsigned char *>(bytes);
                for (std::size_t i = 0; i < size; ++i)
                {
                    h = (h ^ p[i]) * 1099511628211ULL;
                }
                return h;
            }

            constexpr const char *MASK_CACHE_MAGIC = "ompl_kef obstacle mask v1";
        }  // namespace

        std::vector<std::uint8_t> ObstacleMask::computeCached(const field::Grid &grid,
                                                              const ompl::base::StateSpacePtr &space,
                                                              const ompl::base::StateValidityChecker &checker,
                                                              const std::string &key, const std::string &cacheDirectory,
                                                              unsigned int threads, const Progress &progress)
        {
            const std::string identity = key + "\n" + describe(grid);
            std::ostringstream name;
            name << cacheDirectory << "/mask-" << std::hex << fnv1a(identity.data(), identity.size()) << ".bin";
            const std::string file = name.str();
            {
                std::ifstream in(file, std::ios::binary);
                std::string magic, stored;
                std::uint64_t size = 0, checksum = 0;
                if (in && std::getline(in, magic) && magic == MASK_CACHE_MAGIC)
                {
                    std::uint64_t identityLength = 0;
                    in.read(reinterpret_cast<char *>(&identityLength), sizeof(identityLength));
                    if (in && identityLength == identity.size())
                    {
                        stored.resize(identityLength);
                        in.read(&stored[0], static_cast<std::streamsize>(identityLength));
                        in.read(reinterpret_cast<char *>(&size), sizeof(size));
                        in.read(reinterpret_cast<char *>(&checksum), sizeof(checksum));
                        if (in && stored == identity && size == grid.size())
                        {
                            std::vector<std::uint8_t> mask(grid.size());
                            in.read(reinterpret_cast<char *>(mask.data()), static_cast<std::streamsize>(mask.size()));
                            if (in && fnv1a(mask.data(), mask.size()) == checksum)
                            {
                                return mask;
                            }
                        }
                    }
                }
            }
            std::vector<std::uint8_t> mask = compute(grid, space, checker, threads, progress);
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            const std::uint64_t identityLength = identity.size(), size = mask.size();
            const std::uint64_t checksum = fnv1a(mask.data(), mask.size());
            out << MASK_CACHE_MAGIC << "\n";
            out.write(reinterpret_cast<const char *>(&identityLength), sizeof(identityLength));
            out.write(identity.data(), static_cast<std::streamsize>(identity.size()));
            out.write(reinterpret_cast<const char *>(&size), sizeof(size));
            out.write(reinterpret_cast<const char *>(&checksum), sizeof(checksum));
            out.write(reinterpret_cast<const char *>(mask.data()), static_cast<std::streamsize>(mask.size()));
            if (!out)
            {
                OMPL_WARN("ObstacleMask: cannot write the cache file %s; the mask is not cached", file.c_str());
            }
            return mask;
        }
    }  // namespace base
}  // namespace ompl_kef
