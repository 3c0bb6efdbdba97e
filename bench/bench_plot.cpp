// Milliseconds per figure, PNG encoding included: fig4a (8 curves, 900x600) and the figure set of
// one case (fig3a, 3b, 3c, 4a, 4b, 4c), from statistics of a real run held in memory.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/products/figures.h"
#include "bench/bench.h"
#include "sim/kernel.h"

namespace bench {
namespace {

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

app::RunData paper_case() {
  sim::GasParams gas;
  gas.e = 0.8;
  sim::DriveParams drive;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({24000});
  sim::StatsConfig c;
  c.pdf_z = {2, 6, 10, 14, 18, 22, 26, 30, 42, 54};
  sim::StatsAccumulator acc(c);
  k.subscribe(sim::SamplingRule::collisions(120), [&](const sim::Frame& f) { acc.add(f); });
  k.run({120000});
  app::RunData r;
  r.stats = acc.result();
  r.drive = drive;
  r.title = "ST Sym, N = 1200, e = 0.8";
  return r;
}

}  // namespace

void plot(std::ostream& out) {
  const app::RunData run = paper_case();
  const std::string path = (std::filesystem::temp_directory_path() / "vibrobox_bench_plot.png").string();
  const std::vector<std::string> set = {"fig3a", "fig3b", "fig3c", "fig4a", "fig4b", "fig4c"};
  std::vector<double> one, all;
  for (int r = 0; r < 7; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 10; ++i) render::save_figure(app::make_figure("fig4a", {run}), path, "png");
    one.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 10);
    t0 = std::chrono::steady_clock::now();
    for (const auto& f : set) render::save_figure(app::make_figure(f, {run}), path, "png");
    all.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::filesystem::remove(path);
  char line[160];
  std::snprintf(line, sizeof line, "plot.fig4a_png: %.3g ms/figure\nplot.case_set_png: %.3g ms/set (%zu figures)\n",
                median(one), median(all), set.size());
  out << line << std::flush;
}

}  // namespace bench
