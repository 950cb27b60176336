# ompl_kef::collision -- scenes (YAML scene files, C-space obstacles) and, with the collision issue, FCL
# collision checking with assimp meshes and OMPL validity/motion checkers. FCL, assimp and yaml-cpp types stay
# out of the public headers.
add_library(ompl_kef_collision
    src/AllowedCollisionMatrix.cpp
    src/AllowedCollisionSampling.cpp
    src/CollisionChecker.cpp
    src/FclGeometry.cpp
    src/JointReach.cpp
    src/CollisionLibrary.cpp
    src/CollisionValidityChecker.cpp
    src/CSpaceObstacles.cpp
    src/TriangleMesh.cpp
    src/RobotGeometry.cpp
    src/SceneFile.cpp
)
add_library(ompl_kef::collision ALIAS ompl_kef_collision)
set_target_properties(ompl_kef_collision PROPERTIES EXPORT_NAME collision OUTPUT_NAME ompl_kef_collision)
target_include_directories(ompl_kef_collision PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_kef_collision PUBLIC ompl_kef_robots ompl::ompl PRIVATE yaml-cpp tinyxml2::tinyxml2 fcl assimp::assimp)
# The URDF geometry loader builds shapes from the robot library's public RobotDescription (its <collision> elements).
target_compile_options(ompl_kef_collision PRIVATE ${OMPL_KEF_WARNINGS})

install(TARGETS ompl_kef_collision EXPORT ompl_kefTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
