# Studies: sweep files and their cases, the local and Slurm backends, the study report.
add_library(vibrobox_study STATIC
  process.cpp
  slurm.cpp
  slurm_task.cpp
  study_report.cpp
  sweep.cpp
  sweep_case.cpp
  sweep_status.cpp
)
target_link_libraries(vibrobox_study PUBLIC vibrobox_products Threads::Threads)
