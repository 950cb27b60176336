/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/geometric/PathGeometric.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/planners/BenchmarkProperties.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/PathCsv.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace planners
    {
        void recordMetricLengthProperties(const ompl::base::PlannerPtr &planner,
                                          ompl::tools::Benchmark::RunProperties &run, const robots::RobotModel &robot)
        {
            const auto &pdef = planner->getProblemDefinition();
            if (!pdef || !pdef->hasSolution())
            {
                return;
            }
            const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
            if (!path)
            {
                return;
            }
            const robots::JointPath joints = base::jointPath(*path, robot.dimension());
            auto data = robot.createData();  // one per run: post-run events may come from several threads
            run["metric length REAL"] = robots::formatDouble(robots::pathMetricLength(robot, *data, joints));
            run["joint length REAL"] = robots::formatDouble(robots::pathEuclideanLength(joints));
        }

        void addMetricLengthProperties(ompl::tools::Benchmark &benchmark, robots::RobotModelConstPtr robot)
        {
            if (!robot)
            {
                throw util::Exception("addMetricLengthProperties", "null robot model; expected a robot");
            }
            benchmark.setPostRunEvent(
                [robot](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
                { recordMetricLengthProperties(planner, run, *robot); });
        }
    }  // namespace planners
}  // namespace ompl_kef
