# Running kernels so that every run ends: bounded chunks between looks at the stop signal, stall
# messages naming the scene key; the log and progress lines on stderr.
add_library(vibrobox_control STATIC
  progress.cpp
  warmup.cpp
  run_control.cpp
  stop_signal.cpp
  test_kill.cpp
)
target_link_libraries(vibrobox_control PUBLIC vibrobox_scene)
