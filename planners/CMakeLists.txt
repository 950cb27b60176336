# ompl_kef::planners: the KEF planner, the metric path refiner, the fast-marching heuristic builder and the
# benchmark properties, on top of the OMPL adaptors.
ompl_kef_add_library(planners PUBLIC ompl_kef::base ompl_kef::neural ompl_kef::collision)
