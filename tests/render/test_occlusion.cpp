// Occlusion culling (render/occlusion.h): which balls are hidden on hand-built screens, and that
// leaving them out changes no pixel of a real gas's picture.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/occlusion.h"
#include "render/renderer.h"
#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using render::BallOnScreen;

// A wall of balls in a square grid of 16 pixels at view depth 0, the extra balls given after it.
std::vector<BallOnScreen> wall_and(std::vector<BallOnScreen> extra) {
  std::vector<BallOnScreen> b;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) b.push_back({8.0 + 16.0 * i, 8.0 + 16.0 * j, 0.0});
  b.insert(b.end(), extra.begin(), extra.end());
  return b;
}

TEST(Occlusion, ABallBehindTwoOverlappingWallsIsHiddenOneInFrontOrAsideIsNot) {
  // Two walls of balls 12 pixels in radius, the second shifted by half a spacing diagonally and
  // nearer (view units of radius 1): together their opaque discs (10.5 pixels with the margin)
  // leave no gap in the middle (8 pixels from the nearest centre at most).
  std::vector<BallOnScreen> front;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) front.push_back({16.0 + 16.0 * i, 16.0 + 16.0 * j, 1.5});
  std::vector<BallOnScreen> extra = front;
  extra.push_back({64.0, 64.0, -2.5});   // behind both, in the middle: hidden
  extra.push_back({64.0, 64.0, 5.0});    // in front of both: shows
  extra.push_back({200.0, 64.0, -2.5});  // behind, but beside the walls: shows
  extra.push_back({64.0, 64.0, 0.9});    // between, less than a radius behind the front wall: shows
  const auto b = wall_and(extra);
  const auto hidden = render::hidden_balls(b, 12.0, 1.0, 256, 256);
  const size_t n = b.size();
  EXPECT_EQ(hidden[n - 4], 1);
  EXPECT_EQ(hidden[n - 3], 0);
  EXPECT_EQ(hidden[n - 2], 0);
  EXPECT_EQ(hidden[n - 1], 0);
  // The front wall's balls all show (nothing is nearer than them but the one ball in front).
  for (size_t k = 64; k < 128; ++k) EXPECT_EQ(hidden[k], 0) << k;
}

TEST(Occlusion, ABallWhoseFrontReachesBeforeItsCoverShows) {
  // A complete cover (two offset walls of balls 12 pixels in radius, both at view depth 1): a
  // ball of radius 1 whose centre is 0.5 behind it has its front 0.5 before it, and shows; one
  // 1.5 behind is hidden.
  std::vector<BallOnScreen> b;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) b.push_back({8.0 + 16.0 * i, 8.0 + 16.0 * j, 1.0}), b.push_back({16.0 + 16.0 * i, 16.0 + 16.0 * j, 1.0});
  b.push_back({60.0, 60.0, 0.5});
  b.push_back({60.0, 60.0, -0.5});
  const auto hidden = render::hidden_balls(b, 12.0, 1.0, 256, 256);
  EXPECT_EQ(hidden[b.size() - 2], 0);
  EXPECT_EQ(hidden[b.size() - 1], 1);
}

TEST(Occlusion, OneWallAloneLeavesGapsSoNothingBehindItIsHidden) {
  // Touching discs in a square grid leave gaps at their corners, and the antialiased edge of a
  // ball reaches beyond its opaque disc: a single wall hides nothing.
  const auto b = wall_and({{64.0, 64.0, -3.0}, {72.0, 72.0, -3.0}});
  const auto hidden = render::hidden_balls(b, 8.0, 1.0, 256, 256);
  EXPECT_EQ(hidden[b.size() - 2], 0);
  EXPECT_EQ(hidden[b.size() - 1], 0);
}

TEST(Occlusion, LeavingTheHiddenBallsOutOfAGasChangesNoPixel) {
  // A real gas (the render benchmark's N = 4500 after 20 collisions per ball), in the default
  // orthographic view at 1080p, drawn with and without the culling: the same bytes.
  unsetenv("DISPLAY");
  auto ctx = render::make_context(render::Backend::Llvmpipe);
  render::Renderer renderer(*ctx);
  sim::GasParams gas;
  gas.n = 4500, gas.e = 0.8;
  sim::DriveParams drive;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({static_cast<uint64_t>(20 * gas.n)});
  const sim::Frame f = k.frame();
  std::vector<Eigen::Vector3d> r(f.positions.begin(), f.positions.end()), v(f.velocities.begin(), f.velocities.end());
  for (const bool labels : {false, true}) {
    render::Picture p;
    p.width = 1920, p.height = 1080, p.samples = 1;
    p.style.labels = labels;
    render::CellView cell;
    cell.positions = r, cell.velocities = v, cell.wall_offset = f.wall_offset, cell.reach = 1.0;
    p.cells = {cell, cell};  // two cells side by side: each its own viewport
    const render::Image culled = renderer.render(p);
    const size_t left_out = renderer.culled();
    p.cull_hidden = false;
    const render::Image all = renderer.render(p);
    EXPECT_EQ(renderer.culled(), 0u);
    EXPECT_GT(left_out, 200u) << "a gas of several layers hides some of its balls";
    ASSERT_EQ(culled.rgba.size(), all.rgba.size());
    size_t differ = 0;
    for (size_t i = 0; i < all.rgba.size(); ++i) differ += culled.rgba[i] != all.rgba[i];
    EXPECT_EQ(differ, 0u) << left_out << " balls left out";
  }
}

}  // namespace
