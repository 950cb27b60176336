/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_kef/base/StateVector.h>
#include <ompl_kef/planners/CandidateRefinement.h>
#include <ompl_kef/planners/GeodesicRepair.h>
#include <ompl_kef/util/Checks.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <utility>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            void checkCandidateOptions(const CandidateRefinementOptions &o)
            {
                if (o.maxCandidates < 1)
                {
                    throw util::Exception("candidate refinement max candidates", "0; expected at least 1");
                }
                util::requirePositiveFinite(o.timeLimit, "candidate refinement time limit", "seconds > 0");
                util::requirePositiveFinite(o.minimumTime, "candidate refinement minimum time", "seconds > 0");
                if (o.resamplePoints < 2)
                {
                    throw util::Exception("candidate refinement resample points",
                                          std::to_string(o.resamplePoints) + "; expected at least 2");
                }
                if (!(o.screenShare > 0.0 && o.screenShare <= 1.0))
                {
                    throw util::Exception("candidate refinement screen share",
                                          std::to_string(o.screenShare) + "; expected (0, 1]");
                }
                util::requirePositiveFinite(o.distinctDistance, "candidate refinement distinct distance",
                                            "a finite value > 0");
            }

            void checkCandidatePath(const robots::JointPath &path, unsigned int dimension)
            {
                if (path.size() < 2)
                {
                    throw util::Exception("candidate path",
                                          "has " + std::to_string(path.size()) + " states; expected at least 2");
                }
                for (std::size_t k = 0; k < path.size(); ++k)
                {
                    if (path[k].size() != static_cast<Eigen::Index>(dimension) || !path[k].allFinite())
                    {
                        throw util::Exception("candidate path", "state " + std::to_string(k) + " has " +
                                                                    std::to_string(path[k].size()) +
                                                                    " entries or is not finite; expected " +
                                                                    std::to_string(dimension) + " finite joints");
                    }
                }
            }

            /** The largest joint-space distance between matching points of two resampled paths. */
            double largestMatchingDistance(const robots::JointPath &a, const robots::JointPath &b)
            {
                double largest = 0.0;
                for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
                {
                    largest = std::max(largest, (a[i] - b[i]).norm());
                }
                return largest;
            }
        }  // namespace

        std::string toString(CandidateSource source)
        {
            switch (source)
            {
                case CandidateSource::INTERMEDIATE:
                    return "intermediate";
                case CandidateSource::FINAL:
                    return "final";
                case CandidateSource::STRAIGHT_LINE:
                    return "straight line";
                case CandidateSource::FIELD_FLOW:
                    return "field flow";
                case CandidateSource::OTHER:
                    break;
            }
            return "other";
        }

        robots::JointPath resampleByArcLength(const robots::JointPath &path, unsigned int n)
        {
            if (path.empty() || n < 2)
            {
                throw util::Exception("resampleByArcLength", "needs a path of at least one point and n >= 2");
            }
            std::vector<double> along(path.size(), 0.0);
            for (std::size_t k = 1; k < path.size(); ++k)
            {
                along[k] = along[k - 1] + (path[k] - path[k - 1]).norm();
            }
            robots::JointPath out;
            out.reserve(n);
            std::size_t segment = 1;
            for (unsigned int i = 0; i < n; ++i)
            {
                const double s = along.back() * i / (n - 1);
                while (segment + 1 < path.size() && along[segment] < s)
                {
                    ++segment;
                }
                if (path.size() == 1)
                {
                    out.push_back(path.front());
                    continue;
                }
                const double span = along[segment] - along[segment - 1];
                const double t = span > 0.0 ? std::clamp((s - along[segment - 1]) / span, 0.0, 1.0) : 1.0;
                out.push_back(path[segment - 1] + t * (path[segment] - path[segment - 1]));
            }
            out.back() = path.back();
            return out;
        }

        CandidateRefinement::CandidateRefinement(ompl::base::SpaceInformationPtr si, robots::RobotModelConstPtr robot,
                                                 const CandidateRefinementOptions &options)
            : si_(std::move(si)), robot_(std::move(robot)), options_(options)
        {
            if (!si_ || !robot_)
            {
                throw util::Exception("CandidateRefinement",
                                      "needs a space information and a robot; got a null pointer");
            }
            if (si_->getStateDimension() != robot_->dimension() ||
                dynamic_cast<const ompl::base::RealVectorStateSpace *>(si_->getStateSpace().get()) == nullptr)
            {
                throw util::Exception("CandidateRefinement", "the state space has dimension " +
                                                                 std::to_string(si_->getStateDimension()) +
                                                                 "; expected a real-vector space of the " +
                                                                 std::to_string(robot_->dimension()) +
                                                                 " joints of robot '" + robot_->name() + "'");
            }
            checkCandidateOptions(options_);
            data_ = robot_->createData();
        }

        bool CandidateRefinement::distinctResampled(const robots::JointPath &a, const robots::JointPath &b) const
        {
            return largestMatchingDistance(a, b) > options_.distinctDistance;
        }

        bool CandidateRefinement::distinct(const robots::JointPath &a, const robots::JointPath &b) const
        {
            checkCandidatePath(a, robot_->dimension());
            checkCandidatePath(b, robot_->dimension());
            return distinctResampled(
                resampleByArcLength(robots::unwrapContinuousJoints(*robot_, a), options_.resamplePoints),
                resampleByArcLength(robots::unwrapContinuousJoints(*robot_, b), options_.resamplePoints));
        }

        std::size_t CandidateRefinement::nearestDuplicate(const robots::JointPath &resampled) const
        {
            std::size_t nearest = CandidateRefinementReport::npos;
            double nearestDistance = std::numeric_limits<double>::infinity();
            for (std::size_t c = 0; c < kept_.size(); ++c)
            {
                const double largest = largestMatchingDistance(resampled, kept_[c].resampled);
                if (largest <= options_.distinctDistance && largest < nearestDistance)
                {
                    nearest = c;
                    nearestDistance = largest;
                }
            }
            return nearest;
        }

        bool CandidateRefinement::addCandidate(const robots::JointPath &path, CandidateSource source,
                                               double metricLength)
        {
            checkCandidatePath(path, robot_->dimension());
            Candidate c;
            c.path = path;
            c.resampled = resampleByArcLength(robots::unwrapContinuousJoints(*robot_, path), options_.resamplePoints);
            c.report.source = source;
            c.report.offered = offered_++;
            c.report.final = source == CandidateSource::FINAL;
            c.report.initialMetricLength =
                std::isnan(metricLength) ? robots::pathMetricLength(*robot_, *data_, path) : metricLength;
            c.report.metricLength = c.report.initialMetricLength;

            const std::size_t twin = nearestDuplicate(c.resampled);
            if (twin != CandidateRefinementReport::npos)
            {
                ++merged_;
                Candidate &kept = kept_[twin];
                const bool final = kept.report.final || c.report.final;
                const bool cheaper = c.report.initialMetricLength < kept.report.initialMetricLength;
                if (cheaper)
                {
                    kept = std::move(c);
                }
                kept.report.final = final;  // the final solution's class, whichever path of it is kept
                return cheaper;
            }
            if (kept_.size() < options_.maxCandidates)
            {
                kept_.push_back(std::move(c));
                return true;
            }
            std::size_t worst = CandidateRefinementReport::npos;
            for (std::size_t k = 0; k < kept_.size(); ++k)
            {
                if (!kept_[k].report.final &&
                    (worst == CandidateRefinementReport::npos ||
                     kept_[k].report.initialMetricLength > kept_[worst].report.initialMetricLength))
                {
                    worst = k;
                }
            }
            if (worst == CandidateRefinementReport::npos ||
                (!c.report.final && !(c.report.initialMetricLength < kept_[worst].report.initialMetricLength)))
            {
                return false;
            }
            kept_[worst] = std::move(c);
            return true;
        }

        bool CandidateRefinement::addStraightLine(const Eigen::VectorXd &start, const Eigen::VectorXd &goal)
        {
            checkCandidatePath({start, goal}, robot_->dimension());
            ompl::base::ScopedState<> a(si_), b(si_);
            base::stateVector(a.get(), robot_->dimension()) = start;
            base::stateVector(b.get(), robot_->dimension()) = goal;
            const bool valid = si_->satisfiesBounds(a.get()) && si_->satisfiesBounds(b.get()) &&
                               si_->isValid(a.get()) && si_->isValid(b.get()) && si_->checkMotion(a.get(), b.get());
            return valid && addCandidate({start, goal}, CandidateSource::STRAIGHT_LINE);
        }

        bool CandidateRefinement::addFieldFlow(const field::PairwiseEnergyField &field, const Eigen::VectorXd &start,
                                               const Eigen::VectorXd &goal, double repairTime)
        {
            namespace ob = ompl::base;
            checkCandidatePath({start, goal}, robot_->dimension());
            std::vector<field::GeodesicPath> flows;
            try
            {
                flows = pairwiseFlowCandidates(field, *robot_, start, goal, true);
            }
            catch (const util::Exception &)
            {
                return false;  // no flow (a field of another dimension): no candidate
            }
            ob::ScopedState<> a(si_), b(si_);
            base::stateVector(a.get(), robot_->dimension()) = start;
            base::stateVector(b.get(), robot_->dimension()) = goal;
            ob::GoalState goalRegion(si_);
            goalRegion.setState(b);
            const FollowedGeodesic followed = followGeodesics(si_, *robot_, a.get(), goalRegion, flows,
                                                              ob::plannerNonTerminatingCondition(), true, repairTime);
            if (!followed.exact || !followed.path || followed.path->getStateCount() < 2)
            {
                return false;
            }
            return addCandidate(base::jointPath(*followed.path, robot_->dimension()), CandidateSource::FIELD_FLOW);
        }

        void CandidateRefinement::addFinalAndAlternatives(const robots::JointPath &path, const Eigen::VectorXd &start,
                                                          const Eigen::VectorXd &goal,
                                                          const field::PairwiseEnergyField *field)
        {
            addCandidate(path, CandidateSource::FINAL);
            addStraightLine(start, goal);
            if (field != nullptr)
            {
                addFieldFlow(*field, start, goal);
            }
        }

        std::vector<std::size_t> CandidateRefinement::refinementOrder() const
        {
            std::vector<std::size_t> order(kept_.size());
            std::iota(order.begin(), order.end(), 0);
            std::stable_sort(order.begin(), order.end(),
                             [this](std::size_t a, std::size_t b)
                             {
                                 const CandidateReport &x = kept_[a].report, &y = kept_[b].report;
                                 if (x.final != y.final)
                                 {
                                     return x.final;
                                 }
                                 return x.initialMetricLength < y.initialMetricLength;
                             });
            return order;
        }

        bool CandidateRefinement::refineOne(MetricPathRefiner &refiner, const Candidate &c, double share,
                                            CandidateReport &r, robots::JointPath &path) const
        {
            refiner.options().timeLimit = share;
            path = c.path;
            try
            {
                const MetricPathRefinerReport rr = refiner.refine(path);
                r.refined = true;
                r.initialMetricLength = rr.initialMetricLength;
                r.metricLength = rr.metricLength;
                r.refinement = rr;
                return true;
            }
            catch (const util::Exception &e)
            {
                r.error = e.what();
                return false;
            }
        }

        void CandidateRefinement::polish(double seconds, CandidateReport &r, robots::JointPath &path) const
        {
            MetricPathRefinerOptions o = options_.refiner;
            o.timeLimit = seconds;
            o.geodesic.segments = 0;  // the refined path's own points: no further subdivision
            o.geodesic.subdivisions = 0;
            MetricPathRefiner refiner(si_, robot_, o);
            robots::JointPath polished = path;
            try
            {
                const MetricPathRefinerReport rr = refiner.refine(polished);
                r.polished = true;
                r.refinement.time += rr.time;
                r.refinement.iterations += rr.iterations;
                r.refinement.shortcuts += rr.shortcuts;
                r.refinement.converged = rr.converged;
                if (rr.metricLength < r.metricLength)
                {
                    r.metricLength = r.refinement.metricLength = rr.metricLength;
                    r.refinement.euclideanLength = rr.euclideanLength;
                    r.refinement.points = rr.points;
                    path = std::move(polished);
                }
            }
            catch (const util::Exception &e)
            {
                r.error = e.what();  // the path stays the screened one
            }
        }

        CandidateRefinementReport CandidateRefinement::refine(robots::JointPath &best)
        {
            const auto start = Clock::now();
            const auto elapsed = [&start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
            CandidateRefinementReport report;
            report.offered = offered_;
            report.merged = merged_;
            const std::vector<std::size_t> order = refinementOrder();
            const double screen = order.size() > 1 ? options_.timeLimit * options_.screenShare : options_.timeLimit;
            const auto fit = static_cast<std::size_t>(std::floor(screen / options_.minimumTime));
            const std::size_t planned = std::min(order.size(), std::max<std::size_t>(1, fit));
            MetricPathRefiner refiner(si_, robot_, options_.refiner);
            robots::JointPath bestPath, path;
            for (std::size_t i = 0; i < order.size(); ++i)
            {
                report.candidates.push_back(kept_[order[i]].report);
                CandidateReport &r = report.candidates.back();
                const double share = i < planned ? (screen - elapsed()) / static_cast<double>(planned - i) : 0.0;
                if (!(share > 0.0) || (i > 0 && share < options_.minimumTime))
                {
                    r.error = "not refined: the time budget was spent";
                    continue;
                }
                if (!refineOne(refiner, kept_[order[i]], share, r, path))
                {
                    continue;
                }
                ++report.refinements;
                if (report.best == CandidateRefinementReport::npos ||
                    r.metricLength < report.candidates[report.best].metricLength)
                {
                    report.best = report.candidates.size() - 1;
                    bestPath = std::move(path);
                }
            }
            if (report.best != CandidateRefinementReport::npos)
            {
                const double left = options_.timeLimit - elapsed();
                if (order.size() > 1 && left >= options_.minimumTime)
                {
                    polish(left, report.candidates[report.best], bestPath);
                }
                best = std::move(bestPath);
                report.bestNotFinal = !report.candidates[report.best].final;
            }
            report.time = elapsed();
            return report;
        }

        void CandidateRefinement::clear()
        {
            kept_.clear();
            offered_ = 0;
            merged_ = 0;
        }
    }  // namespace planners
}  // namespace ompl_kef
