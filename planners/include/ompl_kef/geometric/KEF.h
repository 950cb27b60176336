/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_GEOMETRIC_KEF_H
#define OMPL_KEF_GEOMETRIC_KEF_H

#include <ompl_kef/field/GridField.h>

#include <ompl/base/Planner.h>

#include <string>

namespace ompl_kef
{
    namespace geometric
    {
        OMPL_CLASS_FORWARD(KEF);

        /** \brief The KEF paper's reactive motion generation as an OMPL planner: follow the kinetic energy
            field's geodesic flow -M^-1 grad U from the start to the goal (Sec. III-A, Fig. 1(c)).

            The field is solved by Riemannian fast marching seeded at the goal, on a grid over the joint box whose
            obstacle mask is filled by the planner's own validity checker (or set with setField()). The geodesic
            is checked segment by segment with the motion validator: when valid it is an exact solution; otherwise
            the valid prefix is an approximate one, or, with the `fallback` parameter set to a planner name
            (allocatePlanner()), that planner gets the problem. Needs a RiemannianStateSpace (for M(q)), 2 or 3
            planned joints, and a single goal state.

            Parameters (declareParam, so that ompl::tools::Benchmark logs them): `grid` (nodes per joint, default
            201), `fallback` (planner name, default none). */
        class KEF : public ompl::base::Planner
        {
        public:
            explicit KEF(const ompl::base::SpaceInformationPtr &si);
            ~KEF() override;

            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;

            /** \brief Uses \p field (seeded at the goal, on the same robot) instead of solving one. */
            void setField(field::GridFieldPtr field);

            void setGridNodes(unsigned int nodes);
            unsigned int getGridNodes() const { return gridNodes_; }
            void setFallback(const std::string &planner);
            const std::string &getFallback() const { return fallback_; }

        private:
            unsigned int gridNodes_{201};
            std::string fallback_;
            field::GridFieldPtr field_;
            Eigen::VectorXd fieldGoal_;
            bool userField_{false};
        };
    }  // namespace geometric
}  // namespace ompl_kef

#endif
