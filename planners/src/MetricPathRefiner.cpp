/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/planners/MetricPathRefiner.h>
#include <ompl_kef/util/Exception.h>

#include <array>
#include <chrono>
#include <cmath>
#include <numeric>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            double secondsSince(Clock::time_point start)
            {
                return std::chrono::duration<double>(Clock::now() - start).count();
            }

            std::string formatPoint(const Eigen::VectorXd &q)
            {
                std::string s = "(";
                for (Eigen::Index i = 0; i < q.size(); ++i)
                {
                    s += (i > 0 ? ", " : "") + std::to_string(q[i]);
                }
                return s + ")";
            }

            /** Scratch states of one refine() call. */
            class ScratchStates
            {
            public:
                explicit ScratchStates(const ompl::base::SpaceInformationPtr &si) : si_(si)
                {
                    for (auto &s : states_)
                    {
                        s = si_->allocState();
                    }
                }
                ~ScratchStates()
                {
                    for (auto *s : states_)
                    {
                        si_->freeState(s);
                    }
                }
                ScratchStates(const ScratchStates &) = delete;
                ScratchStates &operator=(const ScratchStates &) = delete;
                ompl::base::State *operator[](std::size_t i) const { return states_[i]; }

            private:
                const ompl::base::SpaceInformationPtr &si_;
                std::array<ompl::base::State *, 3> states_{};
            };
        }  // namespace

        MetricPathRefiner::MetricPathRefiner(ompl::base::SpaceInformationPtr si, robots::RobotModelConstPtr robot,
                                             MetricPathRefinerOptions options)
            : si_(std::move(si)), robot_(std::move(robot)), options_(options)
        {
            if (!si_ || !robot_)
            {
                throw util::Exception("MetricPathRefiner", "needs a space information and a robot; got a null pointer");
            }
            if (si_->getStateDimension() != robot_->dimension() ||
                dynamic_cast<const ompl::base::RealVectorStateSpace *>(si_->getStateSpace().get()) == nullptr)
            {
                throw util::Exception("MetricPathRefiner", "the state space has dimension " +
                                                               std::to_string(si_->getStateDimension()) +
                                                               "; expected " + "a real-vector space of the " +
                                                               std::to_string(robot_->dimension()) +
                                                               " joints of robot '" + robot_->name() + "'");
            }
        }

        void MetricPathRefiner::toState(const Eigen::VectorXd &q, ompl::base::State *state) const
        {
            double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            for (unsigned int i = 0; i < robot_->dimension(); ++i)
            {
                double x = q[i];
                if (robot_->isContinuous(i) && std::isfinite(x))
                {
                    const double lo = robot_->lowerBounds()[i];
                    x = lo + std::fmod(std::fmod(x - lo, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
                }
                v[i] = x;
            }
        }

        bool MetricPathRefiner::stateValid(const Eigen::VectorXd &q, ompl::base::State *scratch) const
        {
            if (!q.allFinite())
            {
                return false;
            }
            toState(q, scratch);
            return si_->satisfiesBounds(scratch) && si_->isValid(scratch);
        }

        bool MetricPathRefiner::motionValid(const Eigen::VectorXd &a, const Eigen::VectorXd &b, ompl::base::State *s1,
                                            ompl::base::State *s2) const
        {
            for (unsigned int i = 0; i < robot_->dimension(); ++i)
            {
                // The state space interpolates a continuous joint the short way round: a longer unwrapped
                // difference is another motion.
                if (robot_->isContinuous(i) && std::abs(b[i] - a[i]) >= M_PI)
                {
                    return false;
                }
            }
            toState(a, s1);
            toState(b, s2);
            return si_->checkMotion(s1, s2);
        }

        void MetricPathRefiner::wrap(robots::JointPath &path) const
        {
            ScratchStates s(si_);
            for (auto &q : path)
            {
                toState(q, s[0]);
                q = base::stateVector(s[0], robot_->dimension());
            }
        }

        std::string MetricPathRefiner::checkPath(const robots::JointPath &path) const
        {
            if (path.size() < 2)
            {
                return "has " + std::to_string(path.size()) + " states; expected at least 2";
            }
            ScratchStates s(si_);
            for (std::size_t k = 0; k < path.size(); ++k)
            {
                const Eigen::VectorXd &q = path[k];
                if (q.size() != static_cast<Eigen::Index>(robot_->dimension()))
                {
                    return "state " + std::to_string(k) + " has " + std::to_string(q.size()) + " joints; expected " +
                           std::to_string(robot_->dimension()) + " (robot '" + robot_->name() + "')";
                }
                if (!q.allFinite())
                {
                    return "state " + std::to_string(k) + " is not finite; expected finite joint values";
                }
                toState(q, s[0]);
                if (!si_->satisfiesBounds(s[0]))
                {
                    return "state " + std::to_string(k) + " " + formatPoint(q) +
                           " is outside the joint bounds; expected every state within them";
                }
                if (!si_->isValid(s[0]))
                {
                    return "state " + std::to_string(k) + " " + formatPoint(q) +
                           " is invalid (in collision); expected a valid path";
                }
            }
            for (std::size_t k = 1; k < path.size(); ++k)
            {
                toState(path[k - 1], s[0]);
                toState(path[k], s[1]);
                if (!si_->checkMotion(s[0], s[1]))
                {
                    return "motion " + std::to_string(k - 1) + "-" + std::to_string(k) +
                           " is invalid (in collision); expected a valid path";
                }
            }
            return {};
        }

        void MetricPathRefiner::shortcut(robots::JointPath &path, robots::RobotData &data, double deadline,
                                         MetricPathRefinerReport &report)
        {
            const auto start = Clock::now();
            ScratchStates s(si_);
            std::vector<double> lengths(path.size() - 1);
            for (std::size_t k = 0; k + 1 < path.size(); ++k)
            {
                lengths[k] = robots::segmentMetricLength(*robot_, data, path[k], path[k + 1]);
            }
            for (unsigned int attempt = 0; attempt < options_.shortcutAttempts && path.size() >= 3; ++attempt)
            {
                if (secondsSince(start) >= deadline)
                {
                    break;
                }
                const auto last = static_cast<int>(path.size()) - 1;
                const int i = rng_.uniformInt(0, last - 2);
                const int j = rng_.uniformInt(i + 2, last);
                const double along = std::accumulate(lengths.begin() + i, lengths.begin() + j, 0.0);
                const double direct = robots::segmentMetricLength(*robot_, data, path[static_cast<std::size_t>(i)],
                                                                  path[static_cast<std::size_t>(j)]);
                if (!(direct < along * (1.0 - 1e-12)) ||
                    !motionValid(path[static_cast<std::size_t>(i)], path[static_cast<std::size_t>(j)], s[0], s[1]))
                {
                    continue;
                }
                path.erase(path.begin() + i + 1, path.begin() + j);
                lengths.erase(lengths.begin() + i + 1, lengths.begin() + j);
                lengths[static_cast<std::size_t>(i)] = direct;
                ++report.shortcuts;
            }
        }

        MetricPathRefinerReport MetricPathRefiner::refine(robots::JointPath &path)
        {
            const auto start = Clock::now();
            const std::string problem = checkPath(path);
            if (!problem.empty())
            {
                throw util::Exception("refine: input path", problem);
            }
            MetricPathRefinerReport report;
            auto data = robot_->createData();
            robots::JointPath q = robots::unwrapContinuousJoints(*robot_, path);
            report.initialMetricLength = robots::pathMetricLength(*robot_, *data, q);
            report.initialEuclideanLength = robots::pathEuclideanLength(q);

            const double budget = std::max(0.0, options_.timeLimit);
            shortcut(q, *data, budget * std::min(1.0, std::max(0.0, options_.shortcutTimeFraction)), report);
            report.shortcutMetricLength = robots::pathMetricLength(*robot_, *data, q);

            const double left = budget - secondsSince(start);
            if (options_.relax && left > 0.0)
            {
                ScratchStates s(si_);
                robots::DiscreteGeodesicConstraints constraints;
                constraints.stateValid = [&](const Eigen::VectorXd &x) { return stateValid(x, s[0]); };
                constraints.motionValid = [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b)
                { return motionValid(a, b, s[1], s[2]); };
                robots::DiscreteGeodesicOptions geodesic = options_.geodesic;
                geodesic.timeLimit = left;
                geodesic.respectBounds = true;
                const robots::DiscreteGeodesicResult r =
                    robots::minimizeDiscreteGeodesic(*robot_, q, geodesic, constraints);
                report.iterations = r.iterations;
                report.converged = r.converged;
                // The optimiser keeps every iterate valid; the check here is the guarantee, not the mechanism.
                bool ok = r.metricLength <= report.shortcutMetricLength;
                for (std::size_t k = 0; ok && k < r.path.size(); ++k)
                {
                    ok = stateValid(r.path[k], s[0]) && (k == 0 || motionValid(r.path[k - 1], r.path[k], s[1], s[2]));
                }
                if (ok)
                {
                    q = r.path;
                }
            }
            report.metricLength = robots::pathMetricLength(*robot_, *data, q);
            report.euclideanLength = robots::pathEuclideanLength(q);
            if (!(report.metricLength <= report.initialMetricLength))
            {
                q = robots::unwrapContinuousJoints(*robot_, path);
                report.metricLength = report.initialMetricLength;
                report.euclideanLength = report.initialEuclideanLength;
            }
            wrap(q);
            path = std::move(q);
            report.valid = checkPath(path).empty();
            report.points = path.size();
            report.time = secondsSince(start);
            return report;
        }

        MetricPathRefinerReport MetricPathRefiner::refine(ompl::geometric::PathGeometric &path)
        {
            robots::JointPath q = base::jointPath(path, si_->getStateDimension());
            MetricPathRefinerReport report = refine(q);
            path = base::geometricPath(si_, q, si_->getStateDimension());
            return report;
        }
    }  // namespace planners
}  // namespace ompl_kef
