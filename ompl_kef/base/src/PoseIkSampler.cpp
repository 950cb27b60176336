/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/base/PoseIkSampler.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <limits>

namespace ompl_kef
{
    namespace base
    {
        robots::PoseError poseTargetError(const robots::RobotModel &model, robots::RobotData &data,
                                          const PoseTarget &target, const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            const robots::LinkPose pose = robots::computeLinkPose(model, data, target.link, q);
            if (target.ik.positionOnly)
            {
                return robots::PoseError{(pose.position - target.pose.position).norm(), 0.0};
            }
            return robots::computePoseError(pose, target.pose, target.ik.freeAxis);
        }

        bool withinPoseTolerances(const robots::PoseError &error, const PoseTarget &target)
        {
            return error.position <= target.ik.positionTolerance &&
                   (target.ik.positionOnly || error.orientation <= target.ik.orientationTolerance);
        }

        PoseIkSampler::PoseIkSampler(robots::RobotModelConstPtr robot, PoseTarget target, Validity validity,
                                     std::uint64_t seed)
            : robot_(std::move(robot)),
              target_(std::move(target)),
              validity_(std::move(validity)),
              rng_(seed),
              closestScore_(std::numeric_limits<double>::infinity())
        {
            if (!robot_)
            {
                throw util::Exception("pose target", "null robot model; expected a robot");
            }
            data_ = robot_->createData();
            target_.pose = robots::makeLinkPose(target_.pose.position, target_.pose.orientation, "pose target");
            // One iteration from the lower bounds, without restarts: the solver's own checks of the link, the
            // pose and the options, made here rather than in the first sample (which may run in a goal thread).
            robots::IkOptions check = target_.ik;
            check.maxRestarts = 0;
            check.maxIterations = check.maxIterations == 0 ? 0 : 1;
            std::mt19937_64 unused(0);
            robots::solveInverseKinematics(*robot_, *data_, target_.link, target_.pose, robot_->lowerBounds(), check,
                                           unused);
        }

        void PoseIkSampler::keepClosest(const robots::IkResult &r)
        {
            const double orientation = target_.ik.positionOnly ? 0.0 : r.orientationError;
            const double score =
                std::max(r.positionError / target_.ik.positionTolerance, orientation / target_.ik.orientationTolerance);
            // The first result is kept whatever its score (an error may be infinite), later ones when closer.
            if (closest_.q.size() == 0 || score < closestScore_)
            {
                closestScore_ = score;
                closest_ = r;
            }
        }

        bool PoseIkSampler::sample(Eigen::VectorXd &q, unsigned int solves)
        {
            for (unsigned int k = 0; k < solves; ++k)
            {
                ++solves_;
                const robots::IkResult r =
                    robots::solveInverseKinematics(*robot_, *data_, target_.link, target_.pose, target_.ik, rng_);
                keepClosest(r);
                if (!r.solved)
                {
                    continue;
                }
                if (validity_ && !validity_(r.q))
                {
                    ++invalid_;
                    continue;
                }
                q = r.q;
                return true;
            }
            return false;
        }

        std::vector<Eigen::VectorXd> PoseIkSampler::distinctSamples(std::size_t count, unsigned int solves,
                                                                    unsigned int firstWithin)
        {
            std::vector<Eigen::VectorXd> found;
            Eigen::VectorXd q;
            const unsigned int last = solves_ + solves;
            if (count == 0 || !sample(q, std::min(solves, firstWithin)))
            {
                return found;
            }
            found.push_back(q);
            while (found.size() < count && solves_ < last && sample(q, last - solves_))
            {
                bool distinct = true;
                for (const Eigen::VectorXd &f : found)
                {
                    distinct = distinct && (f - q).lpNorm<Eigen::Infinity>() >= DISTINCT_SOLUTION;
                }
                if (distinct)
                {
                    found.push_back(q);
                }
            }
            return found;
        }
    }  // namespace base
}  // namespace ompl_kef
