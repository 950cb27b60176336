/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/collision/CSpaceObstacles.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>

namespace ompl_kef
{
    namespace collision
    {
        void CSpaceObstacles::setDimension(Eigen::Index n, const char *what)
        {
            if (n <= 0)
            {
                throw util::Exception("C-space obstacle",
                                      std::string(what) + " has no entries; expected one per joint");
            }
            if (dimension_ != 0 && static_cast<unsigned int>(n) != dimension_)
            {
                throw util::Exception("C-space obstacle", std::string(what) + " has " + std::to_string(n) +
                                                              " entries; expected " + std::to_string(dimension_) +
                                                              " like the other C-space obstacles");
            }
            dimension_ = static_cast<unsigned int>(n);
        }

        void CSpaceObstacles::addBall(const Eigen::VectorXd &center, double radius)
        {
            if (!center.allFinite() || !std::isfinite(radius) || radius <= 0.0)
            {
                throw util::Exception("C-space ball", "expected a finite center and a finite radius > 0");
            }
            setDimension(center.size(), "ball center");
            balls_.push_back({center, radius});
        }

        void CSpaceObstacles::addBox(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
        {
            if (lower.size() != upper.size())
            {
                throw util::Exception("C-space box", "lower has " + std::to_string(lower.size()) +
                                                         " entries and upper " + std::to_string(upper.size()) +
                                                         "; expected the same number");
            }
            if (!lower.allFinite() || !upper.allFinite() || !(lower.array() < upper.array()).all())
            {
                throw util::Exception("C-space box", "expected finite bounds with lower < upper in every joint");
            }
            setDimension(lower.size(), "box lower");
            boxes_.push_back({lower, upper});
        }

        bool CSpaceObstacles::contains(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (empty())
            {
                return false;
            }
            if (q.size() != static_cast<Eigen::Index>(dimension_) || !q.allFinite())
            {
                return true;
            }
            for (const Ball &b : balls_)
            {
                if ((q - b.center).squaredNorm() <= b.radius * b.radius)
                {
                    return true;
                }
            }
            for (const Box &b : boxes_)
            {
                if ((q.array() >= b.lower.array()).all() && (q.array() <= b.upper.array()).all())
                {
                    return true;
                }
            }
            return false;
        }
    }  // namespace collision
}  // namespace ompl_kef
