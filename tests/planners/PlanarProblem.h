/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_TESTS_PLANAR_PROBLEM_H
#define OMPL_KEF_TESTS_PLANAR_PROBLEM_H

#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/RobotLibrary.h>

#include <Eigen/Core>

namespace kef_test
{
    /** The planar2 query: start (-0.5, -0.8), goal (2.5, 2.0). */
    inline Eigen::VectorXd paperStart()
    {
        return Eigen::Vector2d(-0.5, -0.8);
    }
    inline Eigen::VectorXd paperGoal()
    {
        return Eigen::Vector2d(2.5, 2.0);
    }
    /** The converged geodesic length of that query (the fast-marching issue's reference). */
    constexpr double GEODESIC_LENGTH = 12.8803;
    /** Its straight-line metric length. */
    constexpr double STRAIGHT_LINE_LENGTH = 16.8497;

    /** A KefSetup for the paper's query, no obstacles. */
    inline std::shared_ptr<ompl_kef::catalogue::KefSetup> paperSetup(const std::string &planner,
                                                                     const std::string &objective = "energy")
    {
        auto ks = std::make_shared<ompl_kef::catalogue::KefSetup>(ompl_kef::catalogue::loadRobot("planar2"));
        ks->setStateValidityChecker([](const ompl::base::State *) { return true; });
        ks->setStartAndGoal(paperStart(), paperGoal());
        ks->setObjectiveName(objective);
        ks->setPlannerName(planner);
        return ks;
    }

    /** Sets up \p ks and makes its objective satisfied by any cost below \p cost (OMPL's cost threshold): its
        anytime planners (BIT*, ABIT*, AIT*, RRT*, ...) then stop there instead of spending their whole time
        limit: a test of convergence that does not depend on how fast the machine is at that moment. */
    inline void stopWhenCostBelow(ompl_kef::catalogue::KefSetup &ks, double cost)
    {
        ks.setup();
        ks.getOptimizationObjective()->setCostThreshold(ompl::base::Cost(cost));
    }
}  // namespace kef_test

#endif
