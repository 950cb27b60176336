/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Metric models with closed-form geodesic distances, for the field solver's oracle tests: a constant metric
// (distance sqrt(dq^T M dq)) and the Poincare half-plane M = I / y^2 (distance arccosh(1 + |dq|^2 / (2 y y0))).
// They derive from robots::RobotModel, so the solver sees them exactly as it sees a robot.

#ifndef OMPL_KEF_TESTS_FIELD_TEST_METRICS_H
#define OMPL_KEF_TESTS_FIELD_TEST_METRICS_H

#include <ompl_kef/robots/RobotModel.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kef_test
{
    /** A workspace with nothing beyond RobotData. */
    struct PlainData : ompl_kef::robots::RobotData
    {
        PlainData(const ompl_kef::robots::RobotModel &model, unsigned int n) : RobotData(model, n) {}
    };

    inline std::vector<std::string> axisNames(std::size_t n)
    {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < n; ++i)
        {
            names.push_back("x" + std::to_string(i));
        }
        return names;
    }

    /** M(q) = M0 everywhere. */
    class ConstantMetric : public ompl_kef::robots::RobotModel
    {
    public:
        ConstantMetric(Eigen::MatrixXd M0, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper,
                       std::vector<bool> continuous = {})
            : RobotModel(
                  "constant", axisNames(static_cast<std::size_t>(lower.size())), lower, upper,
                  continuous.empty() ? std::vector<bool>(static_cast<std::size_t>(lower.size()), false) : continuous),
              M0_(std::move(M0))
        {
        }

        std::unique_ptr<ompl_kef::robots::RobotData> createData() const override
        {
            return std::make_unique<PlainData>(*this, dimension());
        }

        /** The exact distance between a and b (dq wrapped on continuous joints by the caller). */
        double distance(const Eigen::VectorXd &a, const Eigen::VectorXd &b) const
        {
            const Eigen::VectorXd d = b - a;
            return std::sqrt(d.dot(M0_ * d));
        }

    protected:
        void massMatrix(ompl_kef::robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &) const override
        {
            data.M = M0_;
        }
        void massMatrixDerivatives(ompl_kef::robots::RobotData &data,
                                   const Eigen::Ref<const Eigen::VectorXd> &) const override
        {
            data.M = M0_;
            for (auto &d : data.dM)
            {
                d.setZero();
            }
        }

    private:
        Eigen::MatrixXd M0_;
    };

    /** The Poincare half-plane M(x, y) = I / y^2 on [-1, 1] x [0.2, 2.2] (the test box). */
    class HalfPlaneMetric : public ompl_kef::robots::RobotModel
    {
    public:
        HalfPlaneMetric()
            : RobotModel("half-plane", axisNames(2), Eigen::Vector2d(-1.0, 0.2), Eigen::Vector2d(1.0, 2.2),
                         {false, false})
        {
        }

        std::unique_ptr<ompl_kef::robots::RobotData> createData() const override
        {
            return std::make_unique<PlainData>(*this, dimension());
        }

        /** arccosh(1 + |a - b|^2 / (2 a_y b_y)). */
        static double distance(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return std::acosh(1.0 + (a - b).squaredNorm() / (2.0 * a[1] * b[1]));
        }

    protected:
        void massMatrix(ompl_kef::robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &q) const override
        {
            data.M.setIdentity();
            data.M /= q[1] * q[1];
        }
        void massMatrixDerivatives(ompl_kef::robots::RobotData &data,
                                   const Eigen::Ref<const Eigen::VectorXd> &q) const override
        {
            massMatrix(data, q);
            data.dM[0].setZero();
            data.dM[1].setIdentity();
            data.dM[1] *= -2.0 / (q[1] * q[1] * q[1]);
        }
    };
}  // namespace ompl_kef_test

#endif
