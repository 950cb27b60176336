/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_GEODESIC_H
#define OMPL_KEF_FIELD_GEODESIC_H

#include <ompl_kef/field/GeodesicPath.h>
#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/MetricLength.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_kef
{
    namespace robots
    {
        class RobotModel;
    }

    namespace field
    {
        class GridField;

        /** \brief Accuracy and stopping controls of geodesic backtracking. */
        struct GeodesicOptions
        {
            /** \brief Per-step error control of the Dormand-Prince 5(4) pair on q: a step is accepted when
                max_k |err_k| / (absoluteTolerance + relativeTolerance |q_k|) <= 1. */
            double relativeTolerance{1e-7};
            /** \brief See relativeTolerance. */
            double absoluteTolerance{1e-8};
            /** \brief Largest step, in metric length (the ODE's time); 0: U(goal) / 400, so that the returned
                polyline follows the curve closely. */
            double maxStep{0.0};
            /** \brief The integration stops, and the path is closed with a straight segment to the seed, once q
                is within this metric distance |q - q_s|_{M(q_s)} of a seed (> 0). */
            double stopRadius{0.05};
            /** \brief Most accepted plus rejected steps. */
            unsigned int maxSteps{200000};
        };

        /** \brief A backtracked geodesic. */
        struct GeodesicResult
        {
            /** \brief From the goal to the seed, both included. */
            robots::JointPath path;
            /** \brief Whether the integration came within stopRadius of a seed (the path ends at that seed; across
                the seam of a continuous joint, at the seed's copy a multiple of 2 pi away, so that the path is
                continuous);
                false when it stalled (left the field's domain, hit an obstacle, ran out of steps). */
            bool reachedSeed{false};
            /** \brief U at the goal. */
            double goalValue{0.0};
            /** \brief Accepted and rejected integration steps. */
            unsigned int acceptedSteps{0}, rejectedSteps{0};
        };

        /** \brief Geodesic backtracking (Sec. III-A of the KEF paper) from \p goal on \p field (of \p model's
            metric) to the nearest of \p seeds: the integration that Geodesic describes, without an object that
            holds references. path runs from the goal to the seed, startValue is U(goal).
            \throws ompl_kef::util::Exception when the dimensions of \p field, \p model, a seed or \p goal differ,
            U(goal) is infinite (outside the box, in an obstacle, unreachable), or the options are invalid. */
        GeodesicPath backtrackGeodesic(const KineticEnergyField &field, const robots::RobotModel &model,
                                       const std::vector<Eigen::VectorXd> &seeds,
                                       const Eigen::Ref<const Eigen::VectorXd> &goal,
                                       const GeodesicOptions &options = {});

        /** \brief backtrackGeodesic() on a solved grid field, to its seeds; options.stopRadius <= 0 stands for
            Geodesic::gridStopRadius(field). */
        GeodesicPath backtrackGeodesic(const GridField &field, const robots::RobotModel &model,
                                       const Eigen::Ref<const Eigen::VectorXd> &goal, GeodesicOptions options = {});

        /** \brief The result of a backtracking as the common GeodesicPath (goalValue becomes startValue). */
        GeodesicPath toGeodesicPath(GeodesicResult result);

        /** \brief Geodesic backtracking (Sec. III-A of the KEF paper): integrates the gradient flow
            dq/dt = -V(q), V = M(q)^-1 grad U(q), from the goal. V has unit metric norm (Eq. (4)), so t is the
            metric arc length and U falls at rate 1; the curve ends at a seed. An embedded Runge-Kutta pair
            (Dormand-Prince 5(4)) with step-size control integrates it: no node-to-node hopping, so the path does
            not zig-zag and its metric length approaches U(goal).

            The field's gradient is read through KineticEnergyField (any field: fast marching or neural); the
            metric M(q) through the robot model. Not a hot path: allocates.

            A set-up object holding references to the field and the model; backtrackGeodesic() is the same
            integration as a free function, and new code should call it. */
        class Geodesic
        {
        public:
            /** \brief Backtracks on \p field (of \p model's metric) to the nearest of \p seeds. \p field and
                \p model must outlive this object. */
            Geodesic(const KineticEnergyField &field, const robots::RobotModel &model,
                     std::vector<Eigen::VectorXd> seeds);

            /** \brief Backtracking on a solved grid field, to its seeds. */
            Geodesic(const GridField &field, const robots::RobotModel &model);

            /** \brief The geodesic from \p goal to the seeds.
                \throws ompl_kef::util::Exception when goal has the wrong size, U(goal) is infinite (outside the box,
                in an obstacle, unreachable), or the options are invalid. */
            GeodesicResult backtrack(const Eigen::Ref<const Eigen::VectorXd> &goal,
                                     const GeodesicOptions &options) const;

            /** \brief A stop radius of three grid cells in the metric at the first seed: 3 max_k h_k
                sqrt(M_kk(q_s)). */
            static double gridStopRadius(const GridField &field);

        private:
            const KineticEnergyField &field_;
            const robots::RobotModel &model_;
            std::vector<Eigen::VectorXd> seeds_;
        };
    }  // namespace field
}  // namespace ompl_kef

#endif
