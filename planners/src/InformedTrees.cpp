/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl_kef/planners/InformedTrees.h>

#include <memory>

namespace ompl_kef
{
    namespace planners
    {
        namespace
        {
            /** \p Tree (og::BITstar or og::ABITstar) with the progress properties that race with solve() removed
                (the map is the Planner's, protected, filled by the tree's constructor). */
            template <class Tree>
            class TreeWithoutUnsafeProgress : public Tree
            {
            public:
                explicit TreeWithoutUnsafeProgress(const ompl::base::SpaceInformationPtr &si) : Tree(si)
                {
                    for (const std::string &name : unsafeBitStarProgressProperties())
                    {
                        this->plannerProgressProperties_.erase(name);
                    }
                }
            };
        }  // namespace

        std::vector<std::string> unsafeBitStarProgressProperties()
        {
            return {"current free states INTEGER", "current graph vertices INTEGER"};
        }

        ompl::base::PlannerPtr allocateBitStar(const ompl::base::SpaceInformationPtr &si, bool advanced)
        {
            if (advanced)
            {
                return std::make_shared<TreeWithoutUnsafeProgress<ompl::geometric::ABITstar>>(si);
            }
            return std::make_shared<TreeWithoutUnsafeProgress<ompl::geometric::BITstar>>(si);
        }
    }  // namespace planners
}  // namespace ompl_kef
