# ompl_kef::planners -- planner and objective factories and the KefSetup class (OMPL's planners, wired for
# minimal-kinetic-energy planning).
add_library(ompl_kef_planners
    src/BenchmarkProperties.cpp
    src/BenchmarkSuites.cpp
    src/FastMarchingHeuristic.cpp
    src/KEF.cpp
    src/MetricPathRefiner.cpp
    src/KefSetup.cpp
    src/PlannerFactory.cpp
)
add_library(ompl_kef::planners ALIAS ompl_kef_planners)
set_target_properties(ompl_kef_planners PROPERTIES EXPORT_NAME planners OUTPUT_NAME ompl_kef_planners)
target_include_directories(ompl_kef_planners PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_kef_planners PUBLIC ompl_kef_core ompl_kef_collision)
target_compile_options(ompl_kef_planners PRIVATE ${OMPL_KEF_WARNINGS})

install(TARGETS ompl_kef_planners EXPORT ompl_kefTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The benchmark suites' scenes, found by robots::findDataFile() under share/ompl_kef when installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/benchmarks/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_kef/benchmarks/scenes
        FILES_MATCHING PATTERN "*.yaml")
