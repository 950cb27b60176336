# The method's libraries, one folder each: field (fast marching, grid fields, geodesics), neural (the neural
# eikonal solver), base (the OMPL state space, objectives, heuristics and samplers).
add_subdirectory(field)
add_subdirectory(neural)
add_subdirectory(base)

# ompl_kef::core: the three together, kept for one release for projects that linked it.
add_library(ompl_kef_core INTERFACE)
add_library(ompl_kef::core ALIAS ompl_kef_core)
set_target_properties(ompl_kef_core PROPERTIES EXPORT_NAME core)
target_link_libraries(ompl_kef_core INTERFACE ompl_kef_field ompl_kef_neural ompl_kef_base ompl_kef_compat)
install(TARGETS ompl_kef_core EXPORT ompl_kefTargets)
