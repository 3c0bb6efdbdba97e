// Milliseconds per rendered frame, readback and overlays included, analytic edge antialiasing, on
// states taken from real runs: 1280x720 with N = 1200 and 1920x1080 with N = 4500, and a rough gas
// (beta = 0.5) at 1080p with its marking, coloured by spin; on each OpenGL backend this machine has
// (egl: a GPU, where there is one; llvmpipe: Mesa's software device through EGL; OSMesa).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <utility>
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

// The cases on one context, each line's name ending in the backend's (render.720p_N1200_egl).
void render_cases(std::ostream& out, render::GlContext& context, const char* backend) {
  struct Case {
    const char* name;
    int w, h, n;
    bool rough = false;
  };
  const Case cases[] = {{"render.720p_N1200", 1280, 720, 1200},
                        {"render.1080p_N4500", 1920, 1080, 4500},
                        {"render.1080p_N1200_rough", 1920, 1080, 1200, true}};
  render::Renderer renderer(context);
  for (const Case& c : cases) {
    sim::GasParams gas;
    gas.n = c.n;
    gas.e = 0.8;
    if (c.rough) gas.rough.beta = 0.5;
    sim::DriveParams drive;
    sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
    k.run({static_cast<uint64_t>(20 * c.n)});
    const sim::Frame f = k.frame();
    std::vector<Eigen::Vector3d> r(f.positions.begin(), f.positions.end());
    std::vector<Eigen::Vector3d> v(f.velocities.begin(), f.velocities.end());
    std::vector<Eigen::Vector3d> w(f.angular_velocities.begin(), f.angular_velocities.end());
    std::vector<Eigen::Quaterniond> q(f.orientations.begin(), f.orientations.end());
    render::Picture p;
    p.width = c.w, p.height = c.h, p.samples = 1;  // analytic edge antialiasing (the default)
    render::CellView cell;
    cell.positions = r, cell.velocities = v, cell.wall_offset = f.wall_offset, cell.reach = 1.0;
    cell.angular_velocities = w, cell.orientations = q;  // empty for a smooth gas
    if (c.rough) p.style.color_by = render::ColorBy::Spin;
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
    char line[160];
    std::snprintf(line, sizeof line, "%s_%s: %.3g ms/frame\n", c.name, backend, median(ms));
    out << line << std::flush;
  }
}

}  // namespace

void render(std::ostream& out, const Options&) {
  // egl: a GPU only (not available without one); llvmpipe: Mesa's software device through EGL.
  const std::pair<render::Backend, const char*> backends[] = {
      {render::Backend::Egl, "egl"}, {render::Backend::Llvmpipe, "llvmpipe"}, {render::Backend::Osmesa, "osmesa"}};
  for (const auto& [backend, name] : backends) {
    std::unique_ptr<render::GlContext> context;
    try {
      context = render::make_context(backend);
    } catch (const render::RenderError& e) {
      out << "render." << name << ": not available: " << e.what() << "\n";
      continue;
    }
    out << "render." << name << ": " << context->description() << "\n";
    render_cases(out, *context, name);
  }
}

}  // namespace bench
