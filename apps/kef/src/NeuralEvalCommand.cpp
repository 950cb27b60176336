/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/neural/EikonalTrainer.h>
#include <ompl_kef/field/neural/GradientFlowGeodesic.h>
#include <ompl_kef/field/neural/NeuralRandom.h>
#include <ompl_kef/geometric/FastMarchingHeuristic.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/MetricLength.h>
#include <unistd.h>  // isatty

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <string>

#include "Command.h"
#include "Json.h"
#include "NeuralModels.h"
#include "Statistics.h"

namespace kef
{
    namespace
    {
        /** The polyline \p path resampled to \p segments pieces of equal Euclidean length (ends kept). */
        ompl_kef::robots::JointPath resample(const ompl_kef::robots::JointPath &path, unsigned int segments)
        {
            const double total = ompl_kef::robots::pathEuclideanLength(path);
            if (path.size() < 2 || !(total > 0.0))
            {
                return path;
            }
            ompl_kef::robots::JointPath out{path.front()};
            std::size_t i = 0;
            double before = 0.0;  // arc length at path[i]
            for (unsigned int k = 1; k < segments; ++k)
            {
                const double s = total * k / segments;
                double piece = (path[i + 1] - path[i]).norm();
                while (i + 2 < path.size() && before + piece < s)
                {
                    before += piece;
                    ++i;
                    piece = (path[i + 1] - path[i]).norm();
                }
                const double t = piece > 0.0 ? std::min(1.0, std::max(0.0, (s - before) / piece)) : 0.0;
                out.push_back(path[i] + t * (path[i + 1] - path[i]));
            }
            out.push_back(path.back());
            return out;
        }

        /** The option \p name as a distance from the joint limits: a number >= 0 (radians). */
        double marginOption(const ParsedArgs &args, const std::string &name)
        {
            const double v = args.number(name);
            if (!(v >= 0.0))
            {
                throw UsageError("--" + name + ": expected a number >= 0 (rad), got '" + args.value(name) + "'");
            }
            return v;
        }

        /** Seeds up to 2^53 - 1: every one of them is read exactly from its decimal text. */
        constexpr std::uint64_t MAX_SEED = (std::uint64_t{1} << 53) - 1;

        double mean(const std::vector<double> &v)
        {
            double s = 0.0;
            for (double x : v)
            {
                s += x;
            }
            return v.empty() ? std::nan("") : s / v.size();
        }

        /** Progress of one phase on stderr: a line rewritten in place on a terminal, otherwise a plain line at
            each tenth (logs and pipes get whole lines). */
        class PhaseProgress
        {
        public:
            PhaseProgress(std::string label, unsigned int total, bool quiet)
                : label_(std::move(label)), total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0)
            {
            }

            void done(unsigned int count)
            {
                if (quiet_ || total_ == 0)
                {
                    return;
                }
                const unsigned int tenth = std::max(1u, total_ / 10);
                if (tty_)
                {
                    std::cerr << "\r" << label_ << " " << count << "/" << total_ << (count == total_ ? "\n" : "")
                              << std::flush;
                }
                else if (count == total_ || count / tenth > reported_ / tenth)
                {
                    std::cerr << label_ << " " << count << "/" << total_ << "\n" << std::flush;
                }
                reported_ = count;
            }

        private:
            std::string label_;
            unsigned int total_;
            bool quiet_;
            bool tty_;
            unsigned int reported_{0};
        };
    }  // namespace

    Command makeNeuralEvalCommand()
    {
        Command c;
        c.name = "neural-eval";
        c.summary =
            "Score a neural model on random pairs: eikonal residual, U against the locally optimal discrete "
            "geodesic (discrete path energy minimised from the straight line and from the gradient-flow path, "
            "scored by the metric length), and the gradient-flow geodesic against both.";
        c.options = {
            {"model", "FILE|NAME", "neural model file, or the name of a shipped model", true},
            {"pairs", "N", "random start-goal pairs for U and the geodesics", false, "300"},
            {"residual-pairs", "N", "random pairs for the eikonal residual", false, "10000"},
            {"seed", "S", "seed of the pairs", false, "12345"},
            {"margin", "RAD", "draw pairs this far inside each joint limit", false, "0"},
            {"segments", "N", "segments of the discrete reference geodesic", false, "48"},
            {"geodesic-pairs", "N",
             "also score the gradient-flow geodesic on N pairs drawn --geodesic-margin inside every limit against "
             "the straight line and the locally optimal discrete geodesic (robots::minimizeDiscreteGeodesic from "
             "the straight line and from the flow path, the shorter one)",
             false, "0"},
            {"geodesic-margin", "RAD", "margin of the --geodesic-pairs pairs inside each joint limit", false, "0.2"},
            {"fm-sources", "N",
             "robots of 2 or 3 joints: also compare U with fast marching (second order, full factorisation) on N "
             "random sources x --fm-targets random targets",
             false, "0"},
            {"fm-targets", "N", "targets per --fm-sources source", false, "100"},
            {"fm-grid", "N", "fast-marching nodes per joint of --fm-sources", false, "401"},
            {"residual-steps", "D1,D2,...",
             "also the eikonal residual on --residual-pairs pairs q2 = q1 + D u (u a random unit direction) for each "
             "distance D: where along the pair distance the field misses",
             false, ""},
            flowDirectionOption(),
            {"quiet", "", "no progress output"},
            {"json", "", "print one JSON object of the figures"},
        };
        c.run = [](const ParsedArgs &args, std::ostream &out)
        {
            // Every option is checked before the model is loaded and the first pair is scored.
            const unsigned int P = countOption(args, "pairs", 0, 1000000);
            const Eigen::Index R = static_cast<Eigen::Index>(countOption(args, "residual-pairs", 1, 100000000));
            const unsigned int segments = countOption(args, "segments", 2, 4096);
            const unsigned int G = countOption(args, "geodesic-pairs", 0, 100000);
            const unsigned int fmSources = countOption(args, "fm-sources", 0, 10000);
            const unsigned int fmTargets = countOption(args, "fm-targets", 1, 1000000);
            const unsigned int fmGrid = countOption(args, "fm-grid", 11, 4001);
            const std::uint64_t seed = integerOption(args, "seed", 0, MAX_SEED);
            const double margin = marginOption(args, "margin");
            const double geodesicMargin = marginOption(args, "geodesic-margin");
            ompl_kef::field::GradientFlowOptions flowOptions;
            flowOptions.fromBothEnds = twoWayFlow(args);
            Eigen::VectorXd residualSteps;
            if (!args.value("residual-steps").empty())
            {
                residualSteps = args.vector("residual-steps");
                if (residualSteps.size() > 100 || !(residualSteps.array() > 0.0).all() || !residualSteps.allFinite())
                {
                    throw UsageError("--residual-steps: expected up to 100 positive distances (rad)");
                }
            }

            const LoadedNeuralModel loaded = loadNeuralModelForKef(args.value("model"));
            const auto &field = *loaded.model.field;
            const auto &robot = *loaded.robot;
            const unsigned int n = robot.dimension();
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!(robot.lowerBounds()[i] + margin < robot.upperBounds()[i] - margin))
                {
                    throw UsageError("--margin: larger than half the range of joint " + std::to_string(i));
                }
                if (G > 0 && !(robot.lowerBounds()[i] + geodesicMargin < robot.upperBounds()[i] - geodesicMargin))
                {
                    throw UsageError("--geodesic-margin: larger than half the range of joint " + std::to_string(i));
                }
            }
            if (fmSources > 0 && n > 3)
            {
                throw UsageError("--fm-sources: fast marching needs 2 or 3 joints; robot '" + robot.name() + "' has " +
                                 std::to_string(n));
            }
            ompl_kef::field::SplitMix64 rng(seed);
            auto draw = [&]()
            {
                Eigen::VectorXd q(n);
                for (unsigned int i = 0; i < n; ++i)
                {
                    const double lo = robot.lowerBounds()[i] + margin, hi = robot.upperBounds()[i] - margin;
                    q[i] = lo + rng.uniform() * (hi - lo);
                }
                return q;
            };
            const auto t0 = std::chrono::steady_clock::now();
            // Eikonal residual at q1 on held-out pairs.
            Eigen::MatrixXd r1(n, R), r2(n, R);
            for (Eigen::Index k = 0; k < R; ++k)
            {
                r1.col(k) = draw();
                r2.col(k) = draw();
            }
            const Eigen::VectorXd res = ompl_kef::field::eikonalResiduals(field, robot, r1, r2);
            std::vector<double> residuals(res.data(), res.data() + res.size());

            // The residual by pair distance: pairs a fixed joint-space distance apart (on a copy of the random
            // stream, so that the figures below do not depend on this option).
            std::vector<double> stepMedian, stepP95;
            const ompl_kef::field::SplitMix64 rngBeforeSteps = rng;
            for (Eigen::Index s = 0; s < residualSteps.size(); ++s)
            {
                const double d = residualSteps[s];
                for (Eigen::Index k = 0; k < R; ++k)
                {
                    for (int attempt = 0;; ++attempt)
                    {
                        if (attempt == 1000)
                        {
                            throw UsageError("--residual-steps: no pair " + std::to_string(d) +
                                             " rad apart fits inside the joint limits; expected smaller distances");
                        }
                        const Eigen::VectorXd a = draw();
                        Eigen::VectorXd u(n);
                        for (unsigned int i = 0; i < n; ++i)
                        {
                            u[i] = 2.0 * rng.uniform() - 1.0;
                        }
                        if (!(u.norm() > 1e-3))
                        {
                            continue;
                        }
                        const Eigen::VectorXd b = a + d * u.normalized();
                        bool inside = true;
                        for (unsigned int i = 0; i < n; ++i)
                        {
                            inside = inside && b[i] >= robot.lowerBounds()[i] + margin &&
                                     b[i] <= robot.upperBounds()[i] - margin;
                        }
                        if (inside)
                        {
                            r1.col(k) = a;
                            r2.col(k) = b;
                            break;
                        }
                    }
                }
                const Eigen::VectorXd stepRes = ompl_kef::field::eikonalResiduals(field, robot, r1, r2);
                std::vector<double> values(stepRes.data(), stepRes.data() + stepRes.size());
                stepMedian.push_back(quantile(values, 0.5));
                stepP95.push_back(quantile(values, 0.95));
            }
            rng = rngBeforeSteps;

            auto data = robot.createData();
            // The reference geodesic of a pair: the locally optimal discrete geodesic from the straight line and,
            // where the flow reached the goal, from the flow path (resampled to options.segments pieces); the
            // shorter one.
            auto referenceGeodesic = [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                                         const ompl_kef::field::GradientFlowResult &flow,
                                         const ompl_kef::robots::DiscreteGeodesicOptions &options)
            {
                ompl_kef::robots::DiscreteGeodesicResult best =
                    ompl_kef::robots::minimizeDiscreteGeodesic(robot, {a, b}, options);
                if (flow.reached)
                {
                    ompl_kef::robots::DiscreteGeodesicResult fromFlow = ompl_kef::robots::minimizeDiscreteGeodesic(
                        robot, resample(flow.path, options.segments), options);
                    if (fromFlow.metricLength < best.metricLength)
                    {
                        best = std::move(fromFlow);
                    }
                }
                return best;
            };
            // U's reference: --segments pieces, no subdivision.
            ompl_kef::robots::DiscreteGeodesicOptions dopt;
            dopt.segments = segments;
            dopt.subdivisions = 0;
            std::vector<double> relError, flowRatio, flowVsStraight, gradientError, gradientCosine;
            unsigned int reached = 0, shorter = 0;
            for (unsigned int k = 0; k < P; ++k)
            {
                const Eigen::VectorXd a = draw(), b = draw();
                Eigen::VectorXd grad(n);
                const double U = field.valueAndGradient(a, b, grad);
                const auto flow = ompl_kef::field::gradientFlowGeodesic(field, robot, *data, a, b, flowOptions);
                const double straight = ompl_kef::robots::pathMetricLength(robot, *data, {a, b});
                const ompl_kef::robots::DiscreteGeodesicResult geodesic = referenceGeodesic(a, b, flow, dopt);
                const double reference = geodesic.metricLength;
                // grad_{q1} U against the geodesic's direction at a, -M t / |t|_M (t its first segment): the
                // direction the flow follows, which the residual (a norm) does not see.
                if (geodesic.path.size() >= 2 && std::isfinite(U))
                {
                    const Eigen::MatrixXd &M = ompl_kef::robots::computeMassMatrix(robot, *data, a);
                    const Eigen::VectorXd t = geodesic.path[1] - geodesic.path[0], Mt = M * t;
                    const double speed = std::sqrt(t.dot(Mt));
                    const Eigen::LLT<Eigen::MatrixXd> llt(M);
                    const double gradNorm = std::sqrt(grad.dot(llt.solve(grad)));
                    if (speed > 0.0 && gradNorm > 0.0)
                    {
                        const Eigen::VectorXd error = grad + Mt / speed;
                        gradientError.push_back(std::sqrt(error.dot(llt.solve(error))));
                        gradientCosine.push_back(-grad.dot(t) / (speed * gradNorm));
                    }
                }
                if (flow.reached)
                {
                    ++reached;
                    const double flowLength = ompl_kef::robots::pathMetricLength(robot, *data, flow.path);
                    flowRatio.push_back(flowLength / reference);
                    flowVsStraight.push_back(flowLength / straight);
                    shorter += flowLength < straight ? 1 : 0;
                }
                relError.push_back(std::abs(U - reference) / reference);
            }
            // U against fast marching: one solve per source answers every target (2 or 3 joints).
            std::vector<double> fmRelError;
            if (fmSources > 0)
            {
                const ompl_kef::field::Grid grid = ompl_kef::geometric::jointGrid(robot, fmGrid);
                ompl_kef::field::FastMarchingOptions fmOptions;  // second order, full factorisation
                PhaseProgress progress("fast-marching sources", fmSources, args.has("quiet"));
                for (unsigned int k = 0; k < fmSources; ++k)
                {
                    const Eigen::VectorXd a = draw();
                    ompl_kef::field::FastMarching fm(robot, grid, fmOptions);
                    fm.addSeed(a);
                    const auto fmField = fm.solve();
                    for (unsigned int t = 0; t < fmTargets; ++t)
                    {
                        const Eigen::VectorXd b = draw();
                        const double exact = fmField->value(b);
                        if (std::isfinite(exact) && exact > 1e-9)
                        {
                            fmRelError.push_back(std::abs(field.value(a, b) - exact) / exact);
                        }
                    }
                    progress.done(k + 1);
                }
            }
            // Gradient flow against the straight line and the locally optimal discrete geodesic.
            std::vector<double> gFlowOverRef, gFlowOverStraight, gRefOverStraight;
            unsigned int gReached = 0, gShorter = 0;
            ompl_kef::robots::DiscreteGeodesicOptions mopt;
            mopt.segments = 32;
            mopt.subdivisions = 1;
            PhaseProgress geodesicProgress("geodesic pairs", G, args.has("quiet"));
            for (unsigned int k = 0; k < G; ++k)
            {
                Eigen::VectorXd a(n), b(n);
                for (unsigned int i = 0; i < n; ++i)
                {
                    const double lo = robot.lowerBounds()[i] + geodesicMargin;
                    const double hi = robot.upperBounds()[i] - geodesicMargin;
                    a[i] = lo + rng.uniform() * (hi - lo);
                    b[i] = lo + rng.uniform() * (hi - lo);
                }
                const auto flow = ompl_kef::field::gradientFlowGeodesic(field, robot, *data, a, b, flowOptions);
                const double straight = ompl_kef::robots::pathMetricLength(robot, *data, {a, b});
                const double reference = referenceGeodesic(a, b, flow, mopt).metricLength;
                if (flow.reached)
                {
                    ++gReached;
                    const double flowLength = ompl_kef::robots::pathMetricLength(robot, *data, flow.path);
                    gFlowOverRef.push_back(flowLength / reference);
                    gFlowOverStraight.push_back(flowLength / straight);
                    gShorter += flowLength < straight ? 1 : 0;
                }
                gRefOverStraight.push_back(reference / straight);
                geodesicProgress.done(k + 1);
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            JsonObject json;
            json.add("model", loaded.path)
                .add("robot", robot.name())
                .add("pairs", P)
                .add("residual_pairs", static_cast<unsigned long>(R))
                .add("flow", args.value("flow"))
                .add("residual_median", quantile(residuals, 0.5))
                .add("residual_p95", quantile(residuals, 0.95))
                .add("residual_steps",
                     std::vector<double>(residualSteps.data(), residualSteps.data() + residualSteps.size()))
                .add("residual_by_step_median", stepMedian)
                .add("residual_by_step_p95", stepP95)
                .add("u_rel_error_mean", mean(relError))
                .add("u_rel_error_median", quantile(relError, 0.5))
                .add("u_rel_error_p95", quantile(relError, 0.95))
                .add("u_gradient_cosine_median", quantile(gradientCosine, 0.5))
                .add("u_gradient_cosine_p5", quantile(gradientCosine, 0.05))
                .add("u_gradient_error_median", quantile(gradientError, 0.5))
                .add("u_gradient_error_p95", quantile(gradientError, 0.95))
                .add("flow_reached", reached)
                .add("flow_over_reference_median", quantile(flowRatio, 0.5))
                .add("flow_over_reference_p95", quantile(flowRatio, 0.95))
                .add("flow_over_straight_median", quantile(flowVsStraight, 0.5))
                .add("flow_shorter_than_straight", shorter)
                .add("fm_pairs", static_cast<unsigned long>(fmRelError.size()))
                .add("u_fm_rel_error_mean", mean(fmRelError))
                .add("u_fm_rel_error_median", quantile(fmRelError, 0.5))
                .add("u_fm_rel_error_p95", quantile(fmRelError, 0.95))
                .add("geodesic_pairs", G)
                .add("geodesic_margin", geodesicMargin)
                .add("geodesic_flow_reached", gReached)
                .add("geodesic_flow_shorter_than_straight", gShorter)
                .add("geodesic_flow_over_straight_median", quantile(gFlowOverStraight, 0.5))
                .add("geodesic_flow_over_straight_p95", quantile(gFlowOverStraight, 0.95))
                .add("geodesic_flow_over_straight_min", quantile(gFlowOverStraight, 0.0))
                .add("geodesic_flow_over_straight_max", quantile(gFlowOverStraight, 1.0))
                .add("geodesic_flow_over_reference_median", quantile(gFlowOverRef, 0.5))
                .add("geodesic_flow_over_reference_p95", quantile(gFlowOverRef, 0.95))
                .add("geodesic_flow_over_reference_max", quantile(gFlowOverRef, 1.0))
                .add("geodesic_reference_over_straight_median", quantile(gRefOverStraight, 0.5))
                .add("seconds", seconds);
            if (args.has("json"))
            {
                out << json.str() << "\n";
            }
            else
            {
                out << std::setprecision(6) << "model " << loaded.path << "\n"
                    << "eikonal residual (" << R << " pairs): median " << quantile(residuals, 0.5) << ", p95 "
                    << quantile(residuals, 0.95) << "\n";
                for (std::size_t s = 0; s < stepMedian.size(); ++s)
                {
                    out << "eikonal residual, pairs " << residualSteps[static_cast<Eigen::Index>(s)]
                        << " rad apart: median " << stepMedian[s] << ", p95 " << stepP95[s] << "\n";
                }
                out << "U relative error vs discrete geodesic (" << P << " pairs): mean " << mean(relError)
                    << ", median " << quantile(relError, 0.5) << ", p95 " << quantile(relError, 0.95) << "\n"
                    << "grad_q1 U vs the discrete geodesic's direction: cosine median " << quantile(gradientCosine, 0.5)
                    << ", p5 " << quantile(gradientCosine, 0.05) << "; error (M^-1 norm) median "
                    << quantile(gradientError, 0.5) << ", p95 " << quantile(gradientError, 0.95) << "\n"
                    << "gradient flow: reached " << reached << "/" << P << ", length / reference median "
                    << quantile(flowRatio, 0.5) << ", p95 " << quantile(flowRatio, 0.95)
                    << "; shorter than the straight line " << shorter << "/" << reached << "\n";
                if (!fmRelError.empty())
                {
                    out << "U relative error vs fast marching (" << fmRelError.size() << " pairs): mean "
                        << mean(fmRelError) << ", median " << quantile(fmRelError, 0.5) << ", p95 "
                        << quantile(fmRelError, 0.95) << "\n";
                }
                if (G > 0)
                {
                    out << "geodesic pairs (" << G << ", " << geodesicMargin << " rad inside the limits): flow reached "
                        << gReached << ", shorter than the straight line " << gShorter << "; flow / straight median "
                        << quantile(gFlowOverStraight, 0.5) << " (paper's Franka pair: 0.878); flow / discrete "
                        << "geodesic median " << quantile(gFlowOverRef, 0.5) << ", p95 " << quantile(gFlowOverRef, 0.95)
                        << "\n";
                }
            }
            return EXIT_OK;
        };
        return c;
    }
}  // namespace kef
