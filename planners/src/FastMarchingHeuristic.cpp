/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/Exception.h>
#include <ompl_kef/field/FastMarching.h>
#include <ompl_kef/field/ObstacleMask.h>
#include <ompl_kef/geometric/FastMarchingHeuristic.h>

namespace ompl_kef
{
    namespace geometric
    {
        base::FieldHeuristicPtr buildFastMarchingHeuristic(const ompl::base::SpaceInformationPtr &si,
                                                           const robots::RobotModel &robot,
                                                           const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                                                           const FastMarchingHeuristicOptions &options)
        {
            std::vector<unsigned int> counts(robot.dimension(), options.nodesPerJoint);
            std::vector<bool> periodic;
            for (unsigned int i = 0; i < robot.dimension(); ++i)
            {
                periodic.push_back(robot.isContinuous(i));
            }
            const field::Grid grid(robot.lowerBounds(), robot.upperBounds(), counts, periodic);
            std::vector<std::uint8_t> mask;
            if (options.obstacleMask)
            {
                if (!si->getStateValidityChecker())
                {
                    throw Exception("field heuristic", "the obstacle mask needs the planner's state validity checker");
                }
                mask = field::ObstacleMask::compute(grid, si->getStateSpace(), *si->getStateValidityChecker());
            }
            std::vector<field::KineticEnergyFieldConstPtr> fields;
            for (const Eigen::VectorXd *seed : {&goal, &start})
            {
                if (seed == &start && !options.seedStart)
                {
                    break;
                }
                field::FastMarching fm(robot, grid);
                if (!mask.empty())
                {
                    fm.setObstacleMask(mask);
                }
                fm.addSeed(*seed);
                fields.push_back(fm.solve());
            }
            return std::make_shared<base::FieldHeuristic>(fields, options.scale);
        }
    }  // namespace geometric
}  // namespace ompl_kef
