# ompl_kef::util: what every library below uses and nothing robot-specific (the exception type, per-thread
# storage, portable random numbers, data-file lookup and bounded file reading).
ompl_kef_add_library(util PUBLIC Eigen3::Eigen Threads::Threads)
target_include_directories(ompl_kef_util SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})  # ompl::Exception, header only

set(OMPL_KEF_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/ompl_kef PARENT_SCOPE)
file(RELATIVE_PATH data_dir_from_library ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/ompl_kef)
set_source_files_properties(src/DataFiles.cpp PROPERTIES COMPILE_DEFINITIONS
    "OMPL_KEF_DATA_DIR_FROM_LIBRARY=\"${data_dir_from_library}\";OMPL_KEF_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/ompl_kef\";OMPL_KEF_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\"")
