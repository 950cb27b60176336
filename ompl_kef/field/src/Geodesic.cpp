/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/Geodesic.h>
#include <ompl_kef/field/GridField.h>
#include <ompl_kef/robots/JointAngles.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <utility>

namespace ompl_kef
{
    namespace field
    {
        namespace
        {
            std::vector<Eigen::VectorXd> seedPoints(const GridField &field)
            {
                std::vector<Eigen::VectorXd> points;
                for (const GridField::Seed &s : field.seeds())
                {
                    Eigen::VectorXd q(field.dimension());
                    for (unsigned int k = 0; k < field.dimension(); ++k)
                    {
                        q[k] = s.q[k];
                    }
                    points.push_back(q);
                }
                return points;
            }

            /** \brief The flow field -M(q)^-1 grad U(q). */
            class Flow
            {
            public:
                Flow(const KineticEnergyField &field, const robots::RobotModel &model)
                    : field_(field), model_(model), data_(model.createData()), gradient_(field.dimension())
                {
                }

                bool operator()(const Eigen::VectorXd &q, Eigen::VectorXd &dq)
                {
                    if (!field_.gradient(q, gradient_))
                    {
                        return false;
                    }
                    const Eigen::MatrixXd &M = robots::computeMassMatrix(model_, *data_, q);
                    dq = -M.ldlt().solve(gradient_);
                    return dq.allFinite();
                }

                robots::RobotData &data() { return *data_; }

            private:
                const KineticEnergyField &field_;
                const robots::RobotModel &model_;
                std::unique_ptr<robots::RobotData> data_;
                Eigen::VectorXd gradient_;
            };

            /** \brief Which seed a point of the flow has reached. The flow is not wrapped: across a continuous
                joint's seam it runs on past the box, and a seed is reached at its copy a multiple of 2 pi away,
                which ends the path (so that the path stays continuous). */
            class SeedTarget
            {
            public:
                SeedTarget(const robots::RobotModel &model, robots::RobotData &data,
                           const std::vector<Eigen::VectorXd> &seeds, double stopRadius)
                    : model_(model), seeds_(seeds), stopRadius_(stopRadius), reachedCopy_(model.dimension())
                {
                    for (const Eigen::VectorXd &s : seeds_)
                    {
                        seedMetric_.push_back(robots::computeMassMatrix(model_, data, s));
                    }
                }

                /** \brief The first seed within stopRadius of \p q in the seed's metric (reachedCopy() is then
                    that seed's copy nearest \p q), or -1. */
                int near(const Eigen::VectorXd &q)
                {
                    const auto n = static_cast<Eigen::Index>(model_.dimension());
                    for (std::size_t s = 0; s < seeds_.size(); ++s)
                    {
                        Eigen::VectorXd d = q - seeds_[s];
                        Eigen::VectorXd copy = seeds_[s];  // exactly the seed unless a seam lies between
                        for (Eigen::Index k = 0; k < n; ++k)
                        {
                            if (model_.isContinuous(static_cast<unsigned int>(k)))
                            {
                                // The whole turns between q and the seed (none: the seed itself, exactly).
                                const double wrapped = robots::wrapToPi(d[k]);
                                const double turns = std::round((d[k] - wrapped) / robots::TWO_PI);
                                if (turns != 0.0)
                                {
                                    copy[k] += robots::TWO_PI * turns;
                                    d[k] = wrapped;
                                }
                            }
                        }
                        if (std::sqrt(d.dot(seedMetric_[s] * d)) <= stopRadius_)
                        {
                            reachedCopy_ = copy;
                            return static_cast<int>(s);
                        }
                    }
                    return -1;
                }

                const Eigen::VectorXd &reachedCopy() const { return reachedCopy_; }

            private:
                const robots::RobotModel &model_;
                const std::vector<Eigen::VectorXd> &seeds_;
                const double stopRadius_;
                std::vector<Eigen::MatrixXd> seedMetric_;
                Eigen::VectorXd reachedCopy_;
            };

            // Dormand-Prince 5(4) tableau.
            constexpr double a21 = 1.0 / 5;
            constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
            constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
            constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
            constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                             a65 = -5103.0 / 18656;
            constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
            constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                             e6 = 22.0 / 525, e7 = -1.0 / 40;

            /** \brief The stages of one Dormand-Prince 5(4) step. */
            struct DormandPrinceStages
            {
                Eigen::VectorXd k1, k2, k3, k4, k5, k6, k7, y, q5, err;

                explicit DormandPrinceStages(Eigen::Index n)
                    : k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), y(n), q5(n), err(n)
                {
                }

                /** \brief A trial step of size \p h from \p q with k1 = flow(q): q5, k7 = flow(q5) and the
                    error ratio max_i |err_i| / (absoluteTolerance + relativeTolerance |q_i|); infinite when the
                    flow failed at a stage. */
                double trial(Flow &flow, const Eigen::VectorXd &q, double h, const GeodesicOptions &options)
                {
                    const Eigen::Index n = q.size();
                    bool ok = true;
                    y = q + h * a21 * k1;
                    ok = ok && flow(y, k2);
                    y = q + h * (a31 * k1 + a32 * k2);
                    ok = ok && flow(y, k3);
                    y = q + h * (a41 * k1 + a42 * k2 + a43 * k3);
                    ok = ok && flow(y, k4);
                    y = q + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
                    ok = ok && flow(y, k5);
                    y = q + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
                    ok = ok && flow(y, k6);
                    double ratio = std::numeric_limits<double>::infinity();
                    if (ok)
                    {
                        q5 = q + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
                        ok = flow(q5, k7);
                        if (ok)
                        {
                            err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
                            ratio = 0.0;
                            for (Eigen::Index i = 0; i < n; ++i)
                            {
                                ratio =
                                    std::max(ratio, std::abs(err[i]) / (options.absoluteTolerance +
                                                                        options.relativeTolerance * std::abs(q[i])));
                            }
                        }
                    }
                    return ratio;
                }
            };

            /** \throws ompl_kef::util::Exception unless \p goal has \p n entries, the options are valid and there is a
             * seed. */
            void checkBacktrack(const Eigen::Ref<const Eigen::VectorXd> &goal, Eigen::Index n,
                                const GeodesicOptions &options, bool haveSeeds)
            {
                if (goal.size() != n)
                {
                    throw util::Exception("geodesic", "goal has " + std::to_string(goal.size()) +
                                                          " entries; expected " + std::to_string(n));
                }
                if (!(options.stopRadius > 0.0) || !(options.relativeTolerance > 0.0) ||
                    !(options.absoluteTolerance > 0.0) || options.maxStep < 0.0 || !haveSeeds)
                {
                    throw util::Exception("geodesic", "expected stopRadius, tolerances > 0, maxStep >= 0 and a seed");
                }
            }

            /** \brief U(goal). \throws ompl_kef::util::Exception when it is infinite. */
            double finiteGoalValue(const KineticEnergyField &field, const Eigen::Ref<const Eigen::VectorXd> &goal)
            {
                const double value = field.value(goal);
                if (!std::isfinite(value))
                {
                    std::ostringstream msg;
                    msg << "U(" << goal.transpose() << ") is infinite (outside the field's box, in an obstacle or "
                        << "unreachable); expected a reachable goal";
                    throw util::Exception("geodesic", msg.str());
                }
                return value;
            }
            /** \throws ompl_kef::util::Exception unless \p field, \p model and every seed have one dimension. */
            void checkGeodesicSetUp(const KineticEnergyField &field, const robots::RobotModel &model,
                                    const std::vector<Eigen::VectorXd> &seeds)
            {
                if (field.dimension() != model.dimension())
                {
                    throw util::Exception("geodesic", "field and robot dimensions differ");
                }
                for (const Eigen::VectorXd &s : seeds)
                {
                    if (s.size() != static_cast<Eigen::Index>(field.dimension()))
                    {
                        throw util::Exception("geodesic", "a seed has the wrong dimension");
                    }
                }
            }

            /** \brief Backtracking from \p goal to the nearest of \p seeds (set-up checked by the caller). */
            GeodesicPath integrateBacktrack(const KineticEnergyField &field, const robots::RobotModel &model,
                                            const std::vector<Eigen::VectorXd> &seeds,
                                            const Eigen::Ref<const Eigen::VectorXd> &goal,
                                            const GeodesicOptions &options);
        }  // namespace

        Geodesic::Geodesic(const KineticEnergyField &field, const robots::RobotModel &model,
                           std::vector<Eigen::VectorXd> seeds)
            : field_(field), model_(model), seeds_(std::move(seeds))
        {
            checkGeodesicSetUp(field, model, seeds_);
        }

        Geodesic::Geodesic(const GridField &field, const robots::RobotModel &model)
            : Geodesic(static_cast<const KineticEnergyField &>(field), model, seedPoints(field))
        {
        }

        double Geodesic::gridStopRadius(const GridField &field)
        {
            double r = 0.0;
            const unsigned int d = field.dimension();
            for (unsigned int k = 0; k < d; ++k)
            {
                r = std::max(r, field.grid().spacing(k) * std::sqrt(field.seeds().front().metric[k * d + k]));
            }
            return 3.0 * r;
        }

        namespace
        {
            GeodesicPath integrateBacktrack(const KineticEnergyField &field, const robots::RobotModel &model,
                                            const std::vector<Eigen::VectorXd> &seeds,
                                            const Eigen::Ref<const Eigen::VectorXd> &goal,
                                            const GeodesicOptions &options)
            {
                const auto n = static_cast<Eigen::Index>(field.dimension());
                checkBacktrack(goal, n, options, !seeds.empty());
                GeodesicPath result;
                result.startValue = finiteGoalValue(field, goal);
                Flow flow(field, model);
                SeedTarget target(model, flow.data(), seeds, options.stopRadius);

                const double hmax = options.maxStep > 0.0 ? options.maxStep : result.startValue / 400.0;
                const double hmin = 1e-12 * std::max(1.0, result.startValue);
                double h = std::min(hmax, 0.01 * std::max(result.startValue, 1e-3));
                Eigen::VectorXd q = goal;
                DormandPrinceStages stages(n);
                result.path.push_back(q);
                int reached = target.near(q);
                bool haveK1 = false;
                double travelled = 0.0;
                while (reached < 0 && result.acceptedSteps + result.rejectedSteps < options.maxSteps &&
                       travelled < 3.0 * result.startValue + 10.0 * hmax)
                {
                    if (!haveK1)
                    {
                        if (!flow(q, stages.k1))
                        {
                            break;
                        }
                        haveK1 = true;
                    }
                    const double ratio = stages.trial(flow, q, h, options);
                    if (ratio <= 1.0)
                    {
                        ++result.acceptedSteps;
                        travelled += h;
                        q = stages.q5;
                        stages.k1 = stages.k7;  // first same as last
                        result.path.push_back(q);
                        reached = target.near(q);
                        const double grow = ratio > 0.0 ? 0.9 * std::pow(ratio, -0.2) : 5.0;
                        h = std::min(hmax, h * std::min(5.0, std::max(0.2, grow)));
                    }
                    else
                    {
                        ++result.rejectedSteps;
                        const double shrink = std::isfinite(ratio) ? 0.9 * std::pow(ratio, -0.25) : 0.25;
                        h *= std::max(0.1, std::min(0.5, shrink));
                        if (h < hmin)
                        {
                            break;
                        }
                    }
                }
                if (reached >= 0)
                {
                    result.reached = true;
                    if ((result.path.back() - target.reachedCopy()).norm() > 0.0)
                    {
                        result.path.push_back(target.reachedCopy());
                    }
                }
                return result;
            }

            /** \brief Calls \p visit(pathMember, resultMember) on each pair of members that stand for the same
                thing in a GeodesicPath and a GeodesicResult (reached is reachedSeed, startValue is goalValue): the
                one correspondence behind the conversions both ways. */
            template <typename Visit>
            void forEachCorrespondingMember(GeodesicPath &path, GeodesicResult &result, Visit visit)
            {
                visit(path.path, result.path);
                visit(path.reached, result.reachedSeed);
                visit(path.acceptedSteps, result.acceptedSteps);
                visit(path.rejectedSteps, result.rejectedSteps);
                visit(path.startValue, result.goalValue);
            }
        }  // namespace

        GeodesicPath backtrackGeodesic(const KineticEnergyField &field, const robots::RobotModel &model,
                                       const std::vector<Eigen::VectorXd> &seeds,
                                       const Eigen::Ref<const Eigen::VectorXd> &goal, const GeodesicOptions &options)
        {
            checkGeodesicSetUp(field, model, seeds);
            return integrateBacktrack(field, model, seeds, goal, options);
        }

        GeodesicPath backtrackGeodesic(const GridField &field, const robots::RobotModel &model,
                                       const Eigen::Ref<const Eigen::VectorXd> &goal, GeodesicOptions options)
        {
            const std::vector<Eigen::VectorXd> seeds = seedPoints(field);
            checkGeodesicSetUp(field, model, seeds);
            if (!(options.stopRadius > 0.0) && !seeds.empty())
            {
                options.stopRadius = Geodesic::gridStopRadius(field);
            }
            return integrateBacktrack(field, model, seeds, goal, options);
        }

        GeodesicPath toGeodesicPath(GeodesicResult result)
        {
            GeodesicPath p;
            forEachCorrespondingMember(p, result, [](auto &to, auto &from) { to = std::move(from); });
            return p;
        }

        GeodesicResult Geodesic::backtrack(const Eigen::Ref<const Eigen::VectorXd> &goal,
                                           const GeodesicOptions &options) const
        {
            GeodesicPath p = integrateBacktrack(field_, model_, seeds_, goal, options);
            GeodesicResult result;
            forEachCorrespondingMember(p, result, [](auto &from, auto &to) { to = std::move(from); });
            return result;
        }
    }  // namespace field
}  // namespace ompl_kef
