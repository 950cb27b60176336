/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_TEST_ROBOTS_H
#define OMPL_KEF_TESTS_TEST_ROBOTS_H

#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/robots/RobotModel.h>

#include <cmath>
#include <limits>

namespace kef_test
{
    /** A robot with a constant metric A: the geodesic distance is exactly sqrt(dq^T A dq) (the straight line
        is the geodesic), the oracle of the state-space, objective and field-heuristic tests. */
    class ConstantMetricRobot : public ompl_kef::robots::RobotModel
    {
    public:
        ConstantMetricRobot(Eigen::MatrixXd A, std::vector<bool> continuous)
            : RobotModel("constant", names(A.rows()), Eigen::VectorXd::Constant(A.rows(), -M_PI),
                         Eigen::VectorXd::Constant(A.rows(), M_PI), std::move(continuous)),
              A_(std::move(A))
        {
        }

        std::unique_ptr<ompl_kef::robots::RobotData> createData() const override
        {
            auto d = std::unique_ptr<Data>(new Data(*this, dimension()));
            adopt(*d);
            return d;
        }

        /** The exact distance between a and b (continuous joints the short way). */
        double exactDistance(const Eigen::VectorXd &a, const Eigen::VectorXd &b) const
        {
            Eigen::VectorXd d = b - a;
            for (unsigned int i = 0; i < dimension(); ++i)
            {
                if (isContinuous(i))
                {
                    d[i] = std::remainder(d[i], 2.0 * M_PI);
                }
            }
            return std::sqrt(d.dot(A_ * d));
        }

        const Eigen::MatrixXd &A() const { return A_; }

    protected:
        void massMatrix(ompl_kef::robots::RobotData &data, const Eigen::Ref<const Eigen::VectorXd> &) const override
        {
            data.M = A_;
        }
        void massMatrixDerivatives(ompl_kef::robots::RobotData &data,
                                   const Eigen::Ref<const Eigen::VectorXd> &) const override
        {
            data.M = A_;
            for (auto &d : data.dM)
            {
                d.setZero();
            }
        }

    private:
        struct Data : ompl_kef::robots::RobotData
        {
            Data(const RobotModel &m, unsigned int n) : RobotData(m, n) {}
        };
        static std::vector<std::string> names(Eigen::Index n)
        {
            std::vector<std::string> v;
            for (Eigen::Index i = 0; i < n; ++i)
            {
                v.push_back("j" + std::to_string(i));
            }
            return v;
        }
        Eigen::MatrixXd A_;
    };

    /** The exact kinetic energy field of a ConstantMetricRobot seeded at \p goal (bounded joints). */
    class ExactDistanceField : public ompl_kef::field::KineticEnergyField
    {
    public:
        ExactDistanceField(std::shared_ptr<const ConstantMetricRobot> robot, Eigen::VectorXd goal)
            : robot_(std::move(robot)), goal_(std::move(goal))
        {
        }
        unsigned int dimension() const override { return robot_->dimension(); }
        double value(const Eigen::Ref<const Eigen::VectorXd> &q) const override
        {
            if (!q.allFinite())
            {
                return std::numeric_limits<double>::infinity();
            }
            const Eigen::VectorXd d = q - goal_;
            return std::sqrt(d.dot(robot_->A() * d));
        }
        bool gradient(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> g) const override
        {
            const double u = value(q);
            if (!std::isfinite(u) || u == 0.0)
            {
                return false;
            }
            g = robot_->A() * (q - goal_) / u;
            return true;
        }

    private:
        std::shared_ptr<const ConstantMetricRobot> robot_;
        Eigen::VectorXd goal_;
    };

    /** A robot whose metric is A = [[4, 1], [1, 2]] (eigenvalues 3 -+ sqrt 2). */
    inline std::shared_ptr<ConstantMetricRobot> constantRobot(bool continuousFirstJoint = false)
    {
        Eigen::Matrix2d A;
        A << 4.0, 1.0, 1.0, 2.0;
        return std::make_shared<ConstantMetricRobot>(A, std::vector<bool>{continuousFirstJoint, false});
    }
}  // namespace kef_test

#endif
