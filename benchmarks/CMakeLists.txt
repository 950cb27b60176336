# Google Benchmark micro-benchmarks of the hot paths. Run: build/bin/bench_<name>
find_package(benchmark REQUIRED)

include(ompl_kefExecutable)

# ompl_kef_add_benchmark(NAME SOURCES... [LIBS libs...])
function(ompl_kef_add_benchmark name)
    ompl_kef_add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
endfunction()

ompl_kef_add_benchmark(bench_metric_length bench_metric_length.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_fast_marching bench_fast_marching.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_planar2_planners bench_planar2_planners.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_robots bench_robots.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_ik bench_ik.cpp LIBS ompl_kef::catalogue)

ompl_kef_add_benchmark(bench_collision bench_collision.cpp LIBS ompl_kef::catalogue)
target_compile_definitions(bench_collision PRIVATE OMPL_KEF_BENCHMARK_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
ompl_kef_add_benchmark(bench_neural_field bench_neural_field.cpp LIBS ompl_kef::catalogue)
target_compile_definitions(bench_neural_field PRIVATE OMPL_KEF_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
# The query kernels' internal header (BM_Kernel*), as tests/ uses it.
target_include_directories(bench_neural_field PRIVATE ${PROJECT_SOURCE_DIR}/ompl_kef/neural/src)
ompl_kef_add_benchmark(bench_discrete_geodesic bench_discrete_geodesic.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_suite bench_suite.cpp LIBS ompl_kef::catalogue)
# Refinement of K distinct candidate paths against the final path's alone (several homotopy classes).
ompl_kef_add_benchmark(bench_candidate_refinement bench_candidate_refinement.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_any_state_space bench_any_state_space.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_trajectory bench_trajectory.cpp LIBS ompl_kef::trajectory ompl_kef::catalogue)
target_include_directories(bench_trajectory PRIVATE ${PROJECT_SOURCE_DIR}/tests/trajectory)  # its test paths
ompl_kef_add_benchmark(bench_geodesic_torque bench_geodesic_torque.cpp LIBS ompl_kef::trajectory ompl_kef::catalogue)
ompl_kef_add_benchmark(bench_energy_goal bench_energy_goal.cpp LIBS ompl_kef::catalogue)
# The neural field's own two-way gradient flow among a suite's obstacles against the best known reference.
ompl_kef_add_executable(bench_obstacle_field bench_obstacle_field.cpp LIBS ompl_kef::catalogue yaml-cpp)
target_compile_definitions(bench_obstacle_field
                           PRIVATE OMPL_KEF_BENCHMARK_REFERENCES="${CMAKE_CURRENT_SOURCE_DIR}/references")
