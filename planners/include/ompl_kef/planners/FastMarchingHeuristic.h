/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_PLANNERS_FAST_MARCHING_HEURISTIC_H
#define OMPL_KEF_PLANNERS_FAST_MARCHING_HEURISTIC_H

#include <ompl/base/SpaceInformation.h>
#include <ompl_kef/base/FieldHeuristic.h>
#include <ompl_kef/base/ObstacleMask.h>
#include <ompl_kef/field/Grid.h>
#include <ompl_kef/robots/RobotModel.h>

namespace ompl_kef
{
    namespace planners
    {
        /** \brief Options of buildFastMarchingHeuristic(). */
        struct FastMarchingHeuristicOptions
        {
            /** \brief Grid nodes per joint. */
            unsigned int nodesPerJoint{201};
            /** \brief FieldHeuristic scale, (0, 1]. */
            double scale{base::FieldHeuristic::DEFAULT_SCALE};
            /** \brief Also seed a field at the start (exact cost-to-come; doubles the solve time). */
            bool seedStart{true};
            /** \brief Fill the obstacle mask from the space information's validity checker. */
            bool obstacleMask{true};
            /** \brief Share of the informed sampler's candidates drawn around the goal field's backtracked
                geodesic from the start (base::FieldHeuristic::setGuide()); 0 turns the guide off. */
            double guideFraction{0.5};
            /** \brief Gaussian radius of the guide's tube, in grid cells (of the widest axis). */
            double guideRadiusCells{1.0};
        };

        /** \brief The fast-marching grid over \p robot's joint box, \p nodesPerJoint nodes per joint, continuous
            joints periodic. */
        field::Grid jointGrid(const robots::RobotModel &robot, unsigned int nodesPerJoint);

        /** \brief The obstacle mask of \p grid from \p si's own state validity checker (2 threads); \p progress
            as in base::ObstacleMask::compute() (an exception it throws cancels).
            \throws ompl_kef::util::Exception when \p si has no validity checker. */
        std::vector<std::uint8_t> validityMask(const ompl::base::SpaceInformationPtr &si, const field::Grid &grid,
                                               const base::ObstacleMask::Progress &progress = {});

        /** \brief The field heuristic of `--heuristic field`: Riemannian fast marching over the robot's joint box
            (continuous joints periodic) seeded at \p goal, and at \p start when options.seedStart, with the
            obstacle mask filled by the planner's own validity checker (\p si's), so that field and planner see
            the same obstacles.
            \throws ompl_kef::util::Exception from the solver (dimension not 2 or 3, grid too large for memory, a seed
            in an obstacle) or when \p si has no validity checker and a mask is requested. */
        base::FieldHeuristicPtr buildFastMarchingHeuristic(const ompl::base::SpaceInformationPtr &si,
                                                           const robots::RobotModel &robot,
                                                           const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                                                           const FastMarchingHeuristicOptions &options = {});
    }  // namespace planners
}  // namespace ompl_kef

#endif
