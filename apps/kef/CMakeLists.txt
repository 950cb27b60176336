# The kef command. Its code is a small static library so that tests (and fuzzers) can call runKef().
add_library(kef_cli STATIC
    src/AcmCommand.cpp
    src/ArgParser.cpp
    src/BenchCommand.cpp
    src/EnergyCommand.cpp
    src/FieldCommand.cpp
    src/IkCommand.cpp
    src/Json.cpp
    src/Kef.cpp
    src/NeuralEvalCommand.cpp
    src/NeuralFieldCommand.cpp
    src/NeuralModels.cpp
    src/OutputFile.cpp
    src/PlanCommand.cpp
    src/PlanGoal.cpp
    src/PlanRefinement.cpp
    src/PlanTrajectory.cpp
    src/RefineCommand.cpp
    src/Report.cpp
    src/RobotOptions.cpp
    src/SceneOptions.cpp
    src/TimeCommand.cpp
    src/TrajectoryOutput.cpp
    src/TrainCommand.cpp
)
# Shipped neural models are found by name (`--model planar2`) under util::dataSearchPath(), as the robots.
target_include_directories(kef_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kef_cli PUBLIC ompl_kef::catalogue ompl_kef::trajectory)
target_compile_options(kef_cli PRIVATE ${OMPL_KEF_WARNINGS})
# `kef --version` prints it.
set_source_files_properties(src/Kef.cpp PROPERTIES COMPILE_DEFINITIONS "OMPL_KEF_VERSION=\"${PROJECT_VERSION}\"")

add_executable(kef src/main.cpp)
target_link_libraries(kef PRIVATE kef_cli)
install(TARGETS kef RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
