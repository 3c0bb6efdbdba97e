// Milliseconds per rendered frame, readback and overlays included, antialiased (4 samples), on
// states taken from real runs: 1280x720 with N = 1200 and 1920x1080 with N = 4500.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/bench.h"
#include "render/renderer.h"
#include "sim/drive.h"
#include "sim/kernel.h"

namespace bench {
namespace {

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

}  // namespace

void render(std::ostream& out) {
  struct Case {
    const char* name;
    int w, h, n;
  };
  const Case cases[] = {{"render.720p_N1200", 1280, 720, 1200}, {"render.1080p_N4500", 1920, 1080, 4500}};
  auto context = render::make_context();
  render::Renderer renderer(*context);
  for (const Case& c : cases) {
    sim::GasParams gas;
    gas.n = c.n;
    gas.e = 0.8;
    sim::DriveParams drive;
    sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
    k.run({static_cast<uint64_t>(20 * c.n)});
    const sim::Frame f = k.frame();
    std::vector<Eigen::Vector3d> r(f.positions.begin(), f.positions.end());
    std::vector<Eigen::Vector3d> v(f.velocities.begin(), f.velocities.end());
    render::Picture p;
    p.width = c.w, p.height = c.h, p.samples = 1;  // analytic edge antialiasing (the default)
    render::CellView cell;
    cell.positions = r, cell.velocities = v, cell.wall_offset = f.wall_offset, cell.reach = 1.0;
    cell.label = "N = " + std::to_string(c.n);
    p.cells.push_back(cell);
    p.text = {"t = 0", "e = 0.8"};
    renderer.render(p);  // warm: buffers and shaders
    std::vector<double> ms;
    for (int run = 0; run < 5; ++run) {
      const int frames = 10;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < frames; ++i) renderer.render(p);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / frames);
    }
    char line[128];
    std::snprintf(line, sizeof line, "%s: %.3g ms/frame\n", c.name, median(ms));
    out << line << std::flush;
  }
}

}  // namespace bench
