# The file formats: HDF5 behind RAII, the H5MD trajectory, the statistics tables, the checkpoint
# groups, the checked opening of data files, and output files written under a temporary name.
add_library(vibrobox_io STATIC
  checkpoint_file.cpp
  data_file.cpp
  h5md.cpp
  h5md_reader.cpp
  hdf5.cpp
  output_file.cpp
  stats_tables.cpp
)
target_include_directories(vibrobox_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(vibrobox_io PUBLIC vibrobox_sim vibrobox_version ${HDF5_C_LIBRARIES})
target_compile_definitions(vibrobox_io PUBLIC ${HDF5_DEFINITIONS})
