# Scenes: the TOML reader with its checks, the resolved scene, and what it makes of the simulator.
add_library(vibrobox_scene STATIC
  drive_reader.cpp
  file_hint.cpp
  jitter_reader.cpp
  figure_names.cpp
  figure_style.cpp
  kernel_setup.cpp
  param_reader.cpp
  scene.cpp
  setting_names.cpp
)
target_link_libraries(vibrobox_scene PUBLIC vibrobox_sim vibrobox_io vibrobox_render tomlplusplus::tomlplusplus)
