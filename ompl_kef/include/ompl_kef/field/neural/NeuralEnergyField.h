/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_NEURAL_NEURAL_ENERGY_FIELD_H
#define OMPL_KEF_FIELD_NEURAL_NEURAL_ENERGY_FIELD_H

#include <ompl_kef/field/KineticEnergyField.h>
#include <ompl_kef/field/neural/EikonalNetwork.h>

#include <string>

namespace ompl_kef
{
    namespace field
    {
        /** \brief The neural Riemannian eikonal solution of Eq. (6) of the KEF paper:
            U(q1, q2) = |q1 - q2|_A * c * (sigma(u(q1, q2)) + sigma(u(q2, q1))) / 2,
            with u an EikonalNetwork on the features of both configurations, sigma the softplus and c a fixed
            output scale (the robot's typical metric speed, so that the network's output is of order one).
            Symmetric by construction and U(q, q) = 0.

            The domain is the joint box [lower, upper] of the robot it was trained for (a margin of 1e-9 of
            each range is accepted); U is +infinity outside it and for non-finite input. Queries are const,
            allocation-free (stack workspace) and thread-safe. Dimension-generic: nothing here knows a robot. */
        class NeuralEnergyField : public PairwiseEnergyField
        {
        public:
            /** \brief A field of \p network for robot \p robotName on the box [lower, upper].
                \param[in] normMetric the constant SPD matrix A of the pair distance |q1 - q2|_A =
                    sqrt((q1 - q2)^T A (q1 - q2)) that multiplies the network's output in Eq. (6); empty (the
                    default) is the identity, the paper's Euclidean |q1 - q2|. A mean mass matrix makes the
                    network's output nearly constant on an anisotropic robot.
                \throws ompl_kef::Exception when sizes disagree with the network, a bound is not finite or
                lower >= upper, \p outputScale is not finite and positive, or \p normMetric is not a
                symmetric positive definite n x n matrix. */
            NeuralEnergyField(std::string robotName, Eigen::VectorXd lower, Eigen::VectorXd upper,
                              EikonalNetwork network, double outputScale, Eigen::MatrixXd normMetric = {});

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
            /** \brief Whether A is the identity (the paper's Euclidean pair distance). */
            bool euclideanNorm() const { return euclidean_; }
            /** \brief |a - b|_A and, when \p dir is not null, A (a - b) / |a - b|_A (zero at a == b): the
                derivative of the distance with respect to a. */
            double pairDistance(const double *a, const double *b, double *dir) const;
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

            /** \brief Batched U and grad_{q1} U through matrix products. */
            void gradientBatch(const Eigen::Ref<const Eigen::MatrixXd> &q1, const Eigen::Ref<const Eigen::MatrixXd> &q2,
                               Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> grad1,
                               BatchWorkspace &workspace) const;

            /** \brief Whether q has dimension() finite entries inside the domain. */
            bool inDomain(const Eigen::Ref<const Eigen::VectorXd> &q) const;

            /** \brief The input features of one configuration (architecture().featuresPerConfiguration()
                entries): (q - centre) / half-range, and sin q, cos q when enabled. */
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
        };

        /** \brief Softplus sigma(u) = log(1 + exp(u)) of Eq. (6) (beta = 1), computed without overflow. */
        double softplus(double u);
        /** \brief sigma'(u), the logistic function. */
        double softplusDerivative(double u);
    }  // namespace field
}  // namespace ompl_kef

#endif
