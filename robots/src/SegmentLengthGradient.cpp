/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/SegmentLengthGradient.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <string>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            constexpr double HALF_TURN = 3.14159265358979323846;
            /** 8-point Gauss-Legendre rule on [-1, 1]: the nodes and weights of its positive half. */
            constexpr double GL_NODES[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                            0.9602898564975363};
            constexpr double GL_WEIGHTS[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                              0.1012285362903763};

            void checkSegmentEnd(const RobotModel &model, const Eigen::Ref<const Eigen::VectorXd> &q, const char *name)
            {
                if (q.size() != static_cast<Eigen::Index>(model.dimension()) || !q.allFinite())
                {
                    throw util::Exception("robot '" + model.name() + "'",
                                          std::string("segment length gradient: end point ") + name + " has " +
                                              std::to_string(q.size()) + " entries; expected " +
                                              std::to_string(model.dimension()) + " finite ones");
                }
            }
        }  // namespace

        double segmentMetricLengthGradient(const RobotModel &model, RobotData &data,
                                           const Eigen::Ref<const Eigen::VectorXd> &a,
                                           const Eigen::Ref<const Eigen::VectorXd> &b, Eigen::VectorXd &gradient)
        {
            model.checkData(data);
            checkSegmentEnd(model, a, "a");
            checkSegmentEnd(model, b, "b");
            Eigen::VectorXd dq = b - a;
            for (unsigned int k = 0; k < model.dimension(); ++k)
            {
                if (model.isContinuous(k))
                {
                    dq[k] -= 2.0 * HALF_TURN * std::floor((dq[k] + HALF_TURN) / (2.0 * HALF_TURN));
                }
            }
            gradient = Eigen::VectorXd::Zero(dq.size());
            double length = 0.0;
            for (int i = 0; i < 8; ++i)
            {
                const double x = i < 4 ? -GL_NODES[3 - i] : GL_NODES[i - 4];
                const double w = 0.5 * (i < 4 ? GL_WEIGHTS[3 - i] : GL_WEIGHTS[i - 4]);
                const double t = 0.5 * (x + 1.0);
                const double T = computeKineticEnergyDerivatives(model, data, a + t * dq, dq);
                if (!(T > 0.0))
                {
                    continue;
                }
                const double speed = std::sqrt(2.0 * T);
                length += w * speed;
                gradient += (w / speed) * (data.momentum + t * data.kineticEnergyGradient);
            }
            return length;
        }
    }  // namespace robots
}  // namespace ompl_kef
