// The framing of a picture's cells: a tall cell stands in a tall frame and lies in a wide one;
// every cell is drawn at one scale whatever its drive's reach; the viewports are equal, side by
// side or stacked, with a label band above each.
#include <gtest/gtest.h>

#include "render/framing.h"
#include "render/renderer.h"

namespace {

render::Picture picture(int w, int h, int cells) {
  render::Picture p;
  p.width = w, p.height = h;
  for (int i = 0; i < cells; ++i) {
    render::CellView c;
    c.reach = i == 0 ? 1.0 : 0.0;  // a vibrated cell beside a static one
    p.cells.push_back(c);
  }
  return p;
}

// The box's size on screen (pixels across, along) in cell i's viewport.
std::pair<double, double> drawn_size(const render::Picture& p, int i) {
  const render::Camera cam = render::Renderer::cell_camera(p, i);
  const render::Viewport vp = render::Renderer::cell_viewport(p, i);
  const auto& b = p.cells[i].box;
  const Eigen::Vector2d o = render::project(cam, Eigen::Vector3d(0, 0, 0), vp.w, vp.h);
  const Eigen::Vector2d y = render::project(cam, Eigen::Vector3d(0, b.y(), 0), vp.w, vp.h);
  const Eigen::Vector2d z = render::project(cam, Eigen::Vector3d(0, 0, b.z()), vp.w, vp.h);
  return {(y - o).norm(), (z - o).norm()};
}

TEST(Framing, AutoStandsATallCellInATallFrameAndLaysItInAWideOne) {
  EXPECT_EQ(render::frame_cells(picture(900, 1000, 1)).preset, render::CameraPreset::Front);
  EXPECT_EQ(render::frame_cells(picture(1280, 720, 1)).preset, render::CameraPreset::Side);
  EXPECT_EQ(render::frame_cells(picture(320, 180, 1)).preset, render::CameraPreset::Side);
  EXPECT_EQ(render::frame_cells(picture(1920, 1080, 2)).preset, render::CameraPreset::Side);
  EXPECT_EQ(render::frame_cells(picture(1600, 900, 4)).preset, render::CameraPreset::Front);  // 4 side by side
  // Lying in a wide frame, the cell fills most of its width.
  const render::Picture wide = picture(1280, 720, 1);
  EXPECT_GT(drawn_size(wide, 0).second, 0.85 * 1280);
  // An explicit preset is kept.
  render::Picture front = wide;
  front.camera.preset = render::CameraPreset::Front;
  EXPECT_EQ(render::frame_cells(front).preset, render::CameraPreset::Front);
  EXPECT_LT(drawn_size(front, 0).first, 0.25 * 1280);
}

TEST(Framing, EveryCellAtOneScaleInEqualViewports) {
  for (const auto& [w, h, n] : {std::tuple{1280, 720, 2}, std::tuple{1000, 900, 2}, std::tuple{1601, 900, 3}}) {
    render::Picture p = picture(w, h, n);
    p.style.labels = true;
    const render::Framing f = render::frame_cells(p);
    ASSERT_EQ(f.viewports.size(), static_cast<size_t>(n));
    for (int i = 1; i < n; ++i) {
      EXPECT_EQ(f.viewports[i].w, f.viewports[0].w);
      EXPECT_EQ(f.viewports[i].h, f.viewports[0].h);
      // The static cell (no reach) as large as the vibrated one.
      EXPECT_NEAR(drawn_size(p, i).first, drawn_size(p, 0).first, 1e-3) << w << "x" << h;
      EXPECT_NEAR(drawn_size(p, i).second, drawn_size(p, 0).second, 1e-3) << w << "x" << h;
    }
    // Side by side or stacked, never overlapping, each under its label band.
    for (int i = 0; i < n; ++i) {
      const render::Viewport& v = f.viewports[i];
      EXPECT_GE(v.y, f.label_band);
      EXPECT_LE(v.x + v.w, w);
      EXPECT_LE(v.y + v.h, h - f.bottom_band);
      if (i == 0) continue;
      const render::Viewport& before = f.viewports[i - 1];
      if (f.stacked) {
        EXPECT_GE(v.y - f.label_band, before.y + before.h);
      } else {
        EXPECT_GE(v.x, before.x + before.w);
      }
    }
  }
}

}  // namespace
