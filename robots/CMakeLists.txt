# ompl_kef::robots -- robot models and the kinetic-energy metric (Eigen only; no OMPL, FCL or fields).
# The one OMPL header used is ompl/util/Exception.h (header-only), the base of ompl_kef::Exception.
add_library(ompl_kef_robots
    src/MetricLength.cpp
    src/PerThread.cpp
    src/PlanarArm.cpp
    src/RobotLibrary.cpp
    src/RobotModel.cpp
)
add_library(ompl_kef::robots ALIAS ompl_kef_robots)
set_target_properties(ompl_kef_robots PROPERTIES EXPORT_NAME robots OUTPUT_NAME ompl_kef_robots)
target_include_directories(ompl_kef_robots PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(ompl_kef_robots SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_kef_robots PUBLIC Eigen3::Eigen Boost::headers)
target_compile_options(ompl_kef_robots PRIVATE ${OMPL_KEF_WARNINGS})

install(TARGETS ompl_kef_robots EXPORT ompl_kefTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
