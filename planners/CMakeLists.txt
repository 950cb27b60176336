# ompl_kef::planners -- ompl_kef's OMPL planners, planner/objective factories and the setup class.
# Until the planning issues land this target carries only its dependencies (an INTERFACE library).
add_library(ompl_kef_planners INTERFACE)
add_library(ompl_kef::planners ALIAS ompl_kef_planners)
set_target_properties(ompl_kef_planners PROPERTIES EXPORT_NAME planners)
target_link_libraries(ompl_kef_planners INTERFACE ompl_kef_core ompl_kef_collision)
install(TARGETS ompl_kef_planners EXPORT ompl_kefTargets)
