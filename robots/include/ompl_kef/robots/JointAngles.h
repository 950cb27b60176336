/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_ROBOTS_JOINT_ANGLES_H
#define OMPL_KEF_ROBOTS_JOINT_ANGLES_H

#include <cmath>

namespace ompl_kef
{
    namespace robots
    {
        /** \brief 2 pi, the period of a continuous joint. */
        constexpr double TWO_PI = 6.283185307179586476925286766559;

        /** \brief \p d wrapped into [-pi, pi): the short way round of a continuous joint's difference (what
            RiemannianStateSpace interpolates and measures along). */
        inline double wrapToPi(double d)
        {
            double x = std::fmod(d + 0.5 * TWO_PI, TWO_PI);
            if (x < 0.0)
            {
                x += TWO_PI;
            }
            return x - 0.5 * TWO_PI;
        }

        /** \brief \p v wrapped into a continuous joint's period [lower, lower + 2 pi). */
        inline double wrapIntoPeriod(double v, double lower)
        {
            const double x = lower + std::fmod(v - lower, TWO_PI);
            return x < lower ? x + TWO_PI : x;
        }
    }  // namespace robots
}  // namespace ompl_kef

#endif
