/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_ROBOT_TEST_SUPPORT_H
#define OMPL_KEF_TESTS_ROBOT_TEST_SUPPORT_H

// What the robot-model tests share: random configurations and the test URDF files.

#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <random>
#include <string>

namespace kef_test
{
    /** A configuration drawn uniformly within \p model's joint bounds. */
    inline Eigen::VectorXd randomConfiguration(const ompl_kef::robots::RobotModel &model, std::mt19937 &rng)
    {
        Eigen::VectorXd q(model.dimension());
        for (unsigned int i = 0; i < model.dimension(); ++i)
        {
            std::uniform_real_distribution<double> u(model.lowerBounds()[i], model.upperBounds()[i]);
            q[i] = u(rng);
        }
        return q;
    }

    /** The path of the test URDF file \p name (tests/data/urdf). */
    inline std::string urdfTestFile(const std::string &name)
    {
        return std::string(OMPL_KEF_TEST_DATA_DIR) + "/urdf/" + name;
    }
}  // namespace kef_test

#endif
