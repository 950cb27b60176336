/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/trajectory/PathConstraints.h>
#include <ompl_kef/trajectory/TrajectoryFigures.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_kef
{
    namespace trajectory
    {
        namespace
        {
            void checkSizes(const Trajectory &t, const robots::RobotModel &model)
            {
                const Eigen::Index n = model.dimension(), m = t.samples();
                for (const Eigen::MatrixXd *block : {&t.position, &t.velocity, &t.acceleration, &t.torque})
                    if (block->rows() != n || block->cols() != m)
                        throw util::Exception("computeTrajectoryFigures: a trajectory block is " +
                                              std::to_string(block->rows()) + " x " + std::to_string(block->cols()) +
                                              ", expected " + std::to_string(n) + " joints x " + std::to_string(m) +
                                              " samples");
            }

            /** max_j |v_j| / limit_j over the joints with a finite limit (0 if none). */
            double peakRatio(const Eigen::Ref<const Eigen::VectorXd> &v, const Eigen::VectorXd &limit)
            {
                double r = 0.0;
                for (Eigen::Index j = 0; j < v.size(); ++j)
                    if (std::isfinite(limit[j]))
                        r = std::max(r, std::abs(v[j]) / limit[j]);
                return r;
            }

            /** Per-sample integrands: kinetic energy, power with and without gravity, |tau|^2 with and without. */
            struct Integrands
            {
                double energy, power, powerNoGravity, torqueSquared, torqueSquaredNoGravity;
            };

            Integrands integrands(const Trajectory &t, const robots::RobotModel &model, robots::RobotData &data,
                                  Eigen::Index k)
            {
                const auto q = t.position.col(k), qd = t.velocity.col(k), tau = t.torque.col(k);
                Integrands out{};
                out.energy = 0.5 * qd.dot(robots::computeMassMatrix(model, data, q) * qd);
                out.power = (tau.array() * qd.array()).abs().sum();
                out.torqueSquared = tau.squaredNorm();
                if (t.gravity.isZero(0.0))
                {
                    out.powerNoGravity = out.power;
                    out.torqueSquaredNoGravity = out.torqueSquared;
                }
                else
                {
                    const Eigen::VectorXd g = robots::computeGravityTorque(model, data, q, t.gravity);
                    out.powerNoGravity = ((tau - g).array() * qd.array()).abs().sum();
                    out.torqueSquaredNoGravity = (tau - g).squaredNorm();
                }
                return out;
            }
        }  // namespace

        TrajectoryFigures computeTrajectoryFigures(const Trajectory &t, const robots::RobotModel &model,
                                                   const robots::JointLimits &limits)
        {
            checkSizes(t, model);
            checkJointLimits(model, limits);
            TrajectoryFigures f;
            f.duration = t.duration();
            const auto data = model.createData();
            Integrands previous{};
            double torqueSquared = 0.0, torqueSquaredNoGravity = 0.0;
            for (Eigen::Index k = 0; k < t.samples(); ++k)
            {
                const Integrands now = integrands(t, model, *data, k);
                if (k > 0)
                {
                    const double h = 0.5 * (t.time[k] - t.time[k - 1]);
                    f.action += h * (previous.energy + now.energy);
                    f.work += h * (previous.power + now.power);
                    f.workNoGravity += h * (previous.powerNoGravity + now.powerNoGravity);
                    torqueSquared += h * (previous.torqueSquared + now.torqueSquared);
                    torqueSquaredNoGravity += h * (previous.torqueSquaredNoGravity + now.torqueSquaredNoGravity);
                }
                previous = now;
                f.kineticEnergyMax = std::max(f.kineticEnergyMax, now.energy);
                f.peakVelocityRatio = std::max(f.peakVelocityRatio, peakRatio(t.velocity.col(k), limits.velocity));
                f.peakAccelerationRatio =
                    std::max(f.peakAccelerationRatio, peakRatio(t.acceleration.col(k), limits.acceleration));
                f.peakTorqueRatio = std::max(f.peakTorqueRatio, peakRatio(t.torque.col(k), limits.effort));
                if (limits.lower.size() == t.position.rows() && limits.upper.size() == t.position.rows())
                    f.withinPositionBounds = f.withinPositionBounds &&
                                             (t.position.col(k).array() >= limits.lower.array() - 1e-9).all() &&
                                             (t.position.col(k).array() <= limits.upper.array() + 1e-9).all();
            }
            if (f.duration > 0.0)
            {
                f.kineticEnergyMean = f.action / f.duration;
                f.torqueRms = std::sqrt(torqueSquared / f.duration);
                f.torqueRmsNoGravity = std::sqrt(torqueSquaredNoGravity / f.duration);
            }
            const double bound = 1.0 + LIMIT_TOLERANCE;
            f.limitsRespected = f.peakVelocityRatio <= bound && f.peakAccelerationRatio <= bound &&
                                f.peakTorqueRatio <= bound && f.withinPositionBounds;
            return f;
        }
    }  // namespace trajectory
}  // namespace ompl_kef
