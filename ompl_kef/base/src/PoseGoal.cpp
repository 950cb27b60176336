/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/PoseGoal.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace base
    {
        namespace
        {
            JointStateMapPtr checkedMap(const ompl::base::SpaceInformationPtr &si,
                                        const robots::RobotModelConstPtr &robot, JointStateMapPtr map)
            {
                if (!robot)
                {
                    throw util::Exception("PoseGoal", "null robot model; expected a robot");
                }
                if (!map)
                {
                    map = defaultJointStateMap(si->getStateSpace(), *robot);
                }
                if (!map->canWriteStates() || map->dimension() != robot->dimension())
                {
                    throw util::Exception("PoseGoal",
                                          "joint state map of dimension " + std::to_string(map->dimension()) +
                                              (map->canWriteStates() ? "" : " that cannot write states") +
                                              "; expected one that writes the " + std::to_string(robot->dimension()) +
                                              " joints of robot '" + robot->name() + "'");
                }
                return map;
            }

            const PoseGoalOptions &checkedOptions(const PoseGoalOptions &o)
            {
                if (o.maxSamples == 0 || o.maxSolves == 0)
                {
                    throw util::Exception("PoseGoal", "maxSamples " + std::to_string(o.maxSamples) + ", maxSolves " +
                                                          std::to_string(o.maxSolves) + "; expected both >= 1");
                }
                return o;
            }
        }  // namespace

        PoseGoal::PoseGoal(const ompl::base::SpaceInformationPtr &si, robots::RobotModelConstPtr robot,
                           const PoseTarget &target, const PoseGoalOptions &options, JointStateMapPtr map,
                           bool autoStart)
            // The base's thread would call sampleState() before the members exist: it is started below.
            : ompl::base::GoalLazySamples(
                  si, [this](const ompl::base::GoalLazySamples *, ompl::base::State *st) { return sampleState(st); },
                  false),
              robot_(std::move(robot)),
              map_(checkedMap(si, robot_, std::move(map))),
              target_(target),
              options_(checkedOptions(options)),
              workspaces_(
                  [model = robot_]()
                  {
                      auto w = std::make_unique<Workspace>();
                      w->data = model->createData();
                      w->q.resize(model->dimension());
                      return w;
                  }),
              sampled_(robot_->dimension())
        {
            scratch_ = si_->allocState();
            if (!map_->jointsAreWholeState())
            {
                restSampler_ = si_->allocStateSampler();
            }
            auto valid = [this](const Eigen::VectorXd &q)
            {
                map_->fromJoints(q, scratch_);
                return si_->isValid(scratch_);
            };
            sampler_ = std::make_unique<PoseIkSampler>(robot_, target_, valid, options_.seed);
            target_ = sampler_->target();  // the pose as normalised
            setThreshold(target_.ik.positionTolerance +
                         (target_.ik.positionOnly ? 0.0 : target_.ik.orientationTolerance));
            if (autoStart)
            {
                startSampling();
            }
        }

        PoseGoal::~PoseGoal()
        {
            stopSampling();
            si_->freeState(scratch_);
        }

        bool PoseGoal::sampleState(ompl::base::State *st)
        {
            if (getStateCount() >= options_.maxSamples)
            {
                return false;
            }
            while (isSampling() && sampler_->solves() < options_.maxSolves)
            {
                if (sampler_->sample(sampled_, 1))
                {
                    if (restSampler_)
                    {
                        restSampler_->sampleUniform(st);
                    }
                    map_->fromJoints(sampled_, st);
                    return true;
                }
            }
            return false;
        }

        robots::PoseError PoseGoal::poseError(const ompl::base::State *st) const
        {
            Workspace &w = workspaces_.local();
            map_->toJoints(st, w.q);
            return poseTargetError(*robot_, *w.data, target_, w.q);
        }

        double PoseGoal::distanceGoal(const ompl::base::State *st) const
        {
            const robots::PoseError e = poseError(st);
            return e.position + e.orientation;
        }

        bool PoseGoal::isSatisfied(const ompl::base::State *st, double *distance) const
        {
            const robots::PoseError e = poseError(st);
            if (distance != nullptr)
            {
                *distance = e.position + e.orientation;
            }
            return withinPoseTolerances(e, target_);
        }

        void PoseGoal::addConfiguration(const Eigen::VectorXd &q)
        {
            if (q.size() != static_cast<Eigen::Index>(robot_->dimension()))
            {
                throw util::Exception(
                    "PoseGoal configuration",
                    "has " + std::to_string(q.size()) + " entries; expected " + std::to_string(robot_->dimension()));
            }
            ompl::base::State *st = si_->allocState();
            if (!map_->jointsAreWholeState())
            {
                si_->allocStateSampler()->sampleUniform(st);
            }
            map_->fromJoints(q, st);
            addState(st);
            si_->freeState(st);
        }
    }  // namespace base
}  // namespace ompl_kef
