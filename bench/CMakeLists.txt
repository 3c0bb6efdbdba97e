# Benchmarks behind `vibrobox bench`; they print figures and assert nothing.
set(study_scenes ${PROJECT_SOURCE_DIR}/scenes/paper-study.toml ${PROJECT_SOURCE_DIR}/scenes/study-base.toml)
set(study_header ${CMAKE_CURRENT_BINARY_DIR}/generated/study_scenes.h)
embed_text(${study_header} FILES ${study_scenes} NAMESPACE bench::scenes WHAT "the study of scenes/paper-study.toml")

add_library(vibrobox_bench STATIC
  bench.cpp
  bench_checkpoint.cpp
  bench_kernel.cpp
  bench_movie.cpp
  bench_plot.cpp
  bench_render.cpp
  bench_study.cpp
  bench_tradeoff.cpp
  ${study_header}
)
target_include_directories(vibrobox_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vibrobox_bench PUBLIC vibrobox_run vibrobox_study)

# The cache model (issue 32): the kernel's cache lines per event, today and under proposed
# layouts (tests/CMakeLists.txt runs a short one, so that the traced build keeps building).
add_executable(vibrobox_cache_model cache_model.cpp)
target_link_libraries(vibrobox_cache_model PRIVATE vibrobox_sim_traced)
