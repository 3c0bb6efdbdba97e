# The scene pipeline and the command line; the executable itself is one line.
add_library(vibrobox_app STATIC
  cli.cpp
  figures.cpp
  images.cpp
  movies.cpp
  output.cpp
  param_reader.cpp
  picture.cpp
  pipeline.cpp
  progress.cpp
  scene.cpp
  summary.cpp
)
target_link_libraries(vibrobox_app PUBLIC vibrobox_sim vibrobox_render vibrobox_bench tomlplusplus::tomlplusplus
                      CLI11::CLI11)

add_executable(vibrobox main.cpp)
target_link_libraries(vibrobox PRIVATE vibrobox_app)
set_target_properties(vibrobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
