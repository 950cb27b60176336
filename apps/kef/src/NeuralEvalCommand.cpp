/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/neural/GradientFlowGeodesic.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/util/Random.h>
#include <ompl_kef/util/Statistics.h>
#include <unistd.h>  // isatty

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <ostream>
#include <string>

#include "Command.h"
#include "NeuralModels.h"
#include "Report.h"

namespace kef
{
    using ompl_kef::util::quantile;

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

        /** Seeds up to 2^53 - 1: every one of them is read exactly from its decimal text. */
        constexpr std::uint64_t MAX_SEED = (std::uint64_t{1} << 53) - 1;

        /** The range of a distance from the joint limits: a number >= 0 (radians). */
        NumericSpec marginRadians()
        {
            return realIn(0.0, NO_LIMIT, false, false, "a number >= 0 (rad)");
        }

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

        /** The options of `kef neural-eval`, every one checked before the model is loaded. */
        struct NeuralEvalOptions
        {
            unsigned int pairs{0};
            Eigen::Index residualPairs{0};
            unsigned int segments{0};
            unsigned int geodesicPairs{0};
            unsigned int fmSources{0}, fmTargets{0}, fmGrid{0};
            std::uint64_t seed{0};
            double margin{0.0}, geodesicMargin{0.0};
            ompl_kef::neural::GradientFlowOptions flow;
            Eigen::VectorXd residualSteps;
            bool quiet{false};
        };

        NeuralEvalOptions readNeuralEvalOptions(const ParsedArgs &args)
        {
            NeuralEvalOptions o;
            o.pairs = args.count("pairs");
            o.residualPairs = static_cast<Eigen::Index>(args.count("residual-pairs"));
            o.segments = args.count("segments");
            o.geodesicPairs = args.count("geodesic-pairs");
            o.fmSources = args.count("fm-sources");
            o.fmTargets = args.count("fm-targets");
            o.fmGrid = args.count("fm-grid");
            o.seed = args.integer("seed");
            o.margin = args.real("margin");
            o.geodesicMargin = args.real("geodesic-margin");
            o.flow.fromBothEnds = twoWayFlow(args);
            if (!args.value("residual-steps").empty())
            {
                o.residualSteps = args.vector("residual-steps");
                if (o.residualSteps.size() > 100 || !(o.residualSteps.array() > 0.0).all() ||
                    !o.residualSteps.allFinite())
                {
                    throw UsageError("--residual-steps: expected up to 100 positive distances (rad)");
                }
            }
            o.quiet = args.has("quiet");
            return o;
        }

        /** \throws UsageError when a margin leaves no room inside a joint's limits, or fast marching is asked of a
            robot of more than 3 joints. */
        void checkOptionsForRobot(const NeuralEvalOptions &o, const ompl_kef::robots::RobotModel &robot)
        {
            const unsigned int n = robot.dimension();
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!(robot.lowerBounds()[i] + o.margin < robot.upperBounds()[i] - o.margin))
                {
                    throw UsageError("--margin: larger than half the range of joint " + std::to_string(i));
                }
                if (o.geodesicPairs > 0 &&
                    !(robot.lowerBounds()[i] + o.geodesicMargin < robot.upperBounds()[i] - o.geodesicMargin))
                {
                    throw UsageError("--geodesic-margin: larger than half the range of joint " + std::to_string(i));
                }
            }
            if (o.fmSources > 0 && n > 3)
            {
                throw UsageError("--fm-sources: fast marching needs 2 or 3 joints; robot '" + robot.name() + "' has " +
                                 std::to_string(n));
            }
        }

        /** Uniformly random configurations \p margin inside every joint limit, from one random stream. */
        class ConfigurationDraw
        {
        public:
            ConfigurationDraw(const ompl_kef::robots::RobotModel &robot, double margin, std::uint64_t seed)
                : robot_(robot), margin_(margin), rng(seed)
            {
            }

            Eigen::VectorXd operator()()
            {
                const unsigned int n = robot_.dimension();
                Eigen::VectorXd q(n);
                for (unsigned int i = 0; i < n; ++i)
                {
                    const double lo = robot_.lowerBounds()[i] + margin_, hi = robot_.upperBounds()[i] - margin_;
                    q[i] = lo + rng.uniform() * (hi - lo);
                }
                return q;
            }

            /** Whether \p q lies \p margin inside every joint limit. */
            bool inside(const Eigen::VectorXd &q) const
            {
                bool in = true;
                for (unsigned int i = 0; i < robot_.dimension(); ++i)
                {
                    in = in && q[i] >= robot_.lowerBounds()[i] + margin_ && q[i] <= robot_.upperBounds()[i] - margin_;
                }
                return in;
            }

        private:
            const ompl_kef::robots::RobotModel &robot_;
            double margin_;

        public:
            /** The random stream, shared by every phase in turn. */
            ompl_kef::util::SplitMix64 rng;
        };

        /** The eikonal residual of the field: on random pairs, and by pair distance. */
        struct ResidualFigures
        {
            std::vector<double> residuals;
            std::vector<double> stepMedian, stepP95;
        };

        /** A pair \p d apart, both ends inside the margin: a random start and a random unit direction. */
        std::pair<Eigen::VectorXd, Eigen::VectorXd> pairAtDistance(ConfigurationDraw &draw, unsigned int n, double d)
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
                    u[i] = 2.0 * draw.rng.uniform() - 1.0;
                }
                if (!(u.norm() > 1e-3))
                {
                    continue;
                }
                const Eigen::VectorXd b = a + d * u.normalized();
                if (draw.inside(b))
                {
                    return {a, b};
                }
            }
        }

        ResidualFigures residualFigures(const ompl_kef::neural::NeuralEnergyField &field,
                                        const ompl_kef::robots::RobotModel &robot, const NeuralEvalOptions &o,
                                        ConfigurationDraw &draw)
        {
            const unsigned int n = robot.dimension();
            const Eigen::Index R = o.residualPairs;
            ResidualFigures f;
            // Eikonal residual at q1 on held-out pairs.
            Eigen::MatrixXd r1(n, R), r2(n, R);
            for (Eigen::Index k = 0; k < R; ++k)
            {
                r1.col(k) = draw();
                r2.col(k) = draw();
            }
            const Eigen::VectorXd res = ompl_kef::neural::eikonalResiduals(field, robot, r1, r2);
            f.residuals.assign(res.data(), res.data() + res.size());
            // The residual by pair distance: pairs a fixed joint-space distance apart (on a copy of the random
            // stream, so that the figures after it do not depend on this option).
            const ompl_kef::util::SplitMix64 rngBeforeSteps = draw.rng;
            for (Eigen::Index s = 0; s < o.residualSteps.size(); ++s)
            {
                for (Eigen::Index k = 0; k < R; ++k)
                {
                    const auto [a, b] = pairAtDistance(draw, n, o.residualSteps[s]);
                    r1.col(k) = a;
                    r2.col(k) = b;
                }
                const Eigen::VectorXd stepRes = ompl_kef::neural::eikonalResiduals(field, robot, r1, r2);
                std::vector<double> values(stepRes.data(), stepRes.data() + stepRes.size());
                f.stepMedian.push_back(quantile(values, 0.5));
                f.stepP95.push_back(quantile(values, 0.95));
            }
            draw.rng = rngBeforeSteps;
            return f;
        }

        /** The reference geodesic of a pair: the locally optimal discrete geodesic from the straight line and,
            where the flow reached the goal, from the flow path (resampled to options.segments pieces); the
            shorter one. */
        ompl_kef::robots::DiscreteGeodesicResult referenceGeodesic(
            const ompl_kef::robots::RobotModel &robot, const Eigen::VectorXd &a, const Eigen::VectorXd &b,
            const ompl_kef::field::GeodesicPath &flow, const ompl_kef::robots::DiscreteGeodesicOptions &options)
        {
            ompl_kef::robots::DiscreteGeodesicResult best =
                ompl_kef::robots::minimizeDiscreteGeodesic(robot, {a, b}, options);
            if (flow.reached)
            {
                ompl_kef::robots::DiscreteGeodesicResult fromFlow =
                    ompl_kef::robots::minimizeDiscreteGeodesic(robot, resample(flow.path, options.segments), options);
                if (fromFlow.metricLength < best.metricLength)
                {
                    best = std::move(fromFlow);
                }
            }
            return best;
        }

        /** The gradient flow's metric length against a reference geodesic and the straight line, on the pairs
            where the flow reached the goal. */
        struct FlowFigures
        {
            std::vector<double> overReference, overStraight;
            unsigned int reached{0}, shorter{0};

            /** Scores one pair's \p flow (counted only where it reached the goal) against the metric lengths
                \p reference and \p straight. */
            void add(const ompl_kef::robots::RobotModel &robot, ompl_kef::robots::RobotData &data,
                     const ompl_kef::field::GeodesicPath &flow, double reference, double straight)
            {
                if (flow.reached)
                {
                    ++reached;
                    const double flowLength = ompl_kef::robots::pathMetricLength(robot, data, flow.path);
                    overReference.push_back(flowLength / reference);
                    overStraight.push_back(flowLength / straight);
                    shorter += flowLength < straight ? 1 : 0;
                }
            }
        };

        /** U and the gradient flow against the discrete geodesic, on random pairs. */
        struct FieldFigures
        {
            std::vector<double> relError, gradientError, gradientCosine;
            FlowFigures flow;
        };

        /** grad_{q1} U against the geodesic's direction at a, -M t / |t|_M (t its first segment): the direction the
            flow follows, which the residual (a norm) does not see. */
        void addGradientAgreement(const ompl_kef::robots::RobotModel &robot, ompl_kef::robots::RobotData &data,
                                  const Eigen::VectorXd &a, const Eigen::VectorXd &grad,
                                  const ompl_kef::robots::JointPath &geodesic, FieldFigures &f)
        {
            const Eigen::MatrixXd &M = ompl_kef::robots::computeMassMatrix(robot, data, a);
            const Eigen::VectorXd t = geodesic[1] - geodesic[0], Mt = M * t;
            const double speed = std::sqrt(t.dot(Mt));
            const Eigen::LLT<Eigen::MatrixXd> llt(M);
            const double gradNorm = std::sqrt(grad.dot(llt.solve(grad)));
            if (speed > 0.0 && gradNorm > 0.0)
            {
                const Eigen::VectorXd error = grad + Mt / speed;
                f.gradientError.push_back(std::sqrt(error.dot(llt.solve(error))));
                f.gradientCosine.push_back(-grad.dot(t) / (speed * gradNorm));
            }
        }

        FieldFigures fieldFigures(const ompl_kef::neural::NeuralEnergyField &field,
                                  const ompl_kef::robots::RobotModel &robot, ompl_kef::robots::RobotData &data,
                                  const NeuralEvalOptions &o, ConfigurationDraw &draw)
        {
            const unsigned int n = robot.dimension();
            // U's reference: --segments pieces, no subdivision.
            ompl_kef::robots::DiscreteGeodesicOptions dopt;
            dopt.segments = o.segments;
            dopt.subdivisions = 0;
            FieldFigures f;
            for (unsigned int k = 0; k < o.pairs; ++k)
            {
                const Eigen::VectorXd a = draw(), b = draw();
                Eigen::VectorXd grad(n);
                const double U = field.valueAndGradient(a, b, grad);
                const auto flow = ompl_kef::neural::gradientFlowGeodesic(field, robot, data, a, b, o.flow);
                const double straight = ompl_kef::robots::pathMetricLength(robot, data, {a, b});
                const ompl_kef::robots::DiscreteGeodesicResult geodesic = referenceGeodesic(robot, a, b, flow, dopt);
                const double reference = geodesic.metricLength;
                if (geodesic.path.size() >= 2 && std::isfinite(U))
                {
                    addGradientAgreement(robot, data, a, grad, geodesic.path, f);
                }
                f.flow.add(robot, data, flow, reference, straight);
                f.relError.push_back(std::abs(U - reference) / reference);
            }
            return f;
        }

        /** U against fast marching: one solve per source answers every target (2 or 3 joints). */
        std::vector<double> fastMarchingErrors(const ompl_kef::neural::NeuralEnergyField &field,
                                               const ompl_kef::robots::RobotModel &robot, const NeuralEvalOptions &o,
                                               ConfigurationDraw &draw)
        {
            std::vector<double> fmRelError;
            if (o.fmSources == 0)
            {
                return fmRelError;
            }
            const ompl_kef::field::Grid grid = ompl_kef::planners::jointGrid(robot, o.fmGrid);
            ompl_kef::field::FastMarchingOptions fmOptions;  // second order, full factorisation
            PhaseProgress progress("fast-marching sources", o.fmSources, o.quiet);
            for (unsigned int k = 0; k < o.fmSources; ++k)
            {
                const Eigen::VectorXd a = draw();
                const auto fmField = ompl_kef::field::fastMarch(robot, grid, {a}, fmOptions);
                for (unsigned int t = 0; t < o.fmTargets; ++t)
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
            return fmRelError;
        }

        /** The gradient flow of the --geodesic-pairs against the straight line and the discrete geodesic. */
        struct GeodesicFigures
        {
            FlowFigures flow;
            std::vector<double> refOverStraight;
        };

        GeodesicFigures geodesicFigures(const ompl_kef::neural::NeuralEnergyField &field,
                                        const ompl_kef::robots::RobotModel &robot, ompl_kef::robots::RobotData &data,
                                        const NeuralEvalOptions &o, ompl_kef::util::SplitMix64 &rng)
        {
            const unsigned int n = robot.dimension();
            GeodesicFigures g;
            ompl_kef::robots::DiscreteGeodesicOptions mopt;
            mopt.segments = 32;
            mopt.subdivisions = 1;
            PhaseProgress geodesicProgress("geodesic pairs", o.geodesicPairs, o.quiet);
            for (unsigned int k = 0; k < o.geodesicPairs; ++k)
            {
                Eigen::VectorXd a(n), b(n);
                for (unsigned int i = 0; i < n; ++i)
                {
                    const double lo = robot.lowerBounds()[i] + o.geodesicMargin;
                    const double hi = robot.upperBounds()[i] - o.geodesicMargin;
                    a[i] = lo + rng.uniform() * (hi - lo);
                    b[i] = lo + rng.uniform() * (hi - lo);
                }
                const auto flow = ompl_kef::neural::gradientFlowGeodesic(field, robot, data, a, b, o.flow);
                const double straight = ompl_kef::robots::pathMetricLength(robot, data, {a, b});
                const double reference = referenceGeodesic(robot, a, b, flow, mopt).metricLength;
                g.flow.add(robot, data, flow, reference, straight);
                g.refOverStraight.push_back(reference / straight);
                geodesicProgress.done(k + 1);
            }
            return g;
        }

        /** Every figure of a `kef neural-eval` run. */
        struct NeuralEvalFigures
        {
            ResidualFigures residual;
            FieldFigures field;
            std::vector<double> fmRelError;
            GeodesicFigures geodesic;
            double seconds{0.0};
        };

        /** The figures of U, its gradient and the gradient flow on random pairs, and of U against fast marching. */
        void addFieldFigures(Report &report, const NeuralEvalOptions &o, const FieldFigures &f,
                             const std::vector<double> &fm)
        {
            const auto num = [](double v) { return numberText(v, 6); };
            report.json("u_rel_error_mean", mean(f.relError))
                .json("u_rel_error_median", quantile(f.relError, 0.5))
                .json("u_rel_error_p95", quantile(f.relError, 0.95))
                .json("u_gradient_cosine_median", quantile(f.gradientCosine, 0.5))
                .json("u_gradient_cosine_p5", quantile(f.gradientCosine, 0.05))
                .json("u_gradient_error_median", quantile(f.gradientError, 0.5))
                .json("u_gradient_error_p95", quantile(f.gradientError, 0.95))
                .json("flow_reached", f.flow.reached)
                .json("flow_over_reference_median", quantile(f.flow.overReference, 0.5))
                .json("flow_over_reference_p95", quantile(f.flow.overReference, 0.95))
                .json("flow_over_straight_median", quantile(f.flow.overStraight, 0.5))
                .json("flow_shorter_than_straight", f.flow.shorter)
                .line("U relative error vs discrete geodesic (" + std::to_string(o.pairs) + " pairs): mean " +
                      num(mean(f.relError)) + ", median " + num(quantile(f.relError, 0.5)) + ", p95 " +
                      num(quantile(f.relError, 0.95)))
                .line("grad_q1 U vs the discrete geodesic's direction: cosine median " +
                      num(quantile(f.gradientCosine, 0.5)) + ", p5 " + num(quantile(f.gradientCosine, 0.05)) +
                      "; error (M^-1 norm) median " + num(quantile(f.gradientError, 0.5)) + ", p95 " +
                      num(quantile(f.gradientError, 0.95)))
                .line("gradient flow: reached " + std::to_string(f.flow.reached) + "/" + std::to_string(o.pairs) +
                      ", length / reference median " + num(quantile(f.flow.overReference, 0.5)) + ", p95 " +
                      num(quantile(f.flow.overReference, 0.95)) + "; shorter than the straight line " +
                      std::to_string(f.flow.shorter) + "/" + std::to_string(f.flow.reached));
            report.json("fm_pairs", static_cast<unsigned long>(fm.size()))
                .json("u_fm_rel_error_mean", mean(fm))
                .json("u_fm_rel_error_median", quantile(fm, 0.5))
                .json("u_fm_rel_error_p95", quantile(fm, 0.95));
            if (!fm.empty())
            {
                report.line("U relative error vs fast marching (" + std::to_string(fm.size()) + " pairs): mean " +
                            num(mean(fm)) + ", median " + num(quantile(fm, 0.5)) + ", p95 " + num(quantile(fm, 0.95)));
            }
        }

        /** The figures of the --geodesic-pairs, and the run time. */
        void addGeodesicFigures(Report &report, const NeuralEvalOptions &o, const GeodesicFigures &g, double seconds)
        {
            const auto num = [](double v) { return numberText(v, 6); };
            report.json("geodesic_pairs", o.geodesicPairs)
                .json("geodesic_margin", o.geodesicMargin)
                .json("geodesic_flow_reached", g.flow.reached)
                .json("geodesic_flow_shorter_than_straight", g.flow.shorter)
                .json("geodesic_flow_over_straight_median", quantile(g.flow.overStraight, 0.5))
                .json("geodesic_flow_over_straight_p95", quantile(g.flow.overStraight, 0.95))
                .json("geodesic_flow_over_straight_min", quantile(g.flow.overStraight, 0.0))
                .json("geodesic_flow_over_straight_max", quantile(g.flow.overStraight, 1.0))
                .json("geodesic_flow_over_reference_median", quantile(g.flow.overReference, 0.5))
                .json("geodesic_flow_over_reference_p95", quantile(g.flow.overReference, 0.95))
                .json("geodesic_flow_over_reference_max", quantile(g.flow.overReference, 1.0))
                .json("geodesic_reference_over_straight_median", quantile(g.refOverStraight, 0.5))
                .json("seconds", seconds);
            if (o.geodesicPairs > 0)
            {
                report.line("geodesic pairs (" + std::to_string(o.geodesicPairs) + ", " + num(o.geodesicMargin) +
                            " rad inside the limits): flow reached " + std::to_string(g.flow.reached) +
                            ", shorter than the straight line " + std::to_string(g.flow.shorter) +
                            "; flow / straight median " + num(quantile(g.flow.overStraight, 0.5)) +
                            " (paper's Franka pair: 0.878); flow / discrete geodesic median " +
                            num(quantile(g.flow.overReference, 0.5)) + ", p95 " +
                            num(quantile(g.flow.overReference, 0.95)));
            }
        }

        /** The figures as JSON, or as lines of prose. */
        Report neuralEvalReport(const std::string &modelPath, const std::string &robotName, const std::string &flow,
                                const NeuralEvalOptions &o, const NeuralEvalFigures &e)
        {
            const auto num = [](double v) { return numberText(v, 6); };
            const ResidualFigures &r = e.residual;
            Report report;
            report.json("model", modelPath)
                .json("robot", robotName)
                .json("pairs", o.pairs)
                .json("residual_pairs", static_cast<unsigned long>(o.residualPairs))
                .json("flow", flow)
                .json("residual_median", quantile(r.residuals, 0.5))
                .json("residual_p95", quantile(r.residuals, 0.95))
                .json("residual_steps",
                      std::vector<double>(o.residualSteps.data(), o.residualSteps.data() + o.residualSteps.size()))
                .json("residual_by_step_median", r.stepMedian)
                .json("residual_by_step_p95", r.stepP95)
                .line("model " + modelPath)
                .line("eikonal residual (" + std::to_string(o.residualPairs) + " pairs): median " +
                      num(quantile(r.residuals, 0.5)) + ", p95 " + num(quantile(r.residuals, 0.95)));
            for (std::size_t s = 0; s < r.stepMedian.size(); ++s)
            {
                report.line("eikonal residual, pairs " + num(o.residualSteps[static_cast<Eigen::Index>(s)]) +
                            " rad apart: median " + num(r.stepMedian[s]) + ", p95 " + num(r.stepP95[s]));
            }
            addFieldFigures(report, o, e.field, e.fmRelError);
            addGeodesicFigures(report, o, e.geodesic, e.seconds);
            return report;
        }

        /** `kef neural-eval`: every option checked, then the model loaded and scored phase by phase on one random
            stream. */
        int runNeuralEval(const ParsedArgs &args, std::ostream &out)
        {
            const NeuralEvalOptions o = readNeuralEvalOptions(args);
            const LoadedNeuralModel loaded = loadNeuralModelForKef(args.value("model"));
            const auto &field = *loaded.model.field;
            const auto &robot = *loaded.robot;
            checkOptionsForRobot(o, robot);
            ConfigurationDraw draw(robot, o.margin, o.seed);
            const auto t0 = std::chrono::steady_clock::now();
            NeuralEvalFigures e;
            e.residual = residualFigures(field, robot, o, draw);
            auto data = robot.createData();
            e.field = fieldFigures(field, robot, *data, o, draw);
            e.fmRelError = fastMarchingErrors(field, robot, o, draw);
            e.geodesic = geodesicFigures(field, robot, *data, o, draw.rng);
            e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            neuralEvalReport(loaded.path, robot.name(), args.value("flow"), o, e).print(out, args.has("json"));
            return EXIT_OK;
        }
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
            {"pairs", "N", "random start-goal pairs for U and the geodesics", false, "300", integerIn(0, 1000000)},
            {"residual-pairs", "N", "random pairs for the eikonal residual", false, "10000", integerIn(1, 100000000)},
            {"seed", "S", "seed of the pairs", false, "12345", integerIn(0, MAX_SEED)},
            {"margin", "RAD", "draw pairs this far inside each joint limit", false, "0", marginRadians()},
            {"segments", "N", "segments of the discrete reference geodesic", false, "48", integerIn(2, 4096)},
            {"geodesic-pairs", "N",
             "also score the gradient-flow geodesic on N pairs drawn --geodesic-margin inside every limit against "
             "the straight line and the locally optimal discrete geodesic (robots::minimizeDiscreteGeodesic from "
             "the straight line and from the flow path, the shorter one)",
             false, "0", integerIn(0, 100000)},
            {"geodesic-margin", "RAD", "margin of the --geodesic-pairs pairs inside each joint limit", false, "0.2",
             marginRadians()},
            {"fm-sources", "N",
             "robots of 2 or 3 joints: also compare U with fast marching (second order, full factorisation) on N "
             "random sources x --fm-targets random targets",
             false, "0", integerIn(0, 10000)},
            {"fm-targets", "N", "targets per --fm-sources source", false, "100", integerIn(1, 1000000)},
            {"fm-grid", "N", "fast-marching nodes per joint of --fm-sources", false, "401", integerIn(11, 4001)},
            {"residual-steps", "D1,D2,...",
             "also the eikonal residual on --residual-pairs pairs q2 = q1 + D u (u a random unit direction) for each "
             "distance D: where along the pair distance the field misses",
             false, ""},
            flowDirectionOption(),
            {"quiet", "", "no progress output"},
            {"json", "", "print one JSON object of the figures"},
        };
        c.run = runNeuralEval;
        return c;
    }
}  // namespace kef
