// The camera presets frame the cell: every corner of the box in the picture, and the box filling
// most of it along the tighter direction (a camera that frames it at half the size, or cuts it,
// fails), for wide and tall pictures, orthographic and perspective.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "render/camera.h"

namespace {

struct Framing {
  double fill = 0.0;  // the box's projected extent over the picture's, the larger of x and y
  bool inside = true;
};

Framing framing(const render::CameraSpec& spec, int width, int height) {
  const Eigen::Vector3d lo(0, 0, 0), hi(20, 20, 60);
  const render::Camera cam = render::make_camera(spec, lo, hi, width, height);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  Framing f;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector2d q = render::project(cam, p, width, height);
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    f.inside = f.inside && q.x() >= 0 && q.x() <= width && q.y() >= 0 && q.y() <= height;
  }
  f.fill = std::max((x1 - x0) / width, (y1 - y0) / height);
  return f;
}

TEST(Camera, PresetsFrameTheWholeCellAndFillThePicture) {
  for (const render::CameraPreset preset :
       {render::CameraPreset::Front, render::CameraPreset::Side, render::CameraPreset::Oblique}) {
    for (const bool perspective : {false, true}) {
      for (const auto& [w, h] : {std::pair{800, 600}, std::pair{600, 900}, std::pair{1920, 1080}}) {
        render::CameraSpec spec;
        spec.preset = preset;
        spec.perspective = perspective;
        const Framing f = framing(spec, w, h);
        const std::string what = std::to_string(static_cast<int>(preset)) + (perspective ? " perspective " : " ") + std::to_string(w) + "x" +
                                 std::to_string(h);
        EXPECT_TRUE(f.inside) << what;
        // Each view fits the box's corners with a 4% margin.
        EXPECT_GT(f.fill, 0.9) << what;
        EXPECT_LE(f.fill, 1.0) << what;
      }
    }
  }
}

}  // namespace
