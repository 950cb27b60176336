# ompl_kef::robots -- robot models and the kinetic-energy metric (Eigen; urdfdom privately; no OMPL, FCL or fields).
# The one OMPL header used is ompl/util/Exception.h (header-only), the base of ompl_kef::Exception.
add_library(ompl_kef_robots
    src/DataFiles.cpp
    src/DiscreteGeodesic.cpp
    src/KinematicTree.cpp
    src/KinematicTreeAlgorithms.cpp
    src/MetricLength.cpp
    src/PerThread.cpp
    src/PlanarArm.cpp
    src/RobotLibrary.cpp
    src/RobotModel.cpp
    src/UrdfParser.cpp
)
add_library(ompl_kef::robots ALIAS ompl_kef_robots)
set_target_properties(ompl_kef_robots PROPERTIES EXPORT_NAME robots OUTPUT_NAME ompl_kef_robots)
target_include_directories(ompl_kef_robots PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(ompl_kef_robots SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_kef_robots PUBLIC Eigen3::Eigen Boost::headers)
# urdfdom (and console_bridge, through which it reports errors) stay private: no urdfdom type is in a public header.
target_link_libraries(ompl_kef_robots PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge ${CMAKE_DL_LIBS})

# Data files (robot descriptions) are found at run time: $OMPL_KEF_DATA_DIR, then the installed share folder
# relative to the library, then this source tree (build-tree fallback), then the install prefix's share folder as
# configured (a static library is part of an executable, which need not sit beside LIBDIR). See DataFiles.h.
set(OMPL_KEF_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/ompl_kef)
file(RELATIVE_PATH OMPL_KEF_DATA_DIR_FROM_LIBRARY ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${OMPL_KEF_DATA_INSTALL_DIR})
set_source_files_properties(src/DataFiles.cpp PROPERTIES COMPILE_DEFINITIONS
    "OMPL_KEF_DATA_DIR_FROM_LIBRARY=\"${OMPL_KEF_DATA_DIR_FROM_LIBRARY}\";OMPL_KEF_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/ompl_kef\";OMPL_KEF_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_compile_options(ompl_kef_robots PRIVATE ${OMPL_KEF_WARNINGS})

install(TARGETS ompl_kef_robots EXPORT ompl_kefTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES franka_panda/franka_panda.urdf franka_panda/franka_panda.srdf
        DESTINATION ${OMPL_KEF_DATA_INSTALL_DIR}/robots/franka_panda)
# The collision meshes, beside the installed robot description (its URDF refers to ../../meshes/franka_panda/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes/ DESTINATION ${OMPL_KEF_DATA_INSTALL_DIR}/meshes)
