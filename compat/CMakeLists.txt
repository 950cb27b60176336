# ompl_kef::compat: forwarding headers at the include paths of ompl_kef 0.1 (<ompl_kef/geometric/KEF.h>,
# <ompl_kef/field/neural/...>, <ompl_kef/Exception.h>, ...), kept for one release; each includes the new header
# and declares the moved names in their old namespace. The README lists them. Installed beside the others.
add_library(ompl_kef_compat INTERFACE)
add_library(ompl_kef::compat ALIAS ompl_kef_compat)
set_target_properties(ompl_kef_compat PROPERTIES EXPORT_NAME compat)
target_include_directories(ompl_kef_compat INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_kef_compat INTERFACE ompl_kef_catalogue)
install(TARGETS ompl_kef_compat EXPORT ompl_kefTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
