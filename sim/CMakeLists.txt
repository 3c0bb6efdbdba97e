# The simulator: the event-driven kernel, the wall laws, the statistics. No GL, no codecs, no files.
add_library(vibrobox_sim STATIC
  autocorrelation.cpp
  biparabolic.cpp
  cell_grid.cpp
  convergence.cpp
  checkpoint.cpp
  drive.cpp
  event_queue.cpp
  initial_state.cpp
  kernel.cpp
  kernel_checkpoint.cpp
  kernel_predict.cpp
  pdf_range.cpp
  piecewise_law.cpp
  rng.cpp
  sawtooth.cpp
  sine.cpp
  snapshot_times.cpp
  static_wall.cpp
  stats.cpp
  stall.cpp
  thermal_wall.cpp
  wall_law.cpp
)
target_include_directories(vibrobox_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibrobox_sim PUBLIC Eigen3::Eigen)
