/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_NEURAL_ENERGY_FIELD_H
#define OMPL_KEF_NEURAL_NEURAL_ENERGY_FIELD_H

#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/neural/EikonalNetwork.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/PerThread.h>

#include <string>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief The neural Riemannian eikonal solution of Eq. (6) of the KEF paper:
            U(q1, q2) = |q1 - q2|_A * c * (sigma(u(q1, q2)) + sigma(u(q2, q1))) / 2,
            with u an EikonalNetwork on the features of both configurations, sigma the softplus and c a fixed
            output scale (the robot's typical metric speed, so that the network's output is of order one).
            Symmetric by construction and U(q, q) = 0.

            The pair distance |q1 - q2|_A is the paper's Euclidean one (A = I), a constant metric A (a mean mass
            matrix), or the robot's own metric at the midpoint, |q1 - q2|_{M((q1 + q2) / 2)} (the robot
            constructor): only that last one knows a robot.

            The domain is the joint box [lower, upper] of the robot it was trained for (a margin of 1e-9 of
            each range is accepted); U is +infinity outside it and for non-finite input. Queries are const,
            allocation-free (stack workspace; the midpoint metric's robot workspace is made once per thread) and
            thread-safe. */
        class NeuralEnergyField : public field::PairwiseEnergyField
        {
        public:
            /** \brief A field of \p network for robot \p robotName on the box [lower, upper].
                \param[in] normMetric the constant SPD matrix A of the pair distance |q1 - q2|_A =
                    sqrt((q1 - q2)^T A (q1 - q2)) that multiplies the network's output in Eq. (6); empty (the
                    default) is the identity, the paper's Euclidean |q1 - q2|. A mean mass matrix makes the
                    network's output nearly constant on an anisotropic robot.
                \throws ompl_kef::util::Exception when sizes disagree with the network, a bound is not finite or
                lower >= upper, \p outputScale is not finite and positive, \p normMetric is not a
                symmetric positive definite n x n matrix, or the environment variable OMPL_KEF_KERNELS names
                query kernels that are unknown or that the CPU lacks (queries themselves never throw). */
            NeuralEnergyField(std::string robotName, Eigen::VectorXd lower, Eigen::VectorXd upper,
                              EikonalNetwork network, double outputScale, Eigen::MatrixXd normMetric = {});

            /** \brief A field whose pair distance is the straight segment's length at its midpoint,
                |q1 - q2|_{M(m)} = sqrt((q1 - q2)^T M(m) (q1 - q2)) with m = (q1 + q2) / 2 and M the mass matrix of
                \p metricRobot (not in the paper). As q2 -> q1 it tends to the local metric |dq|_{M(q1)}, which a
                constant A cannot give on a robot whose metric is anisotropic and varies: with S = 1 this U
                already solves the eikonal equation near the diagonal, and the network only corrects the long
                pairs. Each query runs one O(n) kinetic-energy pass of the robot at m (T = 1/2 d^T M(m) d, M(m) d
                and dT/dq, robots::computeKineticEnergyDerivatives()) on a per-thread workspace of the robot. \p
               metricRobot is the robot the field was trained for. \throws ompl_kef::util::Exception as the constructor
               above, or when \p metricRobot is null or its dimension is not the network's. */
            NeuralEnergyField(std::string robotName, Eigen::VectorXd lower, Eigen::VectorXd upper,
                              EikonalNetwork network, double outputScale, robots::RobotModelConstPtr metricRobot);

            /** \brief Name of the robot the field belongs to (stored in model files). */
            const std::string &robotName() const { return robotName_; }
            /** \brief Lower corner of the domain. */
            const Eigen::VectorXd &lowerBounds() const { return lower_; }
            /** \brief Upper corner of the domain. */
            const Eigen::VectorXd &upperBounds() const { return upper_; }
            /** \brief The output scale c of U. */
            double outputScale() const { return outputScale_; }
            /** \brief The matrix A of the pair distance |q1 - q2|_A (the identity unless set). */
            const Eigen::MatrixXd &normMetric() const { return normMetric_; }
            /** \brief Whether A is the identity (the paper's Euclidean pair distance) and no robot metric is used. */
            bool euclideanNorm() const { return euclidean_ && !midpointMetric(); }
            /** \brief Whether the pair distance is |q1 - q2|_{M((q1 + q2) / 2)} (the robot constructor). */
            bool midpointMetric() const { return metricRobot_ != nullptr; }
            /** \brief The robot of the midpoint pair distance (null for a constant A). */
            const robots::RobotModelConstPtr &metricRobot() const { return metricRobot_; }
            /** \brief The pair distance r(a, b) (|a - b|_A or |a - b|_{M((a + b) / 2)}) and, when \p dirA (\p dirB)
                is not null, its gradient with respect to a (b); zero at a == b. For a constant A the two
                gradients are A (a - b) / r and its negative; the midpoint distance adds
                (d^T dM/dq_k d) / (4 r) to both, d = a - b. Thread-safe. */
            double pairDistance(const double *a, const double *b, double *dirA, double *dirB = nullptr) const;
            /** \brief The network u_theta. */
            const EikonalNetwork &network() const { return network_; }
            /** \brief Replaces the network's parameters (training). Not thread-safe against queries. */
            void setParameters(const Eigen::VectorXd &theta) { network_.setParameters(theta); }

            unsigned int dimension() const override { return network_.architecture().joints; }

            /** \brief U(q1, q2), Eq. (6); +infinity outside the domain. */
            double value(const Eigen::Ref<const Eigen::VectorXd> &q1,
                         const Eigen::Ref<const Eigen::VectorXd> &q2) const override;

            /** \brief grad_{q1} U(q1, q2). At q1 == q2 (where U has a cone point) the gradient is zero. */
            bool gradient(const Eigen::Ref<const Eigen::VectorXd> &q1, const Eigen::Ref<const Eigen::VectorXd> &q2,
                          Eigen::Ref<Eigen::VectorXd> gradient) const override;

            /** \brief U(q1, q2) and grad_{q1} U into \p grad1 in one pass (the planners' and the gradient flow's
                query). \return U, +infinity (gradient unspecified) outside the domain. Allocation-free. */
            double valueAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                    const Eigen::Ref<const Eigen::VectorXd> &q2,
                                    Eigen::Ref<Eigen::VectorXd> grad1) const;

            /** \brief U(q1, q2) with grad_{q1} U into \p grad1 and grad_{q2} U into \p grad2.
                \return U, +infinity (gradients unspecified) outside the domain. */
            double evaluate(const Eigen::Ref<const Eigen::VectorXd> &q1, const Eigen::Ref<const Eigen::VectorXd> &q2,
                            Eigen::Ref<Eigen::VectorXd> grad1, Eigen::Ref<Eigen::VectorXd> grad2) const;

            /** \brief Batched U: column k of \p q1 and \p q2 (n x m) gives \p values[k]. Allocation-free. */
            void valueBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                            Eigen::Ref<Eigen::VectorXd> values) const;

            /** \brief Batched U and grad_{q1} U (column k of \p grad1). Allocation-free. */
            void gradientBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                               Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> grad1) const;

            /** \brief Workspace of the matrix-product batched queries below; one per thread. */
            using BatchWorkspace = EikonalNetwork::BatchWorkspace;

            /** \brief A workspace for batches processed \p pairs at a time. */
            BatchWorkspace createBatchWorkspace(Eigen::Index pairs = 64) const;

            /** \brief Batched U through matrix products (much faster than single queries on wide networks):
                column k of \p q1, \p q2 gives \p values[k]; +infinity outside the domain. */
            void valueBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                            Eigen::Ref<Eigen::VectorXd> values, BatchWorkspace &workspace) const;

            /** \brief Batched U and grad_{q1} U through matrix products; +infinity for every pair when \p grad1 is
                not n x (at least m). */
            void gradientBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                               Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> grad1,
                               BatchWorkspace &workspace) const;

            /** \brief Whether q has dimension() finite entries inside the domain. */
            bool inDomain(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief The input features of one configuration (architecture().featuresPerConfiguration()
                entries): (q - centre) / half-range, and sin q, cos q when enabled (by std::sin and std::cos: the
                features the training sees; the queries compute sin and cos by their vectorised kernel, within an
                ulp of these, which keeps a trained model's bits independent of the query code). */
            void features(const double *q, double *f) const;

            /** \brief Feature tangent: f_dot = (d features / d q) * \p w. */
            void featureJacobianTimes(const double *q, const double *w, double *fDot) const;

            /** \brief Pull-back of a feature gradient: \p qBar = (d features / d q)^T * \p fBar (overwritten). */
            void featureJacobianTransposeTimes(const double *q, const double *fBar, double *qBar) const;

        private:
            /** \brief U and optionally the gradients (null pointers skip them); assumes inDomain(a), inDomain(b). */
            double evaluateRaw(const double *a, const double *b, double *gradA, double *gradB) const;

            /** \brief U and the gradients from u(a, b) = u1, u(b, a) = u2 and their input gradients g1, g2; \p fa,
                \p fb are the features of a and b. */
            double combine(const double *a, const double *b, const double *fa, const double *fb, double u1, double u2,
                           const double *g1, const double *g2, double *gradA, double *gradB) const;

            /** \brief The queries' features of a (at \p x) and b (at \p x + featuresPerConfiguration()): those of
                features(), sin and cos of both configurations by one call of the vectorised kernel, so that a
                pair gets the same bits alone or in a batch. */
            void pairFeatures(const double *a, const double *b, double *x) const;

            /** \brief featureJacobianTransposeTimes() at the configuration whose features are \p f (no sin, cos). */
            void pullBackFeatures(const double *f, const double *fBar, double *qBar) const;

            /** \brief The shared batched pass. */
            void batch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                       Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> *grad1,
                       BatchWorkspace &ws) const;

            std::string robotName_;
            Eigen::VectorXd lower_;
            Eigen::VectorXd upper_;
            Eigen::VectorXd centre_;
            Eigen::VectorXd halfRange_;
            EikonalNetwork network_;
            double outputScale_;
            Eigen::MatrixXd normMetric_;
            bool euclidean_{true};
            robots::RobotModelConstPtr metricRobot_;
            std::shared_ptr<util::PerThread<robots::RobotData>> robotData_;
        };

        /** \brief Softplus sigma(u) = log(1 + exp(u)) of Eq. (6) (beta = 1), computed without overflow. */
        double softplus(double u);
        /** \brief sigma'(u), the logistic function. */
        double softplusDerivative(double u);
    }  // namespace neural
}  // namespace ompl_kef

#endif
