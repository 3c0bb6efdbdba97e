#include "render/framing.h"

#include <algorithm>
#include <cmath>

#include "render/renderer.h"

namespace render {
namespace {

// Pixels per unit length when the cells get viewports of w x h and show `across` by `along`.
double scale_in(double w, double h, double across, double along) { return std::min(w / across, h / along); }

}  // namespace

CameraPreset auto_preset(const Eigen::Vector3d& extent, int cells, int width, int height, int label_band,
                         int bottom_band) {
  const int n = std::max(1, cells);
  const double room = height - bottom_band;
  // Upright: side by side, one label band above all; lying: stacked, a band above each.
  const double upright = scale_in(double(width) / n, room - label_band, extent.y(), extent.z());
  const double lying = scale_in(width, room / n - label_band, extent.z(), extent.y());
  // Upright (the paper's Fig. 1) unless lying draws them a quarter larger or more.
  return lying > upright * 1.25 ? CameraPreset::Side : CameraPreset::Front;
}

Framing frame_cells(const Picture& p) {
  Framing f;
  const int n = std::max<int>(1, static_cast<int>(p.cells.size()));
  // The common extent: the largest box, with the largest drive reach below and above.
  for (const CellView& c : p.cells) {
    f.extent = f.extent.cwiseMax(c.box);
    f.extent.z() = std::max(f.extent.z(), c.box.z() + 2 * c.reach);
  }
  if (p.cells.empty()) f.extent = Eigen::Vector3d(20, 20, 60);
  const bool legend = p.style.legend && p.style.color_by != ColorBy::Uniform;
  f.bottom_band = legend || !p.text.empty() ? static_cast<int>(p.height * 0.10) : 0;
  const int band = p.style.labels ? static_cast<int>(p.height * 0.08) : 0;
  f.preset = p.camera.preset;
  if (f.preset == CameraPreset::Auto)
    f.preset = auto_preset(f.extent, n, p.width, p.height, band, f.bottom_band);
  f.stacked = f.preset == CameraPreset::Side && n > 1;
  const int room = std::max(n, p.height - f.bottom_band);
  if (f.stacked) {
    // Rows of equal height, each with its own label band (at most a third of the row).
    const int row = room / n;
    f.label_band = p.style.labels ? std::min(band, row / 3) : 0;
    for (int i = 0; i < n; ++i) f.viewports.push_back({0, i * row + f.label_band, p.width, std::max(1, row - f.label_band)});
  } else {
    // Columns of equal width, centred, under one label band.
    const int col = p.width / n, left = (p.width - n * col) / 2;
    f.label_band = band;
    for (int i = 0; i < n; ++i) f.viewports.push_back({left + i * col, band, col, std::max(1, room - band)});
  }
  return f;
}

Renderer::Viewport Renderer::cell_viewport(const Picture& p, int i) { return frame_cells(p).viewports.at(i); }

Camera Renderer::cell_camera(const Picture& p, int i) {
  const Framing f = frame_cells(p);
  const CellView& c = p.cells[i];
  const Viewport& vp = f.viewports.at(i);
  // Every cell frames the common extent, centred on its own box: one scale for all.
  const Eigen::Vector3d centre = 0.5 * c.box;
  CameraSpec spec = p.camera;
  spec.preset = f.preset;
  return make_camera(spec, centre - 0.5 * f.extent, centre + 0.5 * f.extent, vp.w, vp.h);
}

}  // namespace render
