# ompl_kef::core -- OMPL-facing pieces (state space, objective, heuristics, samplers, field solvers) and I/O.
add_library(ompl_kef_core
    src/PathCsv.cpp
    src/base/FieldHeuristic.cpp
    src/base/JointPathLengthObjective.cpp
    src/base/KineticEnergyInformedSampler.cpp
    src/base/KineticEnergyObjective.cpp
    src/base/MetricBounds.cpp
    src/base/RiemannianStateSpace.cpp
    src/base/RobotDataPool.cpp
    src/field/FastMarching.cpp
    src/field/FastMarchingOptions.cpp
    src/field/FieldCsv.cpp
    src/field/Grid.cpp
    src/field/GridField.cpp
    src/field/ObstacleMask.cpp
    src/field/Geodesic.cpp
    src/field/Stencil.cpp
    src/neural/DenseKernels.cpp
    src/neural/DistanceAnchors.cpp
    src/neural/EikonalNetwork.cpp
    src/neural/EikonalLosses.cpp
    src/neural/EikonalTrainer.cpp
    src/neural/GradientFlowGeodesic.cpp
    src/neural/NeuralEnergyField.cpp
    src/neural/NeuralModelFile.cpp
    src/neural/RiemannianMala.cpp
    src/neural/TrainingOptimiser.cpp
)
add_library(ompl_kef::core ALIAS ompl_kef_core)
set_target_properties(ompl_kef_core PROPERTIES EXPORT_NAME core OUTPUT_NAME ompl_kef_core)
target_include_directories(ompl_kef_core PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_kef_core PUBLIC ompl_kef_robots ompl::ompl Threads::Threads)
target_compile_options(ompl_kef_core PRIVATE ${OMPL_KEF_WARNINGS})
# The eikonal training (src/neural/EikonalTrainer.cpp, EikonalLosses.cpp, DistanceAnchors.cpp) spreads a batch over the cores with OpenMP.
target_link_libraries(ompl_kef_core PRIVATE OpenMP::OpenMP_CXX)
# Threads are ours (one training batch chunk per thread); Eigen must not start its own inside matrix products.
target_compile_definitions(ompl_kef_core PRIVATE EIGEN_DONT_PARALLELIZE)
# The query kernels: one source, compiled per instruction set inside (target attributes, chosen at run time).
# Every a * b + c of that file is one fused multiply-add wherever the target has FMA, in the vector lanes and the
# scalar rows alike, so that a result does not depend on the blocking: GCC fuses them with -ffp-contract=fast (it
# implements no "on"); clang's "fast" leaves fusion to the back end, which at -O1 fuses some and not others, while
# "on" fuses each such expression in the front end. -Wno-psabi: the 64-byte packs never cross a non-inlined call.
# It is never merged into a unity build's batch (CMAKE_UNITY_BUILD, used by scripts/test): its options are its own.
set_source_files_properties(src/neural/DenseKernels.cpp PROPERTIES COMPILE_OPTIONS
    "$<IF:$<CXX_COMPILER_ID:Clang>,-ffp-contract=on,-ffp-contract=fast>;-Wno-psabi" SKIP_UNITY_BUILD_INCLUSION ON)

install(TARGETS ompl_kef_core EXPORT ompl_kefTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
