/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/EikonalTrainer.h>
#include <ompl_kef/robots/DiscreteGeodesic.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "TrainingThreads.h"

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            /** Anchors are taken every STRIDE-th point of a geodesic's path. */
            constexpr unsigned int STRIDE = 8;
            /** Columns reserved per geodesic: the end pair, then both families. */
            constexpr unsigned int PER_GEODESIC = 1 + 2 * (64 / STRIDE - 1);

            /** \throws ompl_kef::util::Exception unless \p margin >= 0 and every joint has finite bounds more than
               twice the margin apart. */
            void checkAnchorBox(const robots::RobotModel &robot, double margin)
            {
                if (!(margin >= 0.0))
                {
                    throw util::Exception("distance anchors", "expected a non-negative margin");
                }
                const unsigned int n = robot.dimension();
                const Eigen::VectorXd &lower = robot.lowerBounds(), &upper = robot.upperBounds();
                for (unsigned int i = 0; i < n; ++i)
                {
                    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || !(upper[i] - lower[i] > 2.0 * margin))
                    {
                        throw util::Exception("distance anchors",
                                              "joint " + std::to_string(i) + " of robot '" + robot.name() +
                                                  "': expected finite bounds more than twice the margin " +
                                                  std::to_string(margin) + " apart");
                    }
                }
            }

            /** The geodesics' end points, uniform in the box shrunk by \p margin, all drawn from one generator in
                order (from, then to, joint by joint) so that the parallel part is deterministic. */
            void drawEndPoints(const robots::RobotModel &robot, unsigned int geodesics, double margin,
                               std::uint64_t seed, std::vector<Eigen::VectorXd> &from, std::vector<Eigen::VectorXd> &to)
            {
                const unsigned int n = robot.dimension();
                const Eigen::VectorXd &lower = robot.lowerBounds(), &upper = robot.upperBounds();
                util::SplitMix64 rng(seed);
                from.assign(geodesics, Eigen::VectorXd(n));
                to.assign(geodesics, Eigen::VectorXd(n));
                for (unsigned int g = 0; g < geodesics; ++g)
                {
                    for (unsigned int i = 0; i < n; ++i)
                    {
                        from[g][i] = lower[i] + margin + rng.uniform() * (upper[i] - lower[i] - 2.0 * margin);
                        to[g][i] = lower[i] + margin + rng.uniform() * (upper[i] - lower[i] - 2.0 * margin);
                    }
                }
            }

            /** PER_GEODESIC empty columns per geodesic: distance -1 and gradient NaN until filled. */
            DistanceAnchors emptyAnchors(unsigned int n, unsigned int geodesics)
            {
                DistanceAnchors anchors;
                anchors.q1.resize(n, static_cast<Eigen::Index>(geodesics) * PER_GEODESIC);
                anchors.q2.resizeLike(anchors.q1);
                anchors.distance = Eigen::VectorXd::Constant(anchors.q1.cols(), -1.0);
                anchors.gradient1 = Eigen::MatrixXd::Constant(n, anchors.q1.cols(), std::nan(""));
                return anchors;
            }

            /** Writes the anchors of one geodesic's path into its own columns [col, end) of the anchors. */
            class GeodesicColumns
            {
            public:
                GeodesicColumns(const robots::RobotModel &robot, robots::RobotData &data, const robots::JointPath &path,
                                const std::vector<double> &arc, unsigned int g, DistanceAnchors &anchors)
                    : robot_(robot),
                      data_(data),
                      path_(path),
                      arc_(arc),
                      anchors_(anchors),
                      col_(static_cast<Eigen::Index>(g) * PER_GEODESIC),
                      end_(static_cast<Eigen::Index>(g + 1) * PER_GEODESIC)
                {
                }

                /** The anchor from path[i] to path[j], if i < j and a column is left. */
                void add(std::size_t i, std::size_t j)
                {
                    if (col_ < end_ && i < j)
                    {
                        anchors_.q1.col(col_) = path_[i];
                        anchors_.q2.col(col_) = path_[j];
                        anchors_.distance[col_] = arc_[j] - arc_[i];
                        // The direction at path[i] towards path[j]: central difference inside, forward at the start.
                        const Eigen::VectorXd t = path_[i + 1] - path_[i > 0 ? i - 1 : i];
                        const Eigen::MatrixXd &M = robots::computeMassMatrix(robot_, data_, path_[i]);
                        const Eigen::VectorXd Mt = M * t;
                        const double speed = std::sqrt(t.dot(Mt));
                        if (speed > 0.0)
                        {
                            anchors_.gradient1.col(col_) = -Mt / speed;
                        }
                        ++col_;
                    }
                }

            private:
                const robots::RobotModel &robot_;
                robots::RobotData &data_;
                const robots::JointPath &path_;
                const std::vector<double> &arc_;
                DistanceAnchors &anchors_;
                Eigen::Index col_;
                const Eigen::Index end_;
            };

            /** The discrete geodesic of pair \p g and its anchors, into the pair's columns. */
            void addGeodesicAnchors(const robots::RobotModel &robot, const Eigen::VectorXd &from,
                                    const Eigen::VectorXd &to, unsigned int g, DistanceAnchors &anchors)
            {
                robots::DiscreteGeodesicOptions o;
                const robots::DiscreteGeodesicResult r = robots::minimizeDiscreteGeodesic(robot, {from, to}, o);
                auto data = robot.createData();
                const robots::JointPath &path = r.path;
                std::vector<double> arc(path.size(), 0.0);
                for (std::size_t k = 1; k < path.size(); ++k)
                {
                    arc[k] = arc[k - 1] + robots::segmentMetricLength(robot, *data, path[k - 1], path[k], o.quadrature);
                }
                const double total = arc.back();
                GeodesicColumns columns(robot, *data, path, arc, g, anchors);
                columns.add(0, path.size() - 1);
                if (std::isfinite(total))
                {
                    for (std::size_t k = STRIDE; k + 1 < path.size(); k += STRIDE)
                    {
                        columns.add(0, k);
                        columns.add(k, path.size() - 1);
                    }
                }
            }

            /** Keeps the filled columns (finite positive distance), in order. */
            void keepFilledColumns(DistanceAnchors &anchors)
            {
                Eigen::Index kept = 0;
                for (Eigen::Index c = 0; c < anchors.distance.size(); ++c)
                {
                    if (anchors.distance[c] > 0.0 && std::isfinite(anchors.distance[c]))
                    {
                        anchors.q1.col(kept) = anchors.q1.col(c);
                        anchors.q2.col(kept) = anchors.q2.col(c);
                        anchors.distance[kept] = anchors.distance[c];
                        anchors.gradient1.col(kept) = anchors.gradient1.col(c);
                        ++kept;
                    }
                }
                anchors.q1.conservativeResize(Eigen::NoChange, kept);
                anchors.q2.conservativeResize(Eigen::NoChange, kept);
                anchors.distance.conservativeResize(kept);
                anchors.gradient1.conservativeResize(Eigen::NoChange, kept);
            }
        }  // namespace

        DistanceAnchors geodesicAnchors(const robots::RobotModel &robot, unsigned int geodesics, double margin,
                                        std::uint64_t seed, unsigned int threads,
                                        const std::function<void(unsigned int)> &progress)
        {
            checkAnchorBox(robot, margin);
            std::vector<Eigen::VectorXd> from, to;
            drawEndPoints(robot, geodesics, margin, seed, from, to);
            DistanceAnchors anchors = emptyAnchors(robot.dimension(), geodesics);
            threads = training::resolveThreads(threads);
            std::atomic<unsigned int> done{0};
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
            for (int g = 0; g < static_cast<int>(geodesics); ++g)
            {
                if (progress && training::isCallingThread())
                {
                    progress(done.load());  // the calling thread only: the callback need not be thread-safe
                }
                addGeodesicAnchors(robot, from[g], to[g], static_cast<unsigned int>(g), anchors);
                ++done;
            }
            if (progress)
            {
                progress(geodesics);
            }
            keepFilledColumns(anchors);
            return anchors;
        }
    }  // namespace neural
}  // namespace ompl_kef
