/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/collision/AllowedCollisionSampling.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <random>

namespace ompl_kef
{
    namespace collision
    {
        AllowedCollisionSamples sampleAllowedCollisions(const CollisionChecker &checker,
                                                        const AllowedCollisionSampling &options)
        {
            if (options.samples == 0)
            {
                throw util::Exception("allowed-collision sampling", "0 samples; expected at least 1");
            }
            const robots::RobotModel &robot = *checker.robot();
            const AllowedCollisionMatrix &given = checker.allowedCollisions();
            const int links = static_cast<int>(given.size());
            std::vector<std::uint64_t> hits(static_cast<std::size_t>(links * links), 0);
            auto data = checker.createData();
            std::mt19937_64 rng(options.seed);
            Eigen::VectorXd q(robot.dimension());
            std::vector<std::pair<int, int>> pairs;
            const std::uint64_t step = std::max<std::uint64_t>(1, options.samples / 100);
            for (std::uint64_t s = 0; s < options.samples; ++s)
            {
                q = util::uniformInBox(rng, robot.lowerBounds(), robot.upperBounds());
                checker.collidingLinkPairs(*data, q, pairs);
                for (const auto &[a, b] : pairs)
                {
                    ++hits[static_cast<std::size_t>(a * links + b)];
                }
                if (options.progress && ((s + 1) % step == 0 || s + 1 == options.samples))
                {
                    options.progress(s + 1, options.samples);
                }
            }
            AllowedCollisionSamples out{given, {}, options.samples};
            for (int a = 0; a < links; ++a)
            {
                for (int b = a + 1; b < links; ++b)
                {
                    if (!given.isChecked(a, b))
                    {
                        continue;
                    }
                    const std::uint64_t h = hits[static_cast<std::size_t>(a * links + b)];
                    out.counts.push_back(LinkPairCount{a, b, h});
                    if (h == 0)
                    {
                        out.matrix.set(a, b, AllowedCollisionMatrix::Reason::NEVER);
                    }
                    else if (h == options.samples)
                    {
                        out.matrix.set(a, b, AllowedCollisionMatrix::Reason::ALWAYS);
                    }
                }
            }
            return out;
        }
    }  // namespace collision
}  // namespace ompl_kef
