# ompl_kef::neural: the neural eikonal solver: network, query kernels, training, model files and the field's
# gradient-flow geodesics.
ompl_kef_add_library(neural PUBLIC ompl_kef::field Threads::Threads PRIVATE OpenMP::OpenMP_CXX)
target_compile_definitions(ompl_kef_neural PRIVATE EIGEN_DONT_PARALLELIZE)
set_source_files_properties(src/DenseKernels.cpp PROPERTIES COMPILE_OPTIONS
    "$<IF:$<CXX_COMPILER_ID:Clang>,-ffp-contract=on,-ffp-contract=fast>;-Wno-psabi" SKIP_UNITY_BUILD_INCLUSION ON)
