# The scene pipeline (a library), the command line on top of it and of bench/, and the
# executable itself, one line.
add_library(vibrobox_app STATIC
  data_file.cpp
  figures.cpp
  images.cpp
  movies.cpp
  checkpoints.cpp
  resume.cpp
  run_control.cpp
  resources.cpp
  output.cpp
  param_reader.cpp
  picture.cpp
  pipeline.cpp
  process.cpp
  progress.cpp
  scene.cpp
  slurm.cpp
  slurm_task.cpp
  study_report.cpp
  summary.cpp
  sweep.cpp
  sweep_case.cpp
  sweep_status.cpp
  thumbs.cpp
)
target_link_libraries(vibrobox_app PUBLIC vibrobox_sim vibrobox_render tomlplusplus::tomlplusplus
                      Threads::Threads)

add_library(vibrobox_cli STATIC cli.cpp)
target_link_libraries(vibrobox_cli PUBLIC vibrobox_app vibrobox_bench CLI11::CLI11)

add_executable(vibrobox main.cpp)
target_link_libraries(vibrobox PRIVATE vibrobox_cli)
set_target_properties(vibrobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
