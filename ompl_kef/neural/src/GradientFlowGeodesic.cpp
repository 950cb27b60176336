/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/GradientFlowGeodesic.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            void clampInto(const robots::RobotModel &robot, Eigen::VectorXd &q)
            {
                for (unsigned int i = 0; i < robot.dimension(); ++i)
                {
                    if (!robot.isContinuous(i))
                    {
                        q[i] = std::clamp(q[i], robot.lowerBounds()[i], robot.upperBounds()[i]);
                    }
                }
            }

            /** Where q stands in the box, and whether a flow v leaves it there. */
            class BoxSides
            {
            public:
                BoxSides(const robots::RobotModel &robot, const Eigen::VectorXd &q) : robot_(robot), q_(q) {}

                /** +1 at an upper bound, -1 at a lower bound, 0 inside (or a continuous joint). */
                int side(Eigen::Index i) const
                {
                    const auto j = static_cast<unsigned int>(i);
                    if (robot_.isContinuous(j))
                    {
                        return 0;
                    }
                    return q_[i] >= robot_.upperBounds()[j] ? 1 : (q_[i] <= robot_.lowerBounds()[j] ? -1 : 0);
                }

                /** Whether joint \p i of \p v leaves the box. */
                bool leaves(Eigen::Index i, const Eigen::VectorXd &v) const { return side(i) * v[i] > 0.0; }

            private:
                const robots::RobotModel &robot_;
                const Eigen::VectorXd &q_;
            };

            /** v = the descent -M_FF^-1 g_F on the joints F not held (\p free receives them), 0 on the held. */
            void freeDescent(const Eigen::MatrixXd &M, const Eigen::VectorXd &g, const std::vector<bool> &held,
                             std::vector<Eigen::Index> &free, Eigen::VectorXd &v)
            {
                const Eigen::Index n = v.size();
                free.clear();
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    if (!held[static_cast<std::size_t>(i)])
                    {
                        free.push_back(i);
                    }
                }
                v.setZero();
                if (!free.empty())
                {
                    v(free) = -M(free, free).llt().solve(g(free));
                }
            }

            /** The held joint whose multiplier is most wrong, or -1: the objective's slope g + M v along a held
                joint says that moving it inward (-side) lowers the objective when side * slope > 0. */
            Eigen::Index worstHeld(const BoxSides &box, const Eigen::MatrixXd &M, const Eigen::VectorXd &g,
                                   const Eigen::VectorXd &v, const std::vector<bool> &held)
            {
                Eigen::Index worst = -1;
                double worstSlope = 0.0;
                for (Eigen::Index i = 0; i < v.size(); ++i)
                {
                    if (held[static_cast<std::size_t>(i)])
                    {
                        const double slope = box.side(i) * (g[i] + M.row(i).dot(v));
                        if (slope > worstSlope)
                        {
                            worstSlope = slope;
                            worst = i;
                        }
                    }
                }
                return worst;
            }

            /** At a joint bound that the flow \p v would leave, the flow slides along it instead: v becomes the
                minimiser of g.v + 1/2 v^T M v (whose free minimiser is the descent -M^-1 g) over the directions
                that do not leave the box, i.e. the descent projected onto the box's tangent cone in the metric M.
                Found by an active set: joints are held (v_i = 0) while their direction would leave their bound,
                and let go again when the held joint's multiplier says that moving inward lowers the objective.
                The discrete reference geodesics respect the bounds too. \p v is unchanged when no bound is met.
                Returns false when every joint is held (a corner of the box that the descent leaves on all sides). */
            bool holdAtBounds(const robots::RobotModel &robot, const Eigen::MatrixXd &M, const Eigen::VectorXd &g,
                              const Eigen::VectorXd &q, Eigen::VectorXd &v)
            {
                const BoxSides box(robot, q);
                const Eigen::Index n = v.size();
                Eigen::Index first = 0;
                while (first < n && !box.leaves(first, v))
                {
                    ++first;
                }
                if (first == n)
                {
                    return true;  // the interior flow, untouched (and nothing allocated)
                }
                std::vector<bool> held(static_cast<std::size_t>(n));
                for (Eigen::Index i = first; i < n; ++i)
                {
                    held[static_cast<std::size_t>(i)] = box.leaves(i, v);
                }
                std::vector<Eigen::Index> free;
                // Each pass either holds a joint that would leave or lets go the held joint whose multiplier is
                // most wrong; 4 n passes bound the (in practice two or three) changes of the active set.
                for (Eigen::Index pass = 0; pass < 4 * n; ++pass)
                {
                    freeDescent(M, g, held, free, v);
                    bool changed = false;
                    for (const Eigen::Index i : free)
                    {
                        if (box.leaves(i, v))
                        {
                            held[static_cast<std::size_t>(i)] = true;
                            changed = true;
                        }
                    }
                    if (changed)
                    {
                        continue;
                    }
                    const Eigen::Index worst = worstHeld(box, M, g, v, held);
                    if (worst < 0)
                    {
                        break;  // the multipliers agree: v is the projection
                    }
                    held[static_cast<std::size_t>(worst)] = false;
                }
                return !free.empty();
            }

            /** The flow of U(q, goal) from start (the dimensions checked by the caller). */
            GradientFlowResult flowTowards(const field::PairwiseEnergyField &field, const robots::RobotModel &robot,
                                           robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                           const Eigen::Ref<const Eigen::VectorXd> &goal,
                                           const GradientFlowOptions &options)
            {
                const unsigned int n = robot.dimension();
                GradientFlowResult result;
                Eigen::VectorXd q = start, g(n), v(n), next(n);
                result.path.push_back(q);
                double U = field.value(q, goal);
                double h = options.maxStep;
                while (std::isfinite(U) && result.steps < options.maxSteps)
                {
                    if (U < options.tolerance || (q - goal).norm() < options.tolerance)
                    {
                        result.reached = true;
                        break;
                    }
                    if (!field.gradient(q, goal, g))
                    {
                        break;
                    }
                    const Eigen::MatrixXd &M = robots::computeMassMatrix(robot, data, q);
                    Eigen::LLT<Eigen::MatrixXd> llt(M);
                    if (llt.info() != Eigen::Success)
                    {
                        break;
                    }
                    v = -llt.solve(g);
                    if (!holdAtBounds(robot, M, g, q, v))
                    {
                        // Stuck in a corner of the box: as when the field stops decreasing below.
                        result.reached = (q - goal).norm() < 10.0 * options.tolerance;
                        break;
                    }
                    // Along the unit-speed flow U falls at the rate |grad U|_{M^-1} = sqrt(-g . v) (= 1 for an
                    // exact field, Eq. (4)).
                    const double rate = std::sqrt(std::max(-g.dot(v), 0.0));
                    const double speed = std::sqrt(std::max(v.dot(M * v), 0.0));
                    if (!(speed > 0.0) || !std::isfinite(speed))
                    {
                        break;
                    }
                    v /= speed;
                    h = std::min(h, U);
                    bool accepted = false;
                    while (h >= options.minStep)
                    {
                        next = q + h * v;
                        clampInto(robot, next);
                        const double Unext = field.value(next, goal);
                        if (Unext <= U - 0.25 * h * rate)
                        {
                            q = next;
                            U = Unext;
                            accepted = true;
                            break;
                        }
                        h *= 0.5;
                    }
                    if (!accepted)
                    {
                        // The field no longer decreases along its flow: take the rest straight if it is short.
                        result.reached = (q - goal).norm() < 10.0 * options.tolerance;
                        break;
                    }
                    result.path.push_back(q);
                    ++result.steps;
                    h = std::min(2.0 * h, options.maxStep);
                }
                if (result.reached && (result.path.back() - goal).norm() > 0.0)
                {
                    result.path.push_back(goal);
                }
                return result;
            }

            void checkDimensions(const field::PairwiseEnergyField &field, const robots::RobotModel &robot,
                                 const Eigen::Ref<const Eigen::VectorXd> &start,
                                 const Eigen::Ref<const Eigen::VectorXd> &goal)
            {
                const unsigned int n = robot.dimension();
                if (field.dimension() != n || start.size() != n || goal.size() != n)
                {
                    throw util::Exception("gradient-flow geodesic",
                                          "start, goal, field and robot must have dimension " + std::to_string(n));
                }
            }
        }  // namespace

        TwoWayGradientFlow twoWayGradientFlow(const field::PairwiseEnergyField &field, const robots::RobotModel &robot,
                                              robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &start,
                                              const Eigen::Ref<const Eigen::VectorXd> &goal,
                                              const GradientFlowOptions &options)
        {
            checkDimensions(field, robot, start, goal);
            TwoWayGradientFlow flows{flowTowards(field, robot, data, start, goal, options),
                                     flowTowards(field, robot, data, goal, start, options)};
            std::reverse(flows.fromGoal.path.begin(), flows.fromGoal.path.end());
            flows.fromGoal.fromGoal = true;
            return flows;
        }

        GradientFlowResult gradientFlowGeodesic(const field::PairwiseEnergyField &field,
                                                const robots::RobotModel &robot, robots::RobotData &data,
                                                const Eigen::Ref<const Eigen::VectorXd> &start,
                                                const Eigen::Ref<const Eigen::VectorXd> &goal,
                                                const GradientFlowOptions &options)
        {
            if (!options.fromBothEnds)
            {
                checkDimensions(field, robot, start, goal);
                return flowTowards(field, robot, data, start, goal, options);
            }
            TwoWayGradientFlow flows = twoWayGradientFlow(field, robot, data, start, goal, options);
            if (!flows.fromGoal.reached ||
                (flows.fromStart.reached && robots::pathMetricLength(robot, data, flows.fromStart.path) <=
                                                robots::pathMetricLength(robot, data, flows.fromGoal.path)))
            {
                return std::move(flows.fromStart);
            }
            return std::move(flows.fromGoal);
        }

        field::GeodesicPath toGeodesicPath(GradientFlowResult result)
        {
            field::GeodesicPath p;
            p.path = std::move(result.path);
            p.reached = result.reached;
            p.acceptedSteps = result.steps;
            p.reversed = result.fromGoal;
            return p;
        }
    }  // namespace neural
}  // namespace ompl_kef
