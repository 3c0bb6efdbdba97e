# One gtest binary for every unit and physics test; the folders mirror the sources.
add_executable(vibrobox_tests
  sim/test_event_queue.cpp
  sim/test_kernel.cpp
  sim/test_roots.cpp
  sim/test_thermal_gas.cpp
  sim/test_wall_laws.cpp
)
target_link_libraries(vibrobox_tests PRIVATE vibrobox_app GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(vibrobox_tests DISCOVERY_TIMEOUT 60)
