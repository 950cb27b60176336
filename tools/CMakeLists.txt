# Tools run by hand (never at build time) to regenerate shipped data.
add_executable(make_franka_collision franka_collision/make_franka_collision.cpp)
target_link_libraries(make_franka_collision PRIVATE ompl_kef::collision)
target_compile_options(make_franka_collision PRIVATE ${OMPL_KEF_WARNINGS})
