// A cell's corner marks: the z arrow exactly where z lies across the frame, pointing along z as
// projected; the scale bar a round length in D at the view's scale, orthographic views only.
#include <gtest/gtest.h>

#include <vector>

#include "render/overlay.h"

namespace {

TEST(Overlay, ScaleBarIsTheLargestRoundLengthThatFits) {
  EXPECT_DOUBLE_EQ(render::scale_bar_length(14.8, 160.0), 10.0);  // 10.8 D fit: 10
  EXPECT_DOUBLE_EQ(render::scale_bar_length(14.8, 140.0), 5.0);   // 9.46 D: 5
  EXPECT_DOUBLE_EQ(render::scale_bar_length(3.0, 70.0), 20.0);    // 23.3 D: 20
  EXPECT_DOUBLE_EQ(render::scale_bar_length(100.0, 30.0), 0.2);   // 0.3 D: 0.2
  EXPECT_DOUBLE_EQ(render::scale_bar_length(10.0, 10.0), 1.0);    // exactly 1 D
  EXPECT_DOUBLE_EQ(render::scale_bar_length(0.0, 10.0), 0.0);
}

render::Picture cell_picture(render::CameraPreset preset, int width, int height, bool scale_bar) {
  render::Picture p;
  p.width = width, p.height = height;
  p.camera.preset = preset;
  p.style.scale_bar = scale_bar;
  p.cells.emplace_back();
  return p;
}

TEST(Overlay, TheZArrowShowsWhereZLiesAcrossAndPointsAlongIt) {
  // Side view: z across the frame, to the right.
  const render::CornerMarks side = render::corner_marks(cell_picture(render::CameraPreset::Side, 960, 540, false), 0);
  EXPECT_TRUE(side.z_arrow);
  EXPECT_NEAR(side.z.x(), 1.0, 1e-6);
  EXPECT_NEAR(side.z.y(), 0.0, 1e-6);
  EXPECT_EQ(side.scale, "");
  // Front view: z up the frame, no arrow.
  const render::CornerMarks front = render::corner_marks(cell_picture(render::CameraPreset::Front, 540, 960, false), 0);
  EXPECT_FALSE(front.z_arrow);
  EXPECT_NEAR(front.z.y(), -1.0, 1e-6);
  // No labels: no marks.
  render::Picture bare = cell_picture(render::CameraPreset::Side, 960, 540, true);
  bare.style.labels = false;
  EXPECT_FALSE(render::corner_marks(bare, 0).z_arrow);
  EXPECT_EQ(render::corner_marks(bare, 0).scale, "");
}

TEST(Overlay, TheScaleBarIsDrawnAtTheViewsScaleInOrthographicViewsOnly) {
  const render::Picture p = cell_picture(render::CameraPreset::Side, 960, 540, true);
  const render::CornerMarks m = render::corner_marks(p, 0);
  // The 60 D cell spans nearly the frame's 960 px: about 15 px per D, so 10 D (of at most 18% of it).
  EXPECT_EQ(m.scale, "10 D");
  EXPECT_GT(m.scale_pixels, 120.0);
  EXPECT_LT(m.scale_pixels, 0.18 * 960);
  render::Picture persp = p;
  persp.camera.perspective = true;
  persp.camera.preset = render::CameraPreset::Oblique;
  EXPECT_EQ(render::corner_marks(persp, 0).scale, "");
}

// Gravity's arrow: in a cell that has gravity only, pointing along -z on screen when gravity pulls
// towards the lower wall and along +z when it pulls the other way, in every view (z across the
// frame or up it).
TEST(Overlay, TheGArrowPointsTheWayGravityPullsInACellThatHasIt) {
  render::Picture side = cell_picture(render::CameraPreset::Side, 960, 540, false);
  EXPECT_FALSE(render::corner_marks(side, 0).g_arrow);
  side.cells[0].gravity = -1.0;
  const render::CornerMarks down = render::corner_marks(side, 0);
  EXPECT_TRUE(down.g_arrow);
  EXPECT_NEAR(down.g.x(), -1.0, 1e-6);  // z runs right: gravity pulls left
  side.cells[0].gravity = 0.5;
  EXPECT_NEAR(render::corner_marks(side, 0).g.x(), 1.0, 1e-6);
  render::Picture front = cell_picture(render::CameraPreset::Front, 540, 960, false);
  front.cells[0].gravity = -1.0;
  const render::CornerMarks up = render::corner_marks(front, 0);
  EXPECT_TRUE(up.g_arrow);
  EXPECT_FALSE(up.z_arrow);
  EXPECT_NEAR(up.g.y(), 1.0, 1e-6);  // z runs up the frame (y down): gravity pulls down it
}

}  // namespace
