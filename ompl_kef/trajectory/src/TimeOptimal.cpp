/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/trajectory/LinearProgram2D.h>
#include <ompl_kef/trajectory/PathConstraints.h>
#include <ompl_kef/trajectory/SmoothPath.h>
#include <ompl_kef/trajectory/TimeOptimal.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ompl_kef
{
    namespace trajectory
    {
        namespace
        {
            /** Relative widening of a controllable set, so that rounding never empties the next LP. */
            constexpr double SET_SLACK = 1e-10;

            double cap(const PathConstraints &c, std::size_t i)
            {
                const double x = c.speedSquaredCap(i);
                if (!std::isfinite(x))
                    throw util::Exception("timeOptimal: no velocity limit bounds the speed at s = " +
                                          std::to_string(c.grid()[i]) + " (grid point " + std::to_string(i) + ")");
                return x;
            }

            /** The largest u at x on segment i (rows of i at (u, x), rows of i + 1 at (u, x + d u), next point in
                \p next); the largest value that keeps the next point in \p next when rounding leaves none. */
            double greedyAcceleration(const PathConstraints &c, std::size_t i, double x, const SpeedInterval &next)
            {
                const double d = 2.0 * (c.grid()[i + 1] - c.grid()[i]);
                double lo = (next.lo - x) / d, hi = (next.hi - x) / d;
                const double kLo = lo, kHi = hi;
                auto bound = [&](double a, double lower, double upper)
                {
                    if (a > 0.0)
                    {
                        hi = std::min(hi, upper / a);
                        lo = std::max(lo, lower / a);
                    }
                    else if (a < 0.0)
                    {
                        hi = std::min(hi, lower / a);
                        lo = std::max(lo, upper / a);
                    }
                };
                for (std::size_t k = 0; k < c.rowCount(i); ++k)
                {
                    const ConstraintRow &r = c.row(i, k);
                    bound(r.a, r.lo - r.b * x, r.hi - r.b * x);
                }
                for (std::size_t k = 0; k < c.rowCount(i + 1); ++k)
                {
                    const ConstraintRow &r = c.row(i + 1, k);
                    bound(r.a + d * r.b, r.lo - r.b * x, r.hi - r.b * x);
                }
                return std::clamp(std::max(hi, lo), kLo, kHi);
            }
        }  // namespace

        std::vector<SpeedInterval> controllableSets(const PathConstraints &c)
        {
            const std::vector<double> &s = c.grid();
            const std::size_t N = s.size() - 1;
            std::vector<SpeedInterval> K(N + 1);
            K[N] = {0.0, 0.0};
            LinearProgram2D lp;
            for (std::size_t i = N; i-- > 0;)
            {
                const double d = 2.0 * (s[i + 1] - s[i]), xCap = cap(c, i);
                const double slack = SET_SLACK * std::max(K[i + 1].hi, 1e-6);
                const double lo = K[i + 1].lo - slack, hi = K[i + 1].hi + slack;
                lp.reset((lo - xCap) / d, hi / d, 0.0, xCap);
                for (std::size_t k = 0; k < c.rowCount(i); ++k)
                {
                    const ConstraintRow &r = c.row(i, k);
                    lp.addRange(r.a, r.b, r.lo, r.hi);
                }
                for (std::size_t k = 0; k < c.rowCount(i + 1); ++k)
                {
                    const ConstraintRow &r = c.row(i + 1, k);
                    lp.addRange(r.a + d * r.b, r.b, r.lo, r.hi);
                }
                lp.addRange(d, 1.0, lo, hi);
                double u = 0.0, xMax = 0.0, xMin = 0.0;
                if (!lp.maximise(0.0, 1.0, u, xMax) || !lp.maximise(0.0, -1.0, u, xMin))
                    throw util::Exception("timeOptimal: no speed at s = " + std::to_string(s[i]) + " (grid point " +
                                          std::to_string(i) + ") meets the joint limits and still stops at the end");
                K[i] = {std::max(0.0, xMin), std::max(0.0, xMax)};
            }
            return K;
        }

        SpeedProfile timeOptimal(const PathConstraints &c)
        {
            const std::vector<SpeedInterval> K = controllableSets(c);
            const std::vector<double> &s = c.grid();
            if (K[0].lo > SET_SLACK * std::max(K[0].hi, 1.0))
                throw util::Exception("timeOptimal: the path cannot start at rest under the joint limits");
            std::vector<double> x(s.size(), 0.0);
            for (std::size_t i = 0; i + 1 < s.size(); ++i)
            {
                const double u = greedyAcceleration(c, i, x[i], K[i + 1]);
                x[i + 1] = std::clamp(x[i] + 2.0 * (s[i + 1] - s[i]) * u, std::max(0.0, K[i + 1].lo), K[i + 1].hi);
            }
            x.back() = 0.0;
            return SpeedProfile(s, std::move(x));
        }

        void checkVelocityLimitsForTimeOptimal(const robots::RobotModel &model, const robots::JointLimits &limits)
        {
            checkJointLimits(model, limits);
            std::string missing;
            for (unsigned int j = 0; j < model.dimension(); ++j)
                if (!std::isfinite(limits.velocity[j]))
                    missing += (missing.empty() ? "" : ", ") + model.jointNames()[j];
            if (!missing.empty())
                throw util::Exception(
                    "timeOptimal: the time-optimal traversal needs a finite velocity limit on every "
                    "joint of '" +
                    model.name() + "'; none for " + missing + " (give limits with max_velocity)");
        }

        SpeedProfile timeOptimal(const SmoothPath &path, const robots::RobotModel &model,
                                 const robots::JointLimits &limits, const TimingOptions &options)
        {
            checkVelocityLimitsForTimeOptimal(model, limits);
            const PathConstraints constraints(path, model, limits, timingGrid(path, options), options.gravity);
            return timeOptimal(constraints);
        }
    }  // namespace trajectory
}  // namespace ompl_kef
