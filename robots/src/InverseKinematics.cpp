/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/InverseKinematics.h>
#include <ompl_kef/robots/KinematicTreeAlgorithms.h>
#include <ompl_kef/robots/PoseError.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_kef
{
    namespace robots
    {
        namespace
        {
            using Vector6d = Eigen::Matrix<double, 6, 1>;
            using Matrix6d = Eigen::Matrix<double, 6, 6>;
            using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

            /** Steps of the central differences of the Jacobian of a model that has no analytic one (rad or m). */
            constexpr double DIFFERENCE_STEP = 1e-6;
            /** A start stalls when its best error has not dropped by STALL_FACTOR in STALL_ITERATIONS iterations. */
            constexpr unsigned int STALL_ITERATIONS = 8;
            constexpr double STALL_FACTOR = 0.99;

            /** The frame of one link and its geometric Jacobian (linear rows on top, world frame) at a configuration;
                owns every buffer, so that evaluate() does not allocate. */
            class LinkKinematics
            {
            public:
                LinkKinematics(const RobotModel &model, RobotData &data, int link)
                    : model_(model),
                      data_(data),
                      link_(link),
                      tree_(dynamic_cast<const KinematicTree *>(&model)),
                      treeData_(dynamic_cast<KinematicTreeData *>(&data)),
                      qh_(model.dimension())
                {
                    J.resize(6, model.dimension());
                    if (treeData_ == nullptr)
                    {
                        tree_ = nullptr;
                    }
                }

                /** Fills R, p and J at \p q. */
                void evaluate(const Eigen::VectorXd &q)
                {
                    if (tree_ != nullptr)
                    {
                        computeForwardKinematics(*tree_, *treeData_, q);
                        R = treeData_->linkRotation[static_cast<std::size_t>(link_)];
                        p = treeData_->linkTranslation[static_cast<std::size_t>(link_)];
                        computeLinkJacobian(*tree_, *treeData_, link_, J);
                        return;
                    }
                    frame(q, R, p);
                    Eigen::Matrix3d Rplus, Rminus;
                    Eigen::Vector3d pplus, pminus;
                    for (Eigen::Index k = 0; k < q.size(); ++k)
                    {
                        qh_ = q;
                        qh_[k] = q[k] + DIFFERENCE_STEP;
                        frame(qh_, Rplus, pplus);
                        qh_[k] = q[k] - DIFFERENCE_STEP;
                        frame(qh_, Rminus, pminus);
                        J.col(k).head<3>() = (pplus - pminus) / (2.0 * DIFFERENCE_STEP);
                        J.col(k).tail<3>() = rotationVector(Rplus * Rminus.transpose()) / (2.0 * DIFFERENCE_STEP);
                    }
                }

                Eigen::Matrix3d R;
                Eigen::Vector3d p;
                Jacobian J;

            private:
                void frame(const Eigen::VectorXd &q, Eigen::Matrix3d &rotation, Eigen::Vector3d &position)
                {
                    const Eigen::Isometry3d &f = computeLinkFrames(model_, data_, q)[static_cast<std::size_t>(link_)];
                    rotation = f.linear();
                    position = f.translation();
                }

                const RobotModel &model_;
                RobotData &data_;
                int link_;
                const KinematicTree *tree_;
                KinematicTreeData *treeData_;
                Eigen::VectorXd qh_;
            };

            /** The error twist of the current frame to the target and the true errors, the Jacobian's angular rows
                made perpendicular to the free axis where there is one. */
            class TargetError
            {
            public:
                TargetError(const LinkPose &target, FreeAxis axis, bool positionOnly)
                    : targetRotation_(target.orientation.toRotationMatrix()),
                      targetPosition_(target.position),
                      axis_(freeAxisVector(axis)),
                      free_(axis != FreeAxis::NONE),
                      positionOnly_(positionOnly)
                {
                }

                /** Fills e, positionError and orientationError from \p link; projects link.J with a free axis and
                    zeroes its angular rows when only the position counts. */
                void evaluate(LinkKinematics &link)
                {
                    e.head<3>() = targetPosition_ - link.p;
                    positionError = e.head<3>().norm();
                    if (positionOnly_)
                    {
                        e.tail<3>().setZero();
                        orientationError = 0.0;
                        link.J.bottomRows<3>().setZero();
                        return;
                    }
                    if (!free_)
                    {
                        e.tail<3>() = rotationVector(targetRotation_ * link.R.transpose());
                        orientationError = e.tail<3>().norm();
                        return;
                    }
                    const Eigen::Vector3d u = link.R * axis_;
                    const Eigen::Vector3d v = targetRotation_ * axis_;
                    const Eigen::Vector3d c = u.cross(v);
                    const double s = c.norm();
                    orientationError = std::atan2(s, u.dot(v));
                    if (s > 1e-12)
                    {
                        e.tail<3>() = c * (orientationError / s);
                    }
                    else
                    {
                        e.tail<3>() = orientationError > 1.0 ? Eigen::Vector3d(u.unitOrthogonal() * orientationError)
                                                             : Eigen::Vector3d::Zero();
                    }
                    for (Eigen::Index k = 0; k < link.J.cols(); ++k)
                    {
                        auto w = link.J.col(k).tail<3>();
                        w -= u * u.dot(w);
                    }
                }

                Vector6d e{Vector6d::Zero()};
                double positionError{0.0};
                double orientationError{0.0};

            private:
                Eigen::Matrix3d targetRotation_;
                Eigen::Vector3d targetPosition_;
                Eigen::Vector3d axis_;
                bool free_;
                bool positionOnly_;
            };

            /** Moves \p q into the model's bounds: bounded joints clamped, continuous ones wrapped into their turn. */
            void boundConfiguration(const RobotModel &model, Eigen::VectorXd &q)
            {
                const Eigen::VectorXd &lo = model.lowerBounds();
                const Eigen::VectorXd &hi = model.upperBounds();
                for (Eigen::Index k = 0; k < q.size(); ++k)
                {
                    if (model.isContinuous(static_cast<unsigned int>(k)))
                    {
                        const double period = hi[k] - lo[k];
                        q[k] = lo[k] + (q[k] - lo[k]) - period * std::floor((q[k] - lo[k]) / period);
                    }
                    else
                    {
                        q[k] = std::min(std::max(q[k], lo[k]), hi[k]);
                    }
                }
            }

            void checkOptions(const IkOptions &o)
            {
                const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
                if (!positive(o.positionTolerance) || !positive(o.orientationTolerance))
                {
                    throw util::Exception("inverse kinematics options",
                                          "position tolerance " + std::to_string(o.positionTolerance) +
                                              " m and orientation tolerance " + std::to_string(o.orientationTolerance) +
                                              " rad; expected finite numbers > 0");
                }
                if (o.maxIterations == 0)
                {
                    throw util::Exception("inverse kinematics options", "maxIterations 0; expected at least 1");
                }
                if (!std::isfinite(o.damping) || o.damping < 0.0)
                {
                    throw util::Exception("inverse kinematics options",
                                          "damping " + std::to_string(o.damping) + "; expected a finite number >= 0");
                }
            }

            void checkProblem(const RobotModel &model, const RobotData &data, int link,
                              const Eigen::Ref<const Eigen::VectorXd> &start)
            {
                model.checkData(data);
                const std::string where = "robot '" + model.name() + "' inverse kinematics";
                const std::size_t links = model.linkNames().size();
                if (link < 0 || static_cast<std::size_t>(link) >= links)
                {
                    throw util::Exception(where, "link index " + std::to_string(link) +
                                                     " out of range; expected 0 to " +
                                                     std::to_string(static_cast<long>(links) - 1));
                }
                if (start.size() != static_cast<Eigen::Index>(model.dimension()) || !start.allFinite())
                {
                    throw util::Exception(where, "start configuration of " + std::to_string(start.size()) +
                                                     " entries; expected " + std::to_string(model.dimension()) +
                                                     " finite values");
                }
            }

            /** The Levenberg-Marquardt iterations of one start; keeps the best configuration of all starts. */
            class Solver
            {
            public:
                Solver(const RobotModel &model, RobotData &data, int link, const LinkPose &target,
                       const IkOptions &options)
                    : model_(model),
                      options_(options),
                      link_(model, data, link),
                      error_(target, options.freeAxis, options.positionOnly),
                      q_(model.dimension()),
                      previous_(model.dimension()),
                      step_(model.dimension())
                {
                }

                /** Iterates from \p start; returns true when solved. Keeps the best configuration in \p result. */
                bool run(const Eigen::VectorXd &start, IkResult &result)
                {
                    q_ = start;
                    boundConfiguration(model_, q_);
                    double attemptBest = std::numeric_limits<double>::infinity();
                    unsigned int sinceImprovement = 0;
                    for (unsigned int it = 0; it < options_.maxIterations; ++it)
                    {
                        link_.evaluate(q_);
                        error_.evaluate(link_);
                        ++result.iterations;
                        const double score = std::max(error_.positionError / options_.positionTolerance,
                                                      error_.orientationError / options_.orientationTolerance);
                        keepBest(score, result);
                        if (score <= 1.0)
                        {
                            return true;
                        }
                        sinceImprovement = score < STALL_FACTOR * attemptBest ? 0 : sinceImprovement + 1;
                        attemptBest = std::min(attemptBest, score);
                        if (sinceImprovement >= STALL_ITERATIONS || !takeStep())
                        {
                            return false;
                        }
                    }
                    return false;
                }

            private:
                /** One damped step and the bounds; false when q does not move. */
                bool takeStep()
                {
                    const double lambda = 0.5 * error_.e.squaredNorm() + options_.damping;
                    A_.noalias() = link_.J * link_.J.transpose();
                    A_.diagonal().array() += lambda;
                    ldlt_.compute(A_);
                    y_ = ldlt_.solve(error_.e);
                    step_.noalias() = link_.J.transpose() * y_;
                    previous_ = q_;
                    q_ += step_;
                    boundConfiguration(model_, q_);
                    return (q_ - previous_).lpNorm<Eigen::Infinity>() > 1e-14;
                }

                void keepBest(double score, IkResult &result)
                {
                    if (score < bestScore_)
                    {
                        bestScore_ = score;
                        result.q = q_;
                        result.positionError = error_.positionError;
                        result.orientationError = error_.orientationError;
                    }
                }

                const RobotModel &model_;
                const IkOptions &options_;
                LinkKinematics link_;
                TargetError error_;
                Eigen::VectorXd q_, previous_, step_;
                Matrix6d A_;
                Vector6d y_;
                Eigen::LDLT<Matrix6d> ldlt_;
                double bestScore_{std::numeric_limits<double>::infinity()};
            };
        }  // namespace

        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, int link, const LinkPose &target,
                                        const Eigen::Ref<const Eigen::VectorXd> &start, const IkOptions &options,
                                        std::mt19937_64 &rng)
        {
            checkOptions(options);
            checkProblem(model, data, link, start);
            const LinkPose goal = makeLinkPose(target.position, target.orientation, "inverse kinematics target");
            Solver solver(model, data, link, goal, options);
            IkResult result;
            // Until a start gives a finite error: the bounded start, at an infinite error (a NaN error is never kept).
            result.q = start;
            boundConfiguration(model, result.q);
            result.positionError = result.orientationError = std::numeric_limits<double>::infinity();
            Eigen::VectorXd from = start;
            for (;;)
            {
                if (solver.run(from, result))
                {
                    result.solved = true;
                    return result;
                }
                if (result.restarts >= options.maxRestarts)
                {
                    return result;
                }
                ++result.restarts;
                from = util::uniformInBox(rng, model.lowerBounds(), model.upperBounds());
            }
        }

        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, int link, const LinkPose &target,
                                        const IkOptions &options, std::mt19937_64 &rng)
        {
            const Eigen::VectorXd start = util::uniformInBox(rng, model.lowerBounds(), model.upperBounds());
            return solveInverseKinematics(model, data, link, target, start, options, rng);
        }

        IkResult solveInverseKinematics(const RobotModel &model, RobotData &data, const std::string &link,
                                        const LinkPose &target, const IkOptions &options, std::mt19937_64 &rng)
        {
            return solveInverseKinematics(model, data, linkIndexOrThrow(model, link), target, options, rng);
        }
    }  // namespace robots
}  // namespace ompl_kef
