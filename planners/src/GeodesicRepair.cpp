/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/neural/GradientFlowGeodesic.h>
#include <ompl_kef/planners/GeodesicRepair.h>
#include <ompl_kef/robots/MetricLength.h>

#include <memory>
#include <utility>
#include <vector>

namespace ompl_kef
{
    namespace planners
    {
        namespace ob = ompl::base;

        namespace
        {
            /** Frees a state of the space information it was allocated from. */
            struct StateFree
            {
                const ob::SpaceInformation *si;
                void operator()(ob::State *state) const { si->freeState(state); }
            };
            using OwnedState = std::unique_ptr<ob::State, StateFree>;

            using PathPtr = std::shared_ptr<ompl::geometric::PathGeometric>;

            /** A short RRT-Connect run from one valid state to another (at most \p seconds), simplified in the
                state space's metric for at most as long again; null when it finds no path. */
            PathPtr bridge(const ob::SpaceInformationPtr &si, const ob::State *from, const ob::State *to,
                           const ob::PlannerTerminationCondition &ptc, double seconds)
            {
                auto pdef = std::make_shared<ob::ProblemDefinition>(si);
                pdef->setStartAndGoalStates(from, to);
                ompl::geometric::RRTConnect connect(si);
                connect.setProblemDefinition(pdef);
                connect.setup();
                const ob::PlannerStatus status = connect.solve(
                    ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(seconds)));
                if (status != ob::PlannerStatus::EXACT_SOLUTION)
                {
                    return nullptr;
                }
                auto found = std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
                // RRT-Connect's path wanders: a simplification that could not keep the path valid is dropped for
                // RRT-Connect's own path.
                const ompl::geometric::PathGeometric raw(*found);
                if (!ompl::geometric::PathSimplifier(si).simplify(
                        *found, ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(seconds))))
                {
                    *found = raw;
                }
                return found;
            }

            /** A walk along one candidate geodesic: the path so far (from the start) and the index of the
                geodesic's next point. */
            struct Walk
            {
                PathPtr path;
                std::size_t next{1};
            };

            /** Walks candidate geodesics with the motion validator of a space information, towards a goal state;
                blocked stretches may be bridged by RRT-Connect (bridge()). */
            class GeodesicFollower
            {
            public:
                /** \p si, \p goal and \p ptc must outlive the follower; a bridge takes at most \p repairTime
                    seconds. */
                GeodesicFollower(const ob::SpaceInformationPtr &si, const ob::GoalState &goal,
                                 const ob::PlannerTerminationCondition &ptc, double repairTime)
                    : si_(si), goal_(goal), ptc_(ptc), repairTime_(repairTime), n_(si->getStateDimension())
                {
                }

                /** Continues \p walk while the segments of \p geodesic are valid, and returns whether it reached
                    the goal. A blocked segment stops it there (the valid prefix), or, with \p bridgeBlocked, the
                    blocked stretch is bridged from the last valid state before it to the first valid state of the
                    flow after it (a flow that does not reach the goal is not bridged). A walk stopped without
                    bridging can be continued with it. */
                bool advance(const field::GeodesicPath &geodesic, Walk &walk, bool bridgeBlocked) const
                {
                    constexpr unsigned int MAX_BRIDGES = 8;
                    ompl::geometric::PathGeometric &path = *walk.path;
                    // Freed however the loop ends (a validity checker may throw).
                    const OwnedState previousOwner(si_->cloneState(path.getState(path.getStateCount() - 1)),
                                                   StateFree{si_.get()});
                    const OwnedState nextOwner(si_->allocState(), StateFree{si_.get()});
                    ob::State *previous = previousOwner.get(), *next = nextOwner.get();
                    unsigned int bridges = 0;
                    while (walk.next < geodesic.path.size())
                    {
                        base::stateVector(next, n_) = geodesic.path[walk.next];
                        if (si_->checkMotion(previous, next))
                        {
                            path.append(next);
                            si_->copyState(previous, next);
                            ++walk.next;
                            continue;
                        }
                        PathPtr detour;
                        std::size_t j = walk.next;
                        if (bridgeBlocked && geodesic.reached)
                        {
                            j = firstValidPoint(geodesic, j, next);
                            if (j < geodesic.path.size() && ++bridges <= MAX_BRIDGES && !ptc_)
                            {
                                detour = bridge(si_, previous, next, ptc_, repairTime_);
                            }
                        }
                        if (!detour)
                        {
                            return false;
                        }
                        for (std::size_t k = 1; k < detour->getStateCount(); ++k)
                        {
                            path.append(detour->getState(k));
                        }
                        si_->copyState(previous, next);
                        walk.next = j + 1;
                    }
                    return geodesic.reached && goal_.isSatisfied(path.getState(path.getStateCount() - 1));
                }

            private:
                /** The index of the first point of \p geodesic from index \p from on that is a valid state, left
                    in \p state; the geodesic's size when there is none. */
                std::size_t firstValidPoint(const field::GeodesicPath &geodesic, std::size_t from,
                                            ob::State *state) const
                {
                    std::size_t j = from;
                    while (j < geodesic.path.size())
                    {
                        base::stateVector(state, n_) = geodesic.path[j];
                        if (si_->isValid(state))
                        {
                            break;
                        }
                        ++j;
                    }
                    return j;
                }

                const ob::SpaceInformationPtr &si_;
                const ob::GoalState &goal_;
                const ob::PlannerTerminationCondition &ptc_;
                double repairTime_;
                unsigned int n_;
            };

            /** The shortest complete path considered (in the robot's metric), else the first path considered. */
            class PathSelection
            {
            public:
                PathSelection(const robots::RobotModel &robot, unsigned int n)
                    : robot_(robot), data_(robot.createData()), n_(n)
                {
                }

                /** Keeps \p candidate when it is the first, or complete and shorter than every complete path kept
                    so far (or the first complete one). */
                void consider(PathPtr candidate, bool complete)
                {
                    const double length =
                        complete ? robots::pathMetricLength(robot_, *data_, base::jointPath(*candidate, n_)) : 0.0;
                    if (!path_ || (complete && (!exact_ || length < exactLength_)))
                    {
                        path_ = std::move(candidate);
                        exact_ = complete;
                        exactLength_ = length;
                    }
                }

                const PathPtr &path() const { return path_; }
                bool exact() const { return exact_; }

            private:
                const robots::RobotModel &robot_;
                std::unique_ptr<robots::RobotData> data_;
                unsigned int n_;
                PathPtr path_;
                bool exact_{false};
                double exactLength_{0.0};
            };

            /** Walks every candidate from \p start into \p selection; when none is complete and \p repair is set,
                continues each blocked walk, bridging its blocked stretches, and considers those that reach the
                goal. \return whether a repaired walk was selected. */
            bool followCandidates(const ob::SpaceInformationPtr &si, const ob::State *start,
                                  const std::vector<field::GeodesicPath> &candidates, const GeodesicFollower &follower,
                                  bool repair, PathSelection &selection)
            {
                std::vector<Walk> walks;
                for (const field::GeodesicPath &candidate : candidates)
                {
                    Walk walk{std::make_shared<ompl::geometric::PathGeometric>(si, start)};
                    const bool complete = follower.advance(candidate, walk, false);
                    // A copy: the repair below continues a blocked walk from where it stopped.
                    selection.consider(std::make_shared<ompl::geometric::PathGeometric>(*walk.path), complete);
                    walks.push_back(std::move(walk));
                }
                if (selection.exact() || !repair)
                {
                    return false;
                }
                for (std::size_t c = 0; c < candidates.size(); ++c)
                {
                    if (follower.advance(candidates[c], walks[c], true))
                    {
                        selection.consider(walks[c].path, true);
                    }
                }
                return selection.exact();
            }
        }  // namespace

        FollowedGeodesic followGeodesics(const ob::SpaceInformationPtr &si, const robots::RobotModel &robot,
                                         const ob::State *start, const ob::GoalState &goal,
                                         const std::vector<field::GeodesicPath> &candidates,
                                         const ob::PlannerTerminationCondition &ptc, bool repair, double repairTime)
        {
            FollowedGeodesic result;
            if (candidates.empty())
            {
                return result;
            }
            const GeodesicFollower follower(si, goal, ptc, repairTime);
            PathSelection selection(robot, si->getStateDimension());
            result.repaired = followCandidates(si, start, candidates, follower, repair, selection);
            result.path = selection.path();
            result.exact = selection.exact();
            return result;
        }

        std::vector<field::GeodesicPath> pairwiseFlowCandidates(const field::PairwiseEnergyField &field,
                                                                const robots::RobotModel &robot,
                                                                const Eigen::VectorXd &start,
                                                                const Eigen::VectorXd &target, bool twoWay)
        {
            auto data = robot.createData();
            std::vector<field::GeodesicPath> candidates;
            if (twoWay)
            {
                neural::TwoWayGradientFlow flows = neural::twoWayGradientFlow(field, robot, *data, start, target);
                candidates.push_back(std::move(flows.fromStart));
                if (flows.fromGoal.reached)
                {
                    candidates.push_back(std::move(flows.fromGoal));
                }
            }
            else
            {
                candidates.push_back(neural::gradientFlowGeodesic(field, robot, *data, start, target));
            }
            return candidates;
        }
    }  // namespace planners
}  // namespace ompl_kef
