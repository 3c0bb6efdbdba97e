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

void plot(std::ostream& out, const Options&) {
  const app::RunData run = paper_case();
  const std::string path = (std::filesystem::temp_directory_path() / "vibrobox_bench_plot.png").string();
  const std::vector<std::string> set = {"fig3a", "fig3b", "fig3c", "fig4a", "fig4b", "fig4c"};
  app::FigureStyle column;
  column.preset = app::FigurePreset::Column;
  std::vector<double> one, small, pdf, all;
  const std::string pdf_path = path.substr(0, path.size() - 3) + "pdf";
  // Milliseconds per figure of `figure` at `style` in `format`, over 10 figures.
  auto per_figure = [&](const app::FigureStyle& style, const std::string& file, const char* format) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 10; ++i) render::save_figure(app::make_figure("fig4a", {run}, style), file, format);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 10;
  };
  for (int r = 0; r < 7; ++r) {
    one.push_back(per_figure({}, path, "png"));
    small.push_back(per_figure(column, path, "png"));
    pdf.push_back(per_figure({}, pdf_path, "pdf"));
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& f : set) render::save_figure(app::make_figure(f, {run}), path, "png");
    all.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::filesystem::remove(path);
  std::filesystem::remove(pdf_path);
  char line[400];
  std::snprintf(line, sizeof line,
                "plot.fig4a_png: %.3g ms/figure (page style, 1400x868 px)\n"
                "plot.fig4a_png_column: %.3g ms/figure (column style, 1020x765 px)\n"
                "plot.fig4a_pdf: %.3g ms/figure (page style)\n"
                "plot.case_set_png: %.3g ms/set (%zu figures, page style)\n",
                median(one), median(small), median(pdf), median(all), set.size());
  out << line << std::flush;
}

}  // namespace bench
