/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/planners/EnergyAwareGoal.h>
#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/robots/LinkJacobian.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/SegmentLengthGradient.h>
#include <ompl_kef/robots/TaskSpaceMetric.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <string>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            constexpr double INFINITE_VALUE = std::numeric_limits<double>::infinity();
            /** Sufficient decrease of a flow step: f must drop by ARMIJO times the step length times |d|. */
            constexpr double ARMIJO = 1e-4;
            /** A joint within this of a bound counts as at the bound (rad or m). */
            constexpr double BOUND_EPS = 1e-9;
            /** The corrections aim at this fraction of the tolerances, so that a flowed goal keeps a margin. */
            constexpr double CORRECTION_FRACTION = 0.5;
            /** Most steps, and the longest error twist of one step (m + rad), of minimumEnergySeed(). */
            constexpr int SEED_ITERATIONS = 100;
            constexpr double SEED_STEP = 0.3;
            /** Most trial steps of one line search of GeodesicEndRefiner (each relaxes a discrete geodesic). */
            constexpr int REFINE_HALVINGS = 4;
            /** Singular values of the task matrix below this fraction of the largest are taken as zero. */
            constexpr double RANK_TOLERANCE = 1e-9;

            /** The objective f(q): U(q, start) of a pairwise field, or the metric length of the straight segment
                start -> q, with its gradient in q. */
            class GoalObjective
            {
            public:
                GoalObjective(const robots::RobotModel &robot, robots::RobotData &data, const Eigen::VectorXd &start,
                              const field::PairwiseEnergyField *field)
                    : robot_(robot), data_(data), start_(start), field_(field)
                {
                    quadrature_.relativeTolerance = 1e-8;
                }

                double value(const Eigen::VectorXd &q) const
                {
                    if (field_ != nullptr)
                    {
                        return field_->value(q, start_);
                    }
                    return robots::segmentMetricLength(robot_, data_, start_, q, quadrature_);
                }

                /** grad f(q) into \p g; false where f is not finite. */
                bool gradient(const Eigen::VectorXd &q, Eigen::VectorXd &g) const
                {
                    g.resize(q.size());
                    if (field_ != nullptr)
                    {
                        return field_->gradient(q, start_, g) && g.allFinite();
                    }
                    robots::segmentMetricLengthGradient(robot_, data_, start_, q, g);
                    return g.allFinite();
                }

            private:
                const robots::RobotModel &robot_;
                robots::RobotData &data_;
                const Eigen::VectorXd &start_;
                const field::PairwiseEnergyField *field_;
                robots::QuadratureOptions quadrature_;
            };

            /** The problem every candidate shares: robot, link, target, tolerances, validity. */
            struct PoseProblem
            {
                const robots::RobotModel &robot;
                robots::RobotData &data;
                int link;
                const robots::LinkPose &target;
                robots::FreeAxis freeAxis;
                const std::function<bool(const Eigen::VectorXd &)> &validity;
                const EnergyAwareGoalOptions &options;

                robots::PoseError error(const Eigen::VectorXd &q) const
                {
                    return robots::computePoseError(robots::computeLinkPose(robot, data, link, q), target, freeAxis);
                }

                /** The 6-D error twist (target position - position, rotation vector turning the link's frame onto
                    the target's; with a free axis a, the rotation turning R a onto R* a). */
                Eigen::VectorXd errorTwist(const Eigen::VectorXd &q) const
                {
                    const robots::LinkPose pose = robots::computeLinkPose(robot, data, link, q);
                    Eigen::VectorXd e(6);
                    e.head<3>() = target.position - pose.position;
                    const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
                    const Eigen::Matrix3d Rt = target.orientation.toRotationMatrix();
                    if (freeAxis == robots::FreeAxis::NONE)
                    {
                        const Eigen::AngleAxisd turn(Rt * R.transpose());
                        e.tail<3>() = turn.angle() * turn.axis();
                        return e;
                    }
                    const Eigen::Vector3d u = R * robots::freeAxisVector(freeAxis);
                    const Eigen::Vector3d v = Rt * robots::freeAxisVector(freeAxis);
                    const Eigen::Vector3d c = u.cross(v);
                    const double sine = c.norm();
                    e.tail<3>() = sine > 1e-12 ? Eigen::Vector3d(c * (std::atan2(sine, u.dot(v)) / sine))
                                               : Eigen::Vector3d::Zero();
                    return e;
                }

                bool onPose(const Eigen::VectorXd &q, double fraction) const
                {
                    const robots::PoseError e = error(q);
                    return e.position <= fraction * options.positionTolerance &&
                           e.orientation <= fraction * options.orientationTolerance;
                }

                bool allowed(const Eigen::VectorXd &q) const
                {
                    return robot.isWithinBounds(q) && (!validity || validity(q));
                }

                /** Levenberg-Marquardt from \p q back onto the pose (no restarts); false when it does not get
                    within CORRECTION_FRACTION of the tolerances. */
                bool correct(Eigen::VectorXd &q) const
                {
                    if (onPose(q, CORRECTION_FRACTION))
                    {
                        return true;
                    }
                    robots::IkOptions ik;
                    ik.positionTolerance = CORRECTION_FRACTION * options.positionTolerance;
                    ik.orientationTolerance = CORRECTION_FRACTION * options.orientationTolerance;
                    ik.freeAxis = freeAxis;
                    ik.maxIterations = options.correctionIterations;
                    ik.maxRestarts = 0;
                    std::mt19937_64 rng(0);  // never drawn from: no restarts
                    const robots::IkResult r = robots::solveInverseKinematics(robot, data, link, target, q, ik, rng);
                    q = r.q;
                    return r.solved;
                }
            };

            /** The projected gradient flow of the objective on the configurations that satisfy the pose. */
            class NullSpaceFlow
            {
            public:
                NullSpaceFlow(const PoseProblem &problem, const GoalObjective &objective)
                    : problem_(problem), objective_(objective)
                {
                }

                /** Flows \p q (on the pose, allowed, objective \p f) downhill; returns the accepted steps. */
                unsigned int run(Eigen::VectorXd &q, double &f) const
                {
                    const EnergyAwareGoalOptions &o = problem_.options;
                    double s = o.initialStep;
                    unsigned int steps = 0;
                    Eigen::VectorXd g, d;
                    while (steps < o.maxFlowSteps && s >= o.minStep && objective_.gradient(q, g))
                    {
                        descent(q, g, d);
                        const double dn = d.norm();
                        if (!(dn > 1e-12 * (1.0 + g.norm())))
                        {
                            break;
                        }
                        Eigen::VectorXd trial;
                        double ft = INFINITE_VALUE;
                        if (!lineSearch(q, f, d / dn, dn, s, trial, ft))
                        {
                            break;
                        }
                        const double decrease = (f - ft) / std::max(std::abs(f), 1e-300);
                        q = trial;
                        f = ft;
                        ++steps;
                        s = std::min(2.0 * s, o.maxStep);
                        if (decrease < o.relativeDecrease)
                        {
                            break;
                        }
                    }
                    return steps;
                }

            private:
                /** Halves the step \p s from \p q along the unit direction \p u until a corrected, allowed trial
                    lowers f by ARMIJO s |d|; false when s drops below minStep first. */
                bool lineSearch(const Eigen::VectorXd &q, double f, const Eigen::VectorXd &u, double dn, double &s,
                                Eigen::VectorXd &trial, double &ft) const
                {
                    const robots::RobotModel &robot = problem_.robot;
                    for (; s >= problem_.options.minStep; s *= 0.5)
                    {
                        trial = (q + s * u).cwiseMax(robot.lowerBounds()).cwiseMin(robot.upperBounds());
                        if (!problem_.correct(trial) || !problem_.allowed(trial))
                        {
                            continue;
                        }
                        ft = objective_.value(trial);
                        if (ft <= f - ARMIJO * s * dn)
                        {
                            return true;
                        }
                    }
                    return false;
                }

            public:
                /** d = -(I - A^+ A) g, A the task rows and the rows of the joints held at a bound that -g would
                    leave (added until the direction leaves no bound). */
                void descent(const Eigen::VectorXd &q, const Eigen::VectorXd &g, Eigen::VectorXd &d) const
                {
                    const Eigen::MatrixXd task = taskMatrix(q);
                    const robots::RobotModel &robot = problem_.robot;
                    const auto n = static_cast<Eigen::Index>(robot.dimension());
                    std::vector<Eigen::Index> held;
                    for (;;)
                    {
                        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(task.rows() + Eigen::Index(held.size()), n);
                        A.topRows(task.rows()) = task;
                        for (std::size_t h = 0; h < held.size(); ++h)
                        {
                            A(task.rows() + Eigen::Index(h), held[h]) = 1.0;
                        }
                        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
                        const Eigen::VectorXd &sv = svd.singularValues();
                        Eigen::Index rank = 0;
                        while (rank < sv.size() && sv[rank] > RANK_TOLERANCE * sv[0])
                        {
                            ++rank;
                        }
                        const Eigen::MatrixXd N = svd.matrixV().rightCols(n - rank);
                        d = -(N * (N.transpose() * g));
                        const std::size_t before = held.size();
                        for (Eigen::Index k = 0; k < n; ++k)
                        {
                            const bool atLower = q[k] <= robot.lowerBounds()[k] + BOUND_EPS && d[k] < 0.0;
                            const bool atUpper = q[k] >= robot.upperBounds()[k] - BOUND_EPS && d[k] > 0.0;
                            if (!robot.isContinuous(static_cast<unsigned int>(k)) && (atLower || atUpper) &&
                                std::find(held.begin(), held.end(), k) == held.end())
                            {
                                held.push_back(k);
                            }
                        }
                        if (held.size() == before)
                        {
                            return;
                        }
                    }
                }

                /** The 6 x n task Jacobian: position rows, angular rows perpendicular to R a with a free axis a. */
                Eigen::MatrixXd taskMatrix(const Eigen::VectorXd &q) const
                {
                    robots::LinkJacobian J;
                    robots::computeGeometricJacobian(problem_.robot, problem_.data, problem_.link, q, J);
                    if (problem_.freeAxis != robots::FreeAxis::NONE)
                    {
                        const Eigen::Matrix3d R =
                            problem_.data.linkFrames[static_cast<std::size_t>(problem_.link)].linear();
                        const Eigen::Vector3d u = R * robots::freeAxisVector(problem_.freeAxis);
                        J.bottomRows<3>() = (Eigen::Matrix3d::Identity() - u * u.transpose()) * J.bottomRows<3>();
                    }
                    return J;
                }

            private:
                const PoseProblem &problem_;
                const GoalObjective &objective_;
            };

            /** Moves a goal along the pose's self-motion downhill in the discrete geodesic's length from the start:
                the end point's energy gradient dE/dq_N (the envelope of the minimised interior) projected as in
                NullSpaceFlow, corrected onto the pose, the path shifted with it and relaxed again. */
            class GeodesicEndRefiner
            {
            public:
                GeodesicEndRefiner(const PoseProblem &problem, const NullSpaceFlow &flow)
                    : problem_(problem), flow_(flow)
                {
                    warm_ = problem.options.geodesic;
                    warm_.segments = 0;
                    warm_.subdivisions = 0;
                }

                /** The goal after at most geodesicRefinementSteps accepted steps from \p path (a discrete geodesic
                    from the start to the goal). */
                Eigen::VectorXd run(robots::JointPath path, double length) const
                {
                    const EnergyAwareGoalOptions &o = problem_.options;
                    const robots::RobotModel &robot = problem_.robot;
                    Eigen::MatrixXd G;
                    Eigen::VectorXd d;
                    double s = o.initialStep;
                    for (unsigned int step = 0; step < o.geodesicRefinementSteps && s >= o.minStep; ++step)
                    {
                        robots::discretePathEnergy(robot, problem_.data, path, &G);
                        const Eigen::VectorXd &goal = path.back();
                        flow_.descent(goal, G.col(G.cols() - 1), d);
                        const double dn = d.norm();
                        if (!(dn > 0.0) || !std::isfinite(dn))
                        {
                            break;
                        }
                        if (!lineSearch(path, length, d / dn, s))
                        {
                            break;
                        }
                        s = std::min(2.0 * s, o.maxStep);
                    }
                    return path.back();
                }

            private:
                /** Halves \p s until the shifted, relaxed path to a corrected, allowed goal is shorter; at most
                    REFINE_HALVINGS trials. */
                bool lineSearch(robots::JointPath &path, double &length, const Eigen::VectorXd &u, double &s) const
                {
                    const robots::RobotModel &robot = problem_.robot;
                    for (int trial = 0; trial < REFINE_HALVINGS && s >= problem_.options.minStep; ++trial, s *= 0.5)
                    {
                        Eigen::VectorXd goal =
                            (path.back() + s * u).cwiseMax(robot.lowerBounds()).cwiseMin(robot.upperBounds());
                        if (!problem_.correct(goal) || !problem_.allowed(goal))
                        {
                            continue;
                        }
                        robots::JointPath shifted = path;
                        const Eigen::VectorXd shift = goal - path.back();
                        const double last = double(path.size() - 1);
                        for (std::size_t i = 1; i < path.size(); ++i)
                        {
                            shifted[i] = (path[i] + (double(i) / last) * shift)
                                             .cwiseMax(robot.lowerBounds())
                                             .cwiseMin(robot.upperBounds());
                        }
                        shifted.back() = goal;
                        const robots::DiscreteGeodesicResult r =
                            robots::minimizeDiscreteGeodesic(robot, shifted, warm_);
                        if (r.metricLength < length * (1.0 - 1e-9))
                        {
                            path = r.path;
                            length = r.metricLength;
                            return true;
                        }
                    }
                    return false;
                }

                const PoseProblem &problem_;
                const NullSpaceFlow &flow_;
                robots::DiscreteGeodesicOptions warm_;
            };

            const char *const GOAL_WHAT = "energy-aware goal";

            void checkGoalVector(const robots::RobotModel &robot, const Eigen::VectorXd &q, const std::string &name)
            {
                if (q.size() != static_cast<Eigen::Index>(robot.dimension()) || !q.allFinite())
                {
                    throw util::Exception(GOAL_WHAT, name + " has " + std::to_string(q.size()) + " entries; expected " +
                                                         std::to_string(robot.dimension()) +
                                                         " finite joint values of '" + robot.name() + "'");
                }
            }

            void checkGoalOptions(const EnergyAwareGoalOptions &o)
            {
                const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
                if (o.candidates < 1 || o.geodesicChecks < 1 || o.correctionIterations < 1)
                {
                    throw util::Exception(GOAL_WHAT,
                                          "options candidates, geodesicChecks and correctionIterations must "
                                          "be at least 1");
                }
                if (!positive(o.positionTolerance) || !positive(o.orientationTolerance))
                {
                    throw util::Exception(GOAL_WHAT, "tolerances (position " + std::to_string(o.positionTolerance) +
                                                         " m, orientation " + std::to_string(o.orientationTolerance) +
                                                         " rad) must be positive and finite");
                }
                if (!positive(o.minStep) || !(o.initialStep >= o.minStep) || !(o.maxStep >= o.initialStep) ||
                    !std::isfinite(o.maxStep) || !(o.relativeDecrease >= 0.0))
                {
                    throw util::Exception(GOAL_WHAT,
                                          "flow steps must satisfy 0 < minStep <= initialStep <= maxStep "
                                          "(finite) and relativeDecrease >= 0");
                }
            }

            void checkGoalInput(const robots::RobotModel &robot, int link, const robots::LinkPose &target,
                                const Eigen::VectorXd &start, const std::vector<Eigen::VectorXd> &candidates,
                                const field::PairwiseEnergyField *field, const EnergyAwareGoalOptions &options)
            {
                if (candidates.empty())
                {
                    throw util::Exception(GOAL_WHAT, "no candidates; expected at least one IK solution of the target");
                }
                checkGoalVector(robot, start, "the start");
                if (!robot.isWithinBounds(start))
                {
                    throw util::Exception(GOAL_WHAT, "the start is outside the joint bounds of '" + robot.name() + "'");
                }
                for (std::size_t i = 0; i < candidates.size(); ++i)
                {
                    checkGoalVector(robot, candidates[i], "candidate " + std::to_string(i));
                }
                const std::size_t links = robot.linkNames().size();
                if (link < 0 || static_cast<std::size_t>(link) >= links)
                {
                    throw util::Exception(GOAL_WHAT,
                                          "link index " + std::to_string(link) + " out of range; expected 0 to " +
                                              std::to_string(long(links) - 1) + " (robot '" + robot.name() + "')");
                }
                robots::makeLinkPose(target.position, target.orientation, "energy-aware goal target");
                if (field != nullptr && field->dimension() != robot.dimension())
                {
                    throw util::Exception(GOAL_WHAT, "a field of " + std::to_string(field->dimension()) +
                                                         " joints for robot '" + robot.name() + "' of " +
                                                         std::to_string(robot.dimension()));
                }
                checkGoalOptions(options);
            }

            /** The candidates flowed: their configurations and objectives (+infinity where unusable). */
            struct FlowedCandidates
            {
                std::vector<Eigen::VectorXd> initial, flowed;
                std::vector<double> initialValue, flowedValue;
                unsigned int steps{0};
            };

            /** The configuration reached from \p start by steps of least kinetic energy towards the pose
                (q += a J# e, J# the M-weighted pseudo-inverse of robots::minimumEnergyJointVelocity(), e the error
                twist, a keeping |a e| <= SEED_STEP), inside the bounds; empty where a singularity stops it first. The
                candidates' usual correction puts it onto the pose. */
            std::vector<Eigen::VectorXd> minimumEnergySeed(const PoseProblem &problem, const Eigen::VectorXd &start)
            {
                const robots::RobotModel &robot = problem.robot;
                Eigen::VectorXd q = start;
                try
                {
                    for (int it = 0; it < SEED_ITERATIONS && !problem.onPose(q, CORRECTION_FRACTION); ++it)
                    {
                        const Eigen::VectorXd e = problem.errorTwist(q);
                        const double a = std::min(1.0, SEED_STEP / e.norm());
                        q += a * robots::minimumEnergyJointVelocity(robot, problem.data, problem.link, q, e,
                                                                    robots::TaskSpace::POSE);
                        q = q.cwiseMax(robot.lowerBounds()).cwiseMin(robot.upperBounds());
                    }
                }
                catch (const util::Exception &)
                {
                    return {};  // a singular Jacobian on the way
                }
                return {q};
            }

            FlowedCandidates flowCandidates(const PoseProblem &problem, const GoalObjective &objective,
                                            const std::vector<Eigen::VectorXd> &candidates)
            {
                const NullSpaceFlow flow(problem, objective);
                FlowedCandidates c;
                for (const Eigen::VectorXd &candidate : candidates)
                {
                    Eigen::VectorXd q = candidate;
                    const bool usable = problem.robot.isWithinBounds(q) &&
                                        (problem.onPose(q, 1.0) || problem.correct(q)) && problem.allowed(q);
                    double f = usable ? objective.value(q) : INFINITE_VALUE;
                    c.initial.push_back(q);
                    c.initialValue.push_back(std::isfinite(f) ? f : INFINITE_VALUE);
                    if (std::isfinite(f))
                    {
                        c.steps += flow.run(q, f);
                    }
                    c.flowed.push_back(q);
                    c.flowedValue.push_back(std::isfinite(f) ? f : INFINITE_VALUE);
                }
                return c;
            }

            double goalGeodesicLength(const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                      const Eigen::VectorXd &goal, const EnergyAwareGoalOptions &options)
            {
                return robots::minimizeDiscreteGeodesic(robot, {start, goal}, options.geodesic).metricLength;
            }

            /** Picks the goal among the flowed candidates (and the best unflowed one) by the discrete geodesic. */
            EnergyAwareGoal selectByGeodesic(const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                             const FlowedCandidates &c, std::size_t given,
                                             const EnergyAwareGoalOptions &options)
            {
                std::vector<std::size_t> order(c.flowed.size());
                std::iota(order.begin(), order.end(), std::size_t(0));
                std::stable_sort(order.begin(), order.end(),
                                 [&c](std::size_t a, std::size_t b) { return c.flowedValue[a] < c.flowedValue[b]; });
                EnergyAwareGoal r;
                r.candidateGeodesicLengths.assign(c.flowed.size(), INFINITE_VALUE);
                r.geodesicLength = INFINITE_VALUE;
                for (std::size_t k = 0; k < std::min(options.geodesicChecks, order.size()); ++k)
                {
                    const std::size_t i = order[k];
                    if (!std::isfinite(c.flowedValue[i]))
                    {
                        break;
                    }
                    r.candidateGeodesicLengths[i] = goalGeodesicLength(robot, start, c.flowed[i], options);
                    if (r.candidateGeodesicLengths[i] < r.geodesicLength)
                    {
                        r.geodesicLength = r.candidateGeodesicLengths[i];
                        r.candidateIndex = i;
                    }
                }
                r.goal = c.flowed[r.candidateIndex];
                r.fieldValue = c.flowedValue[r.candidateIndex];
                const auto best = static_cast<std::size_t>(
                    std::min_element(c.initialValue.begin(), c.initialValue.begin() + long(given)) -
                    c.initialValue.begin());
                if (options.checkBestUnflowed && c.initial[best] != c.flowed[best])
                {
                    const double length = goalGeodesicLength(robot, start, c.initial[best], options);
                    if (length < r.geodesicLength)
                    {
                        r.geodesicLength = length;
                        r.candidateIndex = best;
                        r.goal = c.initial[best];
                        r.fieldValue = c.initialValue[best];
                        r.flowed = false;
                    }
                }
                return r;
            }

            /** The chosen goal moved by GeodesicEndRefiner, kept when the discrete geodesic to it from the straight
                line (as to every candidate) is shorter. */
            void refineByGeodesic(const PoseProblem &problem, const GoalObjective &objective,
                                  const Eigen::VectorXd &start, EnergyAwareGoal &r)
            {
                const EnergyAwareGoalOptions &o = problem.options;
                if (o.geodesicRefinementSteps == 0)
                {
                    return;
                }
                const NullSpaceFlow flow(problem, objective);
                const robots::DiscreteGeodesicResult path =
                    robots::minimizeDiscreteGeodesic(problem.robot, {start, r.goal}, o.geodesic);
                const Eigen::VectorXd goal = GeodesicEndRefiner(problem, flow).run(path.path, path.metricLength);
                if (goal == r.goal)
                {
                    return;
                }
                const double length = goalGeodesicLength(problem.robot, start, goal, o);
                if (length < r.geodesicLength)
                {
                    r.goal = goal;
                    r.geodesicLength = length;
                    r.fieldValue = objective.value(goal);
                    r.geodesicRefined = true;
                }
            }
        }  // namespace

        EnergyAwareGoal chooseEnergyAwareGoal(const robots::RobotModel &robot, int link, const robots::LinkPose &target,
                                              robots::FreeAxis freeAxis, const Eigen::VectorXd &start,
                                              const std::vector<Eigen::VectorXd> &candidates,
                                              const field::PairwiseEnergyField *field,
                                              const std::function<bool(const Eigen::VectorXd &)> &validity,
                                              const EnergyAwareGoalOptions &options)
        {
            const auto begin = std::chrono::steady_clock::now();
            checkGoalInput(robot, link, target, start, candidates, field, options);
            const std::unique_ptr<robots::RobotData> data = robot.createData();
            const robots::LinkPose checkedTarget =
                robots::makeLinkPose(target.position, target.orientation, "energy-aware goal target");
            const PoseProblem problem{robot, *data, link, checkedTarget, freeAxis, validity, options};
            const GoalObjective objective(robot, *data, start, field);
            std::vector<Eigen::VectorXd> all = candidates;
            const std::vector<Eigen::VectorXd> seed =
                options.seedFromStart ? minimumEnergySeed(problem, start) : std::vector<Eigen::VectorXd>{};
            all.insert(all.end(), seed.begin(), seed.end());
            const FlowedCandidates flowed = flowCandidates(problem, objective, all);
            if (std::none_of(flowed.initialValue.begin(), flowed.initialValue.begin() + long(candidates.size()),
                             [](double v) { return std::isfinite(v); }))
            {
                throw util::Exception(GOAL_WHAT,
                                      "none of the " + std::to_string(candidates.size()) +
                                          " candidates is usable: each must be inside the joint bounds, within "
                                          "the pose tolerances (after a correction), valid, and have a finite " +
                                          (field != nullptr ? "field value" : "metric length"));
            }
            EnergyAwareGoal r = selectByGeodesic(robot, start, flowed, candidates.size(), options);
            refineByGeodesic(problem, objective, start, r);
            r.fromStartSeed = r.candidateIndex == candidates.size();
            if (!seed.empty())
            {
                if (std::isfinite(flowed.initialValue.back()))
                {
                    r.startSeed = flowed.initial.back();
                }
                r.startSeedGeodesicLength = r.candidateGeodesicLengths.back();
                r.candidateGeodesicLengths.pop_back();
            }
            const auto given = static_cast<long>(candidates.size());
            r.candidateInitialValues.assign(flowed.initialValue.begin(), flowed.initialValue.begin() + given);
            r.candidateFlowedValues.assign(flowed.flowedValue.begin(), flowed.flowedValue.begin() + given);
            r.poseError = problem.error(r.goal);
            r.flowSteps = flowed.steps;
            r.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            return r;
        }
    }  // namespace planners
}  // namespace ompl_kef
