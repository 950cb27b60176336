# ompl_kef::collision -- FCL collision checking with assimp meshes, OMPL validity and motion checkers.
# Until the collision issue lands this target carries only its dependencies (an INTERFACE library), so that
# consumers can already link ompl_kef::collision and ompl_kef::ompl_kef.
add_library(ompl_kef_collision INTERFACE)
add_library(ompl_kef::collision ALIAS ompl_kef_collision)
set_target_properties(ompl_kef_collision PROPERTIES EXPORT_NAME collision)
target_link_libraries(ompl_kef_collision INTERFACE ompl_kef_robots ompl::ompl fcl assimp::assimp)
install(TARGETS ompl_kef_collision EXPORT ompl_kefTargets)
