/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// Regression test for issue 4, item 5: stock OMPL 1.5.2 BIT* with a metric-length objective whose
// motionCostHeuristic is sqrt(lambda_min)|dq| stalls near metric length 15 on the paper's query, because BIT*
// samples the cost shell [minCost_, c) with minCost_ from motionCostHeuristic(start, goal) while OMPL's
// heuristicSolnCost() adds costToGo() = 0: the whole ball |x - start| < |goal - start| is rejected (see
// ompl_kef/base/KineticEnergyInformedSampler.h). KineticEnergyObjective sets a consistent cost-to-go and its own
// informed sampler, and BIT* converges.

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl_kef/base/KineticEnergyObjective.h>
#include <ompl_kef/base/MetricBounds.h>
#include <ompl_kef/robots/MetricLength.h>

#include <cmath>

#include "PlanarProblem.h"
#include "TestTimeScale.h"

namespace
{
    /** The objective as a user would first write it with OMPL's defaults, on a plain RealVectorStateSpace (the
        issue's setup): metric-length motion cost, the lambda_min heuristic, OMPL's default (rejection) informed
        sampler, and optionally a cost-to-go consistent with the heuristic (the fix, isolated). Single-threaded
        (one RobotData), as this test is. */
    class StockStyleObjective : public ompl::base::OptimizationObjective
    {
    public:
        StockStyleObjective(const ompl::base::SpaceInformationPtr &si, double sqrtLambdaMin)
            : ompl::base::OptimizationObjective(si),
              robot_(ompl_kef::catalogue::loadRobot("planar2")),
              data_(robot_->createData()),
              sqrtLambdaMin_(sqrtLambdaMin)
        {
            quadrature_.relativeTolerance = 1e-4;
        }
        ompl::base::Cost stateCost(const ompl::base::State *) const override { return identityCost(); }
        ompl::base::Cost motionCost(const ompl::base::State *a, const ompl::base::State *b) const override
        {
            return ompl::base::Cost(
                ompl_kef::robots::segmentMetricLength(*robot_, *data_, vec(a), vec(b), quadrature_));
        }
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *a, const ompl::base::State *b) const override
        {
            return ompl::base::Cost(sqrtLambdaMin_ * (vec(b) - vec(a)).norm());
        }

    private:
        static Eigen::Vector2d vec(const ompl::base::State *s)
        {
            const double *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1]};
        }
        ompl_kef::robots::RobotModelConstPtr robot_;
        std::unique_ptr<ompl_kef::robots::RobotData> data_;
        ompl_kef::robots::QuadratureOptions quadrature_;
        double sqrtLambdaMin_;
    };

    /** Stock BIT* on the setup; with \p consistentCostToGo the objective's cost-to-go is set to
        motionCostHeuristic(x, goal). It plans for \p seconds, or until its best cost is below \p stopBelow.
        Returns the solution's metric length. */
    double runStockBitstar(bool consistentCostToGo, double seconds, double stopBelow = 0.0)
    {
        namespace ob = ompl::base;
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(-M_PI, M_PI);
        ompl::geometric::SimpleSetup ss(space);
        ss.setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> s(space), g(space);
        s[0] = -0.5;
        s[1] = -0.8;
        g[0] = 2.5;
        g[1] = 2.0;
        ss.setStartAndGoalStates(s, g);
        const double sqrtLambda =
            std::sqrt(ompl_kef::base::computeMetricBounds(*ompl_kef::catalogue::loadRobot("planar2")).lambdaMin);
        auto obj = std::make_shared<StockStyleObjective>(ss.getSpaceInformation(), sqrtLambda);
        if (consistentCostToGo)
        {
            const ob::State *goal = ss.getGoal()->as<ob::GoalState>()->getState();
            obj->setCostToGoHeuristic([obj = obj.get(), goal](const ob::State *x, const ob::Goal *)
                                      { return obj->motionCostHeuristic(x, goal); });
        }
        ss.setOptimizationObjective(obj);
        const auto bitstar = std::make_shared<ompl::geometric::BITstar>(ss.getSpaceInformation());
        ss.setPlanner(bitstar);
        const ob::PlannerTerminationCondition below([&] { return bitstar->bestCost().value() < stopBelow; });
        EXPECT_EQ(ss.solve(ob::plannerOrTerminationCondition(below, ob::timedPlannerTerminationCondition(seconds))),
                  ob::PlannerStatus::EXACT_SOLUTION);
        double length = 0.0;
        const auto &states = ss.getSolutionPath().getStates();
        for (std::size_t i = 1; i < states.size(); ++i)
        {
            length += obj->motionCost(states[i - 1], states[i]).value();
        }
        return length;
    }
}  // namespace

TEST(BitstarRegression, StockDefaultsStall)
{
    // OMPL 1.5.2's behaviour that the fix works around (if this starts failing, OMPL has changed): without a
    // cost-to-go, BIT* never samples the ball |x - start| < |goal - start| and stays near 15.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    EXPECT_GT(runStockBitstar(false, 1.0), 14.5);
}

TEST(BitstarRegression, ConsistentCostToGoUnstallsStockBitstar)
{
    // The fix in isolation, same planner and objective: only the cost-to-go is added. It plans until below 13.3
    // or for 5 s (scaled): a fixed 1 s fell short once under the sanitizers.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    EXPECT_LT(runStockBitstar(true, kef_test::planTime(5.0), 13.3), 13.3);
}

TEST(BitstarRegression, KineticEnergyObjectiveConverges)
{
    // The shipped objective (consistent cost-to-go, direct informed sampler) on the Riemannian state space.
    // BIT* plans until its path is within 3% of the geodesic, or for at most 5 s (scaled): what is tested is that
    // it converges, not how fast this machine is (a fixed 1 s, 8 s under the sanitizers, came out 3.2% above
    // once there while another heavy test shared the cores). The path cost is its metric length.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto ks = kef_test::paperSetup("BITstar");
    const double target = 1.03 * kef_test::GEODESIC_LENGTH;
    kef_test::stopWhenCostBelow(*ks, target);
    ASSERT_EQ(ks->solve(kef_test::planTime(5.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(ks->solutionMetricLength(), target);
    EXPECT_GT(ks->solutionMetricLength(), 0.999 * kef_test::GEODESIC_LENGTH);
}
