# Google Benchmark micro-benchmarks of the hot paths. Run: build/bin/bench_<name>
find_package(benchmark REQUIRED)

function(ompl_kef_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS})
    target_compile_options(${name} PRIVATE ${OMPL_KEF_WARNINGS})
endfunction()

ompl_kef_add_benchmark(bench_metric_length bench_metric_length.cpp LIBS ompl_kef::robots)
ompl_kef_add_benchmark(bench_neural_field bench_neural_field.cpp LIBS ompl_kef::core)
