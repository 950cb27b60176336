/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/trajectory/SmoothPath.h>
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
            constexpr double MERGE_DISTANCE = 1e-12;

            void checkWaypoints(const robots::JointPath &waypoints)
            {
                if (waypoints.size() < 2)
                    throw util::Exception("SmoothPath: a path needs at least 2 waypoints, got " +
                                          std::to_string(waypoints.size()));
                const Eigen::Index n = waypoints.front().size();
                if (n == 0)
                    throw util::Exception("SmoothPath: waypoint 0 has no joint value");
                for (std::size_t k = 0; k < waypoints.size(); ++k)
                {
                    if (waypoints[k].size() != n)
                        throw util::Exception("SmoothPath: waypoint " + std::to_string(k) + " has " +
                                              std::to_string(waypoints[k].size()) + " joint values, expected " +
                                              std::to_string(n));
                    for (Eigen::Index j = 0; j < n; ++j)
                        if (!std::isfinite(waypoints[k][j]))
                            throw util::Exception("SmoothPath: waypoint " + std::to_string(k) + ", joint " +
                                                  std::to_string(j) + " is not finite");
                }
            }

            /** Second derivatives at the knots of the not-a-knot spline through the columns of \p y (all joints
                at once): for 4 or more knots, the interior unknowns m_1..m_{K-2} of the tridiagonal system
                h_{k-1} m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_k m_{k+1} = 6 (slope_k - slope_{k-1}), with m_0 and
                m_{K-1} eliminated by the not-a-knot conditions (m_1 - m_0) / h_0 = (m_2 - m_1) / h_1 and its mirror;
                one parabola (constant m) for 3 knots, the straight segment (m = 0) for 2. */
            Eigen::MatrixXd notAKnotCurvature(const std::vector<double> &knots, const Eigen::MatrixXd &y)
            {
                const std::size_t K = knots.size();
                const auto Ki = static_cast<Eigen::Index>(K);
                Eigen::MatrixXd m = Eigen::MatrixXd::Zero(y.rows(), Ki);
                std::vector<double> h(K - 1);
                for (std::size_t k = 0; k + 1 < K; ++k)
                    h[k] = knots[k + 1] - knots[k];
                Eigen::MatrixXd slope(y.rows(), Ki - 1);
                for (Eigen::Index k = 0; k + 1 < Ki; ++k)
                    slope.col(k) = (y.col(k + 1) - y.col(k)) / h[static_cast<std::size_t>(k)];
                if (K == 3)
                    m.colwise() = 2.0 * (slope.col(1) - slope.col(0)) / (h[0] + h[1]);
                if (K < 4)
                    return m;
                const std::size_t n = K - 2;  // unknowns m_1..m_{K-2}, row r for knot r + 1
                std::vector<double> lower(n), diag(n), upper(n);
                for (std::size_t r = 0; r < n; ++r)
                {
                    lower[r] = h[r];
                    diag[r] = 2.0 * (h[r] + h[r + 1]);
                    upper[r] = h[r + 1];
                }
                diag[0] += h[0] * (h[0] + h[1]) / h[1];
                upper[0] -= h[0] * h[0] / h[1];
                diag[n - 1] += h[n] * (h[n] + h[n - 1]) / h[n - 1];
                lower[n - 1] -= h[n] * h[n] / h[n - 1];
                Eigen::MatrixXd rhs(y.rows(), static_cast<Eigen::Index>(n));
                for (std::size_t r = 0; r < n; ++r)
                {
                    const auto i = static_cast<Eigen::Index>(r);
                    rhs.col(i) = 6.0 * (slope.col(i + 1) - slope.col(i));
                    if (r > 0)
                    {
                        const double factor = lower[r] / diag[r - 1];
                        diag[r] -= factor * upper[r - 1];
                        rhs.col(i) -= factor * rhs.col(i - 1);
                    }
                }
                for (std::size_t r = n; r-- > 0;)
                {
                    const auto i = static_cast<Eigen::Index>(r);
                    m.col(i + 1) = (rhs.col(i) - (r + 1 < n ? upper[r] : 0.0) * m.col(i + 2)) / diag[r];
                }
                m.col(0) = m.col(1) + h[0] / h[1] * (m.col(1) - m.col(2));
                m.col(Ki - 1) = m.col(Ki - 2) + h[n] / h[n - 1] * (m.col(Ki - 2) - m.col(Ki - 3));
                return m;
            }
        }  // namespace

        SmoothPath::SmoothPath(const robots::JointPath &waypoints, Interpolation interpolation)
        {
            checkWaypoints(waypoints);
            std::vector<Eigen::VectorXd> kept{waypoints.front()};
            knots_.push_back(0.0);
            for (std::size_t k = 1; k < waypoints.size(); ++k)
            {
                const double d = (waypoints[k] - kept.back()).norm();
                if (d <= MERGE_DISTANCE)
                    continue;
                kept.push_back(waypoints[k]);
                knots_.push_back(knots_.back() + d);
            }
            if (kept.size() < 2)
                throw util::Exception("SmoothPath: all " + std::to_string(waypoints.size()) +
                                      " waypoints coincide; a path needs at least 2 distinct waypoints");
            points_.resize(kept.front().size(), static_cast<Eigen::Index>(kept.size()));
            for (std::size_t k = 0; k < kept.size(); ++k)
                points_.col(static_cast<Eigen::Index>(k)) = kept[k];
            // Zero second derivatives at the knots make the spline's pieces the straight segments.
            curvature_ = interpolation == Interpolation::NOT_A_KNOT_SPLINE
                             ? notAKnotCurvature(knots_, points_)
                             : Eigen::MatrixXd::Zero(points_.rows(), points_.cols());
        }

        std::size_t SmoothPath::segment(double s) const
        {
            const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
            const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - knots_.begin() - 1, 0));
            return std::min(k, knots_.size() - 2);
        }

        void SmoothPath::evaluate(double s, Eigen::VectorXd &q, Eigen::VectorXd &dq, Eigen::VectorXd &ddq) const
        {
            s = std::clamp(s, 0.0, length());
            const std::size_t k = segment(s);
            const auto i = static_cast<Eigen::Index>(k);
            const double h = knots_[k + 1] - knots_[k], a = knots_[k + 1] - s, b = s - knots_[k];
            const auto m0 = curvature_.col(i), m1 = curvature_.col(i + 1);
            const auto y0 = points_.col(i), y1 = points_.col(i + 1);
            q = m0 * (a * a * a / (6 * h)) + m1 * (b * b * b / (6 * h)) + (y0 / h - m0 * (h / 6)) * a +
                (y1 / h - m1 * (h / 6)) * b;
            dq = m1 * (b * b / (2 * h)) - m0 * (a * a / (2 * h)) + (y1 - y0) / h - (m1 - m0) * (h / 6);
            ddq = m0 * (a / h) + m1 * (b / h);
        }

        Eigen::VectorXd SmoothPath::position(double s) const
        {
            Eigen::VectorXd q, dq, ddq;
            evaluate(s, q, dq, ddq);
            return q;
        }
    }  // namespace trajectory
}  // namespace ompl_kef
