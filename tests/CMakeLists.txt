# GoogleTest suite: one executable per component, discovered test by test (gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)

# Reference data of ../shared (not part of the product); tests that use it skip cleanly when it is absent.
get_filename_component(OMPL_KEF_SHARED_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference" ABSOLUTE)

# ompl_kef_add_test(NAME SOURCES... [LIBS libs...])
function(ompl_kef_add_test name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        OMPL_KEF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        OMPL_KEF_SHARED_REFERENCE_DIR="${OMPL_KEF_SHARED_REFERENCE_DIR}"
        OMPL_KEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OMPL_KEF_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_kef"
        OMPL_KEF_KEF_EXECUTABLE="$<TARGET_FILE:kef>")
    target_compile_options(${name} PRIVATE ${OMPL_KEF_WARNINGS})
    # testing::TempDir() is TEST_TMPDIR: a directory of this build tree and executable, so that two build trees
    # running their suites at once (Release and sanitizers on one machine) never share a temporary file.
    set(tmp "${CMAKE_CURRENT_BINARY_DIR}/tmp/${name}/")
    file(MAKE_DIRECTORY "${tmp}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "TEST_TMPDIR=${tmp}")
endfunction()

ompl_kef_add_test(test_robots robots/test_planar_arm.cpp robots/test_metric_length.cpp robots/test_per_thread.cpp
                  robots/test_inverse_dynamics.cpp robots/test_inverse_kinematics.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_robots_urdf robots/test_urdf_parser.cpp robots/test_kinematic_tree.cpp robots/test_franka.cpp
                  robots/test_allocation_free.cpp robots/test_joint_limits.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_discrete_geodesic robots/test_discrete_geodesic.cpp LIBS ompl_kef::catalogue)
# Geometric Jacobians of any model and the task-space metric (J M^-1 J^T)^-1.
ompl_kef_add_test(test_task_space_metric robots/test_task_space_metric.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_io io/test_path_csv.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_collision collision/test_scene_file.cpp collision/test_triangle_mesh.cpp
                  collision/test_franka_meshes.cpp collision/test_collision_checker.cpp collision/test_obstacle_mask.cpp
                  LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_neural neural/test_eikonal_network.cpp neural/test_riemannian_mala.cpp
                  neural/test_neural_model_file.cpp neural/test_gradient_flow.cpp neural/test_midpoint_metric.cpp
                  neural/test_eikonal_speed.cpp LIBS ompl_kef::catalogue)
# The neural field's query kernels: with the best set the CPU has, then forced to AVX2 and to portable code
# (OMPL_KEF_KERNELS); a set the CPU lacks skips.
ompl_kef_add_test(test_query_kernels neural/test_query_kernels.cpp LIBS ompl_kef::catalogue)
target_include_directories(test_query_kernels PRIVATE ${PROJECT_SOURCE_DIR}/ompl_kef/neural/src)
foreach(kernels avx2 portable)  # (these tests write no file)
    gtest_discover_tests(test_query_kernels TEST_PREFIX "${kernels}." TEST_LIST test_query_kernels_${kernels}
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMPL_KEF_KERNELS=${kernels}")
endforeach()
ompl_kef_add_test(test_kef_cli kef/test_arg_parser.cpp kef/test_json.cpp kef/test_kef_energy.cpp
                  kef/test_kef_robot_options.cpp kef/test_kef_field.cpp kef/test_kef_plan.cpp kef/test_kef_neural.cpp
                  kef/test_kef_bench.cpp kef/test_kef_refine.cpp kef/test_kef_acm.cpp kef/test_kef_time.cpp
                  kef/test_kef_ik.cpp kef/test_kef_plan_goal_pose.cpp kef/test_kef_plan_candidates.cpp
                  LIBS kef_cli)
add_dependencies(test_kef_cli kef)
# kef bench: one experiment per query, two shards run in parallel by the kef program and merged, the log reader.
ompl_kef_add_test(test_kef_bench_shards kef/test_kef_bench_shards.cpp LIBS kef_cli)
add_dependencies(test_kef_bench_shards kef)

# Every public header compiles on its own, so that it includes what it uses (a unity build, which compiles
# several sources as one, would not notice): each header is the first thing a translation unit reads, file by file,
# built by this test rather than by `all`. A header that another includes first is read first in that one's unit
# (cmake/ompl_kefHeaderCheck.cmake): the forwarding headers of compat/ check the headers they forward to.
include(ompl_kefHeaderCheck)
set(header_check_dirs)
foreach(component util robots ompl_kef/trajectory ompl_kef/field ompl_kef/neural ompl_kef/base collision planners catalogue
                  compat)
    list(APPEND header_check_dirs ${PROJECT_SOURCE_DIR}/${component}/include)
endforeach()
ompl_kef_header_check_sources(header_check_sources ${header_check_dirs})
add_library(ompl_kef_header_check OBJECT EXCLUDE_FROM_ALL ${header_check_sources})
set_target_properties(ompl_kef_header_check PROPERTIES UNITY_BUILD OFF)
target_link_libraries(ompl_kef_header_check PRIVATE ompl_kef::ompl_kef)
target_compile_options(ompl_kef_header_check PRIVATE ${OMPL_KEF_WARNINGS})
cmake_host_system_information(RESULT header_check_jobs QUERY NUMBER_OF_LOGICAL_CORES)
add_test(NAME public_headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ompl_kef_header_check
                 --parallel ${header_check_jobs})
# COST: ctest -j starts it first, beside the others, rather than last and alone.
set_tests_properties(public_headers_compile_alone PROPERTIES TIMEOUT 900 LABELS "headers" COST 1000)

# A consumer project built against the installed tree, as OMPL's tests/cmake_export does.
add_test(NAME cmake_export_consumer
         COMMAND ${CMAKE_COMMAND} -DOMPL_KEF_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}" -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(cmake_export_consumer PROPERTIES TIMEOUT 900 LABELS "install")
# examples/ configured, built and run against the installed tree as a user would (consumer/run_examples_test.cmake).
add_test(NAME installed_examples
         COMMAND ${CMAKE_COMMAND} -DOMPL_KEF_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DEXAMPLES_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples_work
                 -DCMAKE_GENERATOR=${CMAKE_GENERATOR} -DCTEST_COMMAND=${CMAKE_CTEST_COMMAND}
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}" -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_examples_test.cmake)
set_tests_properties(installed_examples PROPERTIES TIMEOUT 900 LABELS "install;examples")
# The time parameterisations (TOPP-RA against brute force, constant energy), tests of ompl_kef::trajectory.
ompl_kef_add_test(test_trajectory trajectory/test_smooth_path.cpp trajectory/test_linear_program_2d.cpp
                  trajectory/test_time_optimal.cpp trajectory/test_constant_energy.cpp
                  trajectory/test_trajectory_sampling.cpp trajectory/test_path_timer.cpp
                  LIBS ompl_kef::trajectory ompl_kef::catalogue)
ompl_kef_add_test(test_field field/test_fast_marching.cpp field/test_geodesic.cpp
                  field/test_field_queries.cpp field/test_selling_warm_start.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_base base/test_state_space.cpp base/test_objective.cpp base/test_informed_sampler.cpp
                  base/test_guided_sampler.cpp base/test_any_state_space.cpp base/test_pose_goal.cpp
                  LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_planners planners/test_bitstar_regression.cpp planners/test_planners.cpp
                  planners/test_scene_planning.cpp planners/test_kef_planner.cpp planners/test_benchmark_suites.cpp
                  LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_refiner planners/test_metric_path_refiner.cpp LIBS ompl_kef::catalogue)
# Several homotopy classes: distinct candidate paths refined within one budget, the best returned.
ompl_kef_add_test(test_candidate_refinement planners/test_candidate_refinement.cpp LIBS ompl_kef::catalogue)
# The neural field steers the informed sampler: metric guide tube, seed states, KefSetup's default guide.
ompl_kef_add_test(test_neural_guide planners/test_neural_guide.cpp LIBS ompl_kef::catalogue)
# Energy-aware inverse kinematics: the goal of least kinetic energy among the IK solutions of a pose.
ompl_kef_add_test(test_energy_aware_goal planners/test_energy_aware_goal.cpp LIBS ompl_kef::catalogue)
# addMetricLengthProperties() under a Benchmark request with simplification off and on.
ompl_kef_add_test(test_benchmark_properties planners/test_benchmark_properties.cpp LIBS ompl_kef::catalogue)
# Two threads planning with one shared robot, scene and field; scripts/test-tsan runs it under ThreadSanitizer.
ompl_kef_add_test(test_threads planners/test_thread_safety.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_determinism planners/test_determinism.cpp LIBS ompl_kef::catalogue)
ompl_kef_add_test(test_limits limits/test_limits.cpp LIBS ompl_kef::catalogue)

# The layout rules (tests/layout/check_layout.py): folder = target = include prefix = namespace, includes and links
# only downward, names of shipped things only in the catalogue; and a planted-violation run of the checker itself.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout_rules COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py
                                   ${PROJECT_SOURCE_DIR})
add_test(NAME layout_rules_self_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py
                                             --self-test)
set_tests_properties(layout_rules layout_rules_self_test PROPERTIES LABELS "layout")
# The README's C++ blocks are snippets of examples/ and equal them (tests/docs/check_snippets.py), and the checker
# finds each planted error.
add_test(NAME readme_snippets COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets.py
                                      ${PROJECT_SOURCE_DIR})
add_test(NAME readme_snippets_self_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets.py
                                                --self-test)
set_tests_properties(readme_snippets readme_snippets_self_test PROPERTIES LABELS "docs")
# scripts/best_known_references.py on a hand-made benchmark database (the suites' best-known references).
add_test(NAME best_known_references COMMAND Python3::Interpreter
                                            ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_best_known_references.py
                                            ${PROJECT_SOURCE_DIR}/scripts/best_known_references.py
                                            ${CMAKE_CURRENT_BINARY_DIR}/best_known_references)
# A robot added to the catalogue alone (tests/data/catalogue), used by name through the library and kef.
ompl_kef_add_test(test_catalogue catalogue/test_new_robot.cpp LIBS kef_cli)
target_include_directories(test_catalogue PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/kef)
add_dependencies(test_catalogue kef)
# The benchmark suites' trajectory figures (work in joules, RMS torque) against ompl_kef::trajectory timing the path.
ompl_kef_add_test(test_suite_trajectories catalogue/test_suite_trajectory_figures.cpp
                  LIBS ompl_kef::trajectory ompl_kef::catalogue)
# The goal choice of pose goals (kef plan --goal-pose, the pose-goal suites) on the shipped Franka.
ompl_kef_add_test(test_pose_goal_choice catalogue/test_pose_goal_choice.cpp LIBS ompl_kef::catalogue)
