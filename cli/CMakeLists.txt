# The `vibrobox` command: one function per subcommand, and main, which only dispatches.
add_library(vibrobox_cli STATIC bench_command.cpp file_commands.cpp inputs.cpp plot_command.cpp render_command.cpp scene_commands.cpp sweep_command.cpp)
target_link_libraries(vibrobox_cli PUBLIC vibrobox_run vibrobox_study vibrobox_bench CLI11::CLI11)

add_executable(vibrobox main.cpp)
target_link_libraries(vibrobox PRIVATE vibrobox_cli)
set_target_properties(vibrobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
