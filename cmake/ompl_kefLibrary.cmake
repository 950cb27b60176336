# ompl_kef_add_library(NAME [PUBLIC targets...] [PRIVATE targets...]): the library of one folder, FOLDER/src/*.cpp
# with the public headers FOLDER/include/ompl_kef/NAME/, built as ompl_kef_NAME, used as ompl_kef::NAME and installed
# with them. One folder = one target = one include prefix <ompl_kef/NAME/...> = one namespace ompl_kef::NAME;
# tests/layout checks that rule and the order of the libraries.
function(ompl_kef_add_library name)
    cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    add_library(ompl_kef_${name} ${sources})
    add_library(ompl_kef::${name} ALIAS ompl_kef_${name})
    set_target_properties(ompl_kef_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ompl_kef_${name})
    target_include_directories(ompl_kef_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(ompl_kef_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    target_compile_features(ompl_kef_${name} PUBLIC cxx_std_17)  # the headers are C++17: so are their users
    target_compile_options(ompl_kef_${name} PRIVATE ${OMPL_KEF_WARNINGS})
    install(TARGETS ompl_kef_${name} EXPORT ompl_kefTargets
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
