# The simulator: the event-driven kernel, the wall laws and the H5MD writer. No GL, no codecs.
add_library(vibrobox_sim STATIC
  biparabolic.cpp
  cell_grid.cpp
  convergence.cpp
  checkpoint.cpp
  drive.cpp
  event_queue.cpp
  h5md.cpp
  hdf5.cpp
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
  stats_io.cpp
  thermal_wall.cpp
  wall_law.cpp
)
target_include_directories(vibrobox_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(vibrobox_sim SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(vibrobox_sim PUBLIC Eigen3::Eigen ${HDF5_C_LIBRARIES})
target_compile_definitions(vibrobox_sim PUBLIC ${HDF5_DEFINITIONS})
