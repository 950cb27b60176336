/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/Grid.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace ompl_kef
{
    namespace field
    {
        Grid::Grid(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper, const std::vector<unsigned int> &counts,
                   const std::vector<bool> &periodic)
        {
            const auto n = static_cast<std::size_t>(lower.size());
            if (n == 0 || n > MAX_DIMENSION)
            {
                throw util::Exception(
                    "grid", "dimension " + std::to_string(n) + "; expected 1 to " + std::to_string(MAX_DIMENSION));
            }
            if (static_cast<std::size_t>(upper.size()) != n || counts.size() != n ||
                (!periodic.empty() && periodic.size() != n))
            {
                std::ostringstream msg;
                msg << lower.size() << " lower bounds, " << upper.size() << " upper bounds, " << counts.size()
                    << " node counts, " << periodic.size() << " periodicity flags; expected " << n << " of each";
                throw util::Exception("grid", msg.str());
            }
            dim_ = static_cast<unsigned int>(n);
            size_ = 1;
            for (unsigned int k = 0; k < dim_; ++k)
            {
                const double lo = lower[k], hi = upper[k];
                periodic_[k] = !periodic.empty() && periodic[k];
                if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
                {
                    std::ostringstream msg;
                    msg << "axis " << k << " has bounds [" << lo << ", " << hi << "]; expected finite lower < upper";
                    throw util::Exception("grid", msg.str());
                }
                const unsigned int minimum = periodic_[k] ? 3u : 2u;
                if (counts[k] < minimum)
                {
                    throw util::Exception("grid", "axis " + std::to_string(k) + " has " + std::to_string(counts[k]) +
                                                      " nodes; expected at least " + std::to_string(minimum) +
                                                      (periodic_[k] ? " (periodic axis)" : ""));
                }
                if (size_ > std::numeric_limits<std::size_t>::max() / counts[k])
                {
                    throw util::Exception("grid", "the node count overflows");
                }
                counts_[k] = counts[k];
                lower_[k] = lo;
                upper_[k] = hi;
                h_[k] = (hi - lo) / static_cast<double>(periodic_[k] ? counts[k] : counts[k] - 1);
                stride_[k] = size_;
                size_ *= counts[k];
            }
        }

        std::vector<unsigned int> Grid::counts() const
        {
            return std::vector<unsigned int>(counts_.begin(), counts_.begin() + dim_);
        }

        void Grid::multiIndex(std::size_t index, int *multi) const
        {
            for (unsigned int k = 0; k < dim_; ++k)
            {
                multi[k] = static_cast<int>(index % counts_[k]);
                index /= counts_[k];
            }
        }

        std::size_t Grid::index(const int *multi) const
        {
            std::size_t i = 0;
            for (unsigned int k = 0; k < dim_; ++k)
            {
                i += static_cast<std::size_t>(multi[k]) * stride_[k];
            }
            return i;
        }

        Eigen::VectorXd Grid::point(std::size_t index) const
        {
            std::array<int, MAX_DIMENSION> m{};
            multiIndex(index, m.data());
            Eigen::VectorXd q(dim_);
            for (unsigned int k = 0; k < dim_; ++k)
            {
                q[k] = coordinate(k, m[k]);
            }
            return q;
        }

        bool Grid::contains(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            if (q.size() != static_cast<Eigen::Index>(dim_))
            {
                return false;
            }
            for (unsigned int k = 0; k < dim_; ++k)
            {
                if (!std::isfinite(q[k]) || (!periodic_[k] && (q[k] < lower_[k] || q[k] > upper_[k])))
                {
                    return false;
                }
            }
            return true;
        }

        bool Grid::locate(const double *q, int *cell, double *frac) const
        {
            for (unsigned int k = 0; k < dim_; ++k)
            {
                const double x = q[k];
                if (!std::isfinite(x))
                {
                    return false;
                }
                double s;
                if (periodic_[k])
                {
                    const double period = upper_[k] - lower_[k];
                    double y = std::fmod(x - lower_[k], period);
                    if (y < 0.0)
                    {
                        y += period;
                    }
                    s = y / h_[k];
                    int i = static_cast<int>(std::floor(s));
                    if (i >= static_cast<int>(counts_[k]))
                    {
                        i = static_cast<int>(counts_[k]) - 1;
                    }
                    cell[k] = i < 0 ? 0 : i;
                    frac[k] = std::min(1.0, std::max(0.0, s - static_cast<double>(cell[k])));
                    continue;
                }
                if (x < lower_[k] || x > upper_[k])
                {
                    return false;
                }
                s = (x - lower_[k]) / h_[k];
                int i = static_cast<int>(std::floor(s));
                const int last = static_cast<int>(counts_[k]) - 2;
                if (i > last)
                {
                    i = last;
                }
                if (i < 0)
                {
                    i = 0;
                }
                cell[k] = i;
                frac[k] = std::min(1.0, std::max(0.0, s - static_cast<double>(i)));
            }
            return true;
        }

        double Grid::wrapDifference(unsigned int k, double d) const
        {
            if (!periodic_[k])
            {
                return d;
            }
            const double period = upper_[k] - lower_[k];
            return d - period * std::round(d / period);
        }
    }  // namespace field
}  // namespace ompl_kef
