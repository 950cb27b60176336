/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/planners/GeodesicRepair.h>
#include <ompl_kef/planners/NeuralGuide.h>
#include <ompl_kef/util/Checks.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        namespace ob = ompl::base;

        namespace
        {
            void checkOptions(const NeuralGuideOptions &options)
            {
                if (!(options.fraction >= 0.0 && options.fraction < 1.0))
                {
                    throw util::Exception("neural guide fraction",
                                          std::to_string(options.fraction) + "; expected [0, 1)");
                }
                util::requirePositiveFinite(options.radius, "neural guide radius", "a finite value >= 0", true);
                util::requirePositiveFinite(options.seedSpacing, "neural guide seed spacing", "a finite value > 0");
                if (!(options.repairTime > 0.0 && options.repairTime <= 1e6))
                {
                    throw util::Exception("neural guide repair time",
                                          std::to_string(options.repairTime) + "; expected seconds in (0, 1e6]");
                }
            }
        }  // namespace

        robots::JointPath densifiedPath(const robots::JointPath &path, double spacing)
        {
            util::requirePositiveFinite(spacing, "densified path spacing", "a finite value > 0");
            robots::JointPath out;
            const std::size_t n = path.size();
            std::size_t lastKept = 0;  // the index of the last vertex kept (0: the start, never output)
            double arc = 0.0;
            for (std::size_t i = 1; i < n; ++i)
            {
                const Eigen::VectorXd step = path[i] - path[i - 1];
                const double length = step.norm();
                if (length > spacing)
                {
                    if (i - 1 > 0 && lastKept != i - 1)
                    {
                        out.push_back(path[i - 1]);
                    }
                    const double pieces = std::ceil(length / spacing);
                    for (double k = 1.0; k < pieces; k += 1.0)
                    {
                        out.push_back(path[i - 1] + (k / pieces) * step);
                    }
                    arc = spacing;  // keep path[i] below (a long segment ends there)
                }
                else
                {
                    arc += length;
                }
                if (arc >= spacing && i + 1 < n)
                {
                    out.push_back(path[i]);
                    lastKept = i;
                    arc = 0.0;
                }
            }
            return out;
        }

        NeuralGuideResult setNeuralGuide(base::FieldHeuristic &heuristic, const ob::SpaceInformationPtr &si,
                                         const robots::RobotModel &robot, const Eigen::VectorXd &start,
                                         const Eigen::VectorXd &goal, const NeuralGuideOptions &options)
        {
            checkOptions(options);
            if (!heuristic.pairwiseField())
            {
                throw util::Exception("neural guide", "the field heuristic reads no pairwise field; expected one");
            }
            const unsigned int n = si->getStateDimension();
            if (heuristic.dimension() != n || robot.dimension() != n || start.size() != n || goal.size() != n)
            {
                throw util::Exception("neural guide", "the field, robot, start and goal must have the state's " +
                                                          std::to_string(n) + " joints");
            }
            NeuralGuideResult result;
            std::vector<field::GeodesicPath> candidates;
            try
            {
                candidates = pairwiseFlowCandidates(*heuristic.pairwiseField(), robot, start, goal, options.twoWay);
            }
            catch (const util::Exception &e)
            {
                OMPL_WARN("neural guide: no gradient flow (%s)", e.what());
                heuristic.setSeedStates({});
                return result;
            }
            ob::ScopedState<> startState(si), goalState(si);
            base::stateVector(startState.get(), n) = start;
            base::stateVector(goalState.get(), n) = goal;
            ob::GoalState goalRegion(si);
            goalRegion.setState(goalState);
            const FollowedGeodesic followed =
                followGeodesics(si, robot, startState.get(), goalRegion, candidates,
                                ob::plannerNonTerminatingCondition(), options.repair, options.repairTime);
            result.valid = followed.exact;
            result.repaired = followed.repaired;
            result.path = followed.exact ? base::jointPath(*followed.path, n) : candidates.front().path;
            if (result.path.size() < 2)
            {
                result.path = {start, goal};
            }
            heuristic.setGuide(result.path, options.radius, options.fraction, base::GuideTube::METRIC);
            robots::JointPath seeds;
            if (options.seeds && result.valid)
            {
                seeds = densifiedPath(result.path, options.seedSpacing);
            }
            result.seeds = seeds.size();
            heuristic.setSeedStates(std::move(seeds));
            result.set = true;
            return result;
        }
    }  // namespace planners
}  // namespace ompl_kef
