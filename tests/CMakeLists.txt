# One gtest binary for every unit and physics test; the folders mirror the sources.
add_executable(vibrobox_tests
  render/test_plot.cpp
  render/test_renderer.cpp
  app/test_scene.cpp
  sim/test_event_queue.cpp
  sim/test_extremes.cpp
  sim/test_kernel.cpp
  sim/test_roots.cpp
  sim/test_stats.cpp
  sim/test_stats_physics.cpp
  sim/test_thermal_gas.cpp
  sim/test_wall_laws.cpp
)
target_link_libraries(vibrobox_tests PRIVATE vibrobox_app GTest::gtest_main)
target_compile_definitions(vibrobox_tests PRIVATE VIBROBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
# Each test bounded by CTest (the kernel guards are tested to finish, never timed).
gtest_discover_tests(vibrobox_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Tests written in Python run on Debian's interpreter, which has h5py and MDAnalysis.
foreach(name cli h5md outputs sweep)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/test_${name}.py -v)
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "VIBROBOX=$<TARGET_FILE:vibrobox>;SOURCE=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
