# The dependencies of ompl_kef, shared by the build and by the installed ompl_kefConfig.cmake.
# Every one comes from a Debian package (see scripts/install-deps) and is found through its own config.
# Inside a package config, find_dependency() forwards QUIET/REQUIRED; in the build, find_package() is used.
if(NOT COMMAND ompl_kef_find)
    macro(ompl_kef_find)
        if(CMAKE_FIND_PACKAGE_NAME STREQUAL "ompl_kef")
            include(CMakeFindDependencyMacro)
            find_dependency(${ARGV})
        else()
            find_package(${ARGV} REQUIRED)
        endif()
    endmacro()
endif()

ompl_kef_find(Threads)                                # the C library's threads
ompl_kef_find(Eigen3 3.3 NO_MODULE)                   # libeigen3-dev
ompl_kef_find(Boost 1.71)                             # libboost-dev (headers: math constants)
ompl_kef_find(ompl 1.5)                               # libompl-dev
ompl_kef_find(fcl 0.6)                                # libfcl-dev
ompl_kef_find(assimp)                                 # libassimp-dev
ompl_kef_find(urdfdom)                                # liburdfdom-dev
ompl_kef_find(console_bridge)                         # libconsole-bridge-dev: urdfdom's error reports (captured)
ompl_kef_find(yaml-cpp)                               # libyaml-cpp-dev: scene files
ompl_kef_find(tinyxml2)                               # libtinyxml2-dev: SRDF allowed-collision matrices
ompl_kef_find(OpenMP COMPONENTS CXX)                  # libgomp (gcc): threads of the neural eikonal training

# OMPL 1.5 exports variables, not a target: wrap them in one (OMPL >= 1.6 defines ompl::ompl itself).
if(NOT TARGET ompl::ompl)
    add_library(ompl::ompl INTERFACE IMPORTED)
    set_target_properties(ompl::ompl PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
                                                INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
