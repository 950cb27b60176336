/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_RIEMANNIAN_MALA_H
#define OMPL_KEF_NEURAL_RIEMANNIAN_MALA_H

#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Random.h>

#include <memory>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief Geometry-aware sampling of Sec. III-C of the KEF paper: the Metropolis-adjusted Langevin
            algorithm on the Riemannian manifold (M(q), Girolami and Calderhead) whose target density on the
            joint box is rho(q) proportional to sqrt(det M(q)) (Eq. (8) with a constant p). One step draws
            q' ~ N(mu(q, eps), eps^2 M^-1(q)) with the drift mu of Eq. (12) (natural gradient of
            L = log rho, Eq. (10), and the curvature terms of the Brownian motion, Eq. (11)), and accepts it
            with probability min{1, rho(q') N(q | mu(q'), eps^2 M^-1(q')) / (rho(q) N(q' | mu(q), eps^2 M^-1(q)))}
            (Eq. (13)); proposals outside the box are rejected (rho = 0 there). A continuous joint has no bound:
            the chain runs on the real line in it (rho is 2 pi-periodic there), and wrapped() maps its states
            into the joint's [lower, lower + 2 pi), where they follow rho.

            One sampler per thread: it owns a RobotData. */
        class RiemannianMala
        {
        public:
            /** \brief A sampler for \p robot with step size \p stepSize (eps).
                \throws ompl_kef::util::Exception unless eps is finite and positive. */
            RiemannianMala(robots::RobotModelConstPtr robot, double stepSize);

            /** \brief \p q with each continuous joint wrapped into [lower, lower + 2 pi) (a chain's state as a
                point of the joint box). */
            Eigen::VectorXd wrapped(const Eigen::VectorXd &q) const;

            /** \brief A chain's state with the quantities of q that the next step reuses. */
            struct Chain
            {
                /** \brief The current configuration. */
                Eigen::VectorXd q;
                /** \brief log rho(q) = 0.5 log det M(q). */
                double logDensity{0.0};
                /** \brief The drift mu(q, eps) of Eq. (12). */
                Eigen::VectorXd mean;
                /** \brief Lower Cholesky factor of M(q). */
                Eigen::MatrixXd choleskyL;
                /** \brief Accepted and proposed steps so far. */
                unsigned long accepted{0}, proposed{0};
            };

            /** \brief A chain started at \p q (inside the box). \throws ompl_kef::util::Exception when q is outside
                the robot's bounds or M(q) is not positive definite. */
            Chain start(const Eigen::Ref<const Eigen::VectorXd> &q);

            /** \brief One Metropolis-adjusted step of \p chain. \return whether the proposal was accepted. */
            bool step(Chain &chain, util::SplitMix64 &rng);

            /** \brief log rho(q) = 0.5 log det M(q), -infinity outside the box. */
            double logDensity(const Eigen::Ref<const Eigen::VectorXd> &q);

            /** \brief The step size eps. */
            double stepSize() const { return eps_; }

        private:
            /** \brief Fills logDensity, mean and choleskyL of \p c at c.q; false when M is not SPD. */
            bool evaluate(Chain &c);

            robots::RobotModelConstPtr robot_;
            std::unique_ptr<robots::RobotData> data_;
            double eps_;
            Chain proposal_;
        };
    }  // namespace neural
}  // namespace ompl_kef

#endif
