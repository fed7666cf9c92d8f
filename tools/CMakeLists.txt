find_package(CLI11 REQUIRED)

# The canyon CLI: one program, one file per subcommand.
add_executable(canyon_cli
  canyon/main.cpp
  canyon/odometry_command.cpp
  canyon/pipeline_options.cpp
  canyon/progress.cpp
  canyon/register_command.cpp
  canyon/eval_command.cpp
  canyon/simulate_command.cpp
  canyon/bench_command.cpp
  canyon/methods_command.cpp
  canyon/inspect_command.cpp
  canyon/recording_options.cpp
)
target_link_libraries(canyon_cli PRIVATE canyon canyon_sim canyon_bench CLI11::CLI11)
set_target_properties(canyon_cli PROPERTIES OUTPUT_NAME canyon RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS canyon_cli)

add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(example)
