# A tiny project that uses an installed ompl_kef, as any OMPL user's project would.
cmake_minimum_required(VERSION 3.16)
project(ompl_kef_consumer LANGUAGES CXX)
find_package(ompl_kef 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_kef::ompl_kef)
# The forwarding headers at the 0.1 include paths (compat/), through the 0.1 target ompl_kef::core as well.
add_executable(consumer_compat main_compat.cpp)
target_link_libraries(consumer_compat PRIVATE ompl_kef::core)
