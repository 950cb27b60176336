/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/RiemannianMala.h>
#include <ompl_kef/robots/JointAngles.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace ompl_kef
{
    namespace neural
    {
        RiemannianMala::RiemannianMala(robots::RobotModelConstPtr robot, double stepSize)
            : robot_(std::move(robot)), eps_(stepSize)
        {
            if (!robot_)
            {
                throw util::Exception("Riemannian MALA", "no robot model");
            }
            if (!std::isfinite(eps_) || !(eps_ > 0.0))
            {
                throw util::Exception("Riemannian MALA step size", "expected a finite positive number");
            }
            data_ = robot_->createData();
        }

        bool RiemannianMala::evaluate(Chain &c)
        {
            const unsigned int n = robot_->dimension();
            const std::vector<Eigen::MatrixXd> &dM = robots::computeMassMatrixDerivatives(*robot_, *data_, c.q);
            const Eigen::MatrixXd &M = data_->M;
            Eigen::LLT<Eigen::MatrixXd> llt(M);
            if (llt.info() != Eigen::Success)
            {
                return false;
            }
            c.choleskyL = llt.matrixL();
            const Eigen::MatrixXd Minv = llt.solve(Eigen::MatrixXd::Identity(n, n));
            c.logDensity = c.choleskyL.diagonal().array().log().sum();  // 0.5 log det M
            // Eq. (12): mu_i = q_i + eps^2/2 (M^-1 grad L)_i - eps^2 sum_j (M^-1 dM_j M^-1)_ij
            //                 + eps^2/2 sum_j M^-1_ij tr(M^-1 dM_j), with grad_j L = 0.5 tr(M^-1 dM_j).
            Eigen::VectorXd traces(n);
            Eigen::VectorXd curvature = Eigen::VectorXd::Zero(n);
            for (unsigned int j = 0; j < n; ++j)
            {
                const Eigen::MatrixXd MinvdM = Minv * dM[j];
                traces[j] = MinvdM.trace();
                curvature += (MinvdM * Minv).col(j);
            }
            const Eigen::VectorXd gradL = 0.5 * traces;
            const double e2 = eps_ * eps_;
            c.mean = c.q + 0.5 * e2 * (Minv * gradL) - e2 * curvature + 0.5 * e2 * (Minv * traces);
            return c.mean.allFinite();
        }

        RiemannianMala::Chain RiemannianMala::start(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            if (!robot_->isWithinBounds(q))
            {
                throw util::Exception("Riemannian MALA start",
                                      "configuration outside the bounds of robot '" + robot_->name() + "'");
            }
            Chain c;
            c.q = q;
            if (!evaluate(c))
            {
                throw util::Exception("Riemannian MALA start", "the mass matrix is not positive definite there");
            }
            return c;
        }

        double RiemannianMala::logDensity(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            if (!robot_->isWithinBounds(q))
            {
                return -std::numeric_limits<double>::infinity();
            }
            Chain c;
            c.q = q;
            return evaluate(c) ? c.logDensity : -std::numeric_limits<double>::infinity();
        }

        namespace
        {
            /** log N(x | mean, eps^2 M^-1) up to the constant -n/2 log(2 pi) - n log eps, with M = L L^T:
                -|L^T (x - mean)|^2 / (2 eps^2) + log det L. */
            double logProposal(const Eigen::VectorXd &x, const Eigen::VectorXd &mean, const Eigen::MatrixXd &L,
                               double eps)
            {
                const Eigen::VectorXd d = L.transpose() * (x - mean);
                return -0.5 * d.squaredNorm() / (eps * eps) + L.diagonal().array().log().sum();
            }
        }  // namespace

        Eigen::VectorXd RiemannianMala::wrapped(const Eigen::VectorXd &q) const
        {
            Eigen::VectorXd out = q;
            for (unsigned int i = 0; i < robot_->dimension(); ++i)
            {
                if (robot_->isContinuous(i))
                {
                    out[i] = robots::wrapIntoPeriod(q[i], robot_->lowerBounds()[i]);
                }
            }
            return out;
        }

        bool RiemannianMala::step(Chain &chain, util::SplitMix64 &rng)
        {
            const unsigned int n = robot_->dimension();
            ++chain.proposed;
            Eigen::VectorXd z(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                z[i] = rng.normal();
            }
            // q' = mu + eps * L^-T z has covariance eps^2 (L L^T)^-1 = eps^2 M^-1.
            proposal_.q = chain.mean + eps_ * chain.choleskyL.transpose().triangularView<Eigen::Upper>().solve(z);
            const double u = rng.uniform();
            if (!robot_->isWithinBounds(proposal_.q) || !evaluate(proposal_))
            {
                return false;
            }
            const double logAlpha = proposal_.logDensity - chain.logDensity +
                                    logProposal(chain.q, proposal_.mean, proposal_.choleskyL, eps_) -
                                    logProposal(proposal_.q, chain.mean, chain.choleskyL, eps_);
            if (std::log(u) < logAlpha)
            {
                const unsigned long accepted = chain.accepted + 1, proposed = chain.proposed;
                std::swap(chain, proposal_);
                chain.accepted = accepted;
                chain.proposed = proposed;
                return true;
            }
            return false;
        }
    }  // namespace neural
}  // namespace ompl_kef
