# The run of one scene: the pipeline, its checkpoints and their resumption, the resource checks.
add_library(vibrobox_run STATIC
  checkpoints.cpp
  pipeline.cpp
  resources.cpp
  resume.cpp
)
target_link_libraries(vibrobox_run PUBLIC vibrobox_products Threads::Threads)
