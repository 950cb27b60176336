# ompl_kef::catalogue: everything shipped, by name: the robots with their geometry, allowed-collision matrices and
# neural models, the planner and objective factories, the set-up by name, and the benchmark suites (whose runs are
# timed into trajectories: ompl_kef::trajectory, privately).
ompl_kef_add_library(catalogue PUBLIC ompl_kef::planners ompl_kef::collision PRIVATE ompl_kef::trajectory)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/benchmarks/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_kef/benchmarks/scenes
        FILES_MATCHING PATTERN "*.yaml")
install(FILES ${PROJECT_SOURCE_DIR}/robots/franka_panda/franka_panda.urdf
              ${PROJECT_SOURCE_DIR}/robots/franka_panda/franka_panda.srdf
              ${PROJECT_SOURCE_DIR}/robots/franka_panda/franka_panda_limits.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_kef/robots/franka_panda)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_kef/meshes)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_kef/models
        FILES_MATCHING PATTERN "*.kefnn" PATTERN "*.md")
