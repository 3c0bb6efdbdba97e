# Benchmarks behind `vibrobox bench`; they print figures and assert nothing.
add_library(vibrobox_bench STATIC
  bench.cpp
  bench_checkpoint.cpp
  bench_kernel.cpp
  bench_movie.cpp
  bench_plot.cpp
  bench_render.cpp
  bench_tradeoff.cpp
)
target_link_libraries(vibrobox_bench PUBLIC vibrobox_run)
