# A tiny project that uses an installed ompl_kef, as any OMPL user's project would.
cmake_minimum_required(VERSION 3.16)
project(ompl_kef_consumer LANGUAGES CXX)
find_package(ompl_kef 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_kef::ompl_kef)
