// A picture's overlays at units that are not the paper's: a saw-tooth of b = 1.5, T = 2.4 (V_e =
// 2.5) shaking a 12 x 10 x 42 cell. The cell is drawn at its own size over the range its walls
// sweep (the amplitude), the phase inset is s / b over one period (in [-1, 1]), the text says the
// scene's V_e, and the colour legend spans the scene's default range, 2 V_e, in the units its
// title names (V_z). Values written by hand, compared to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/products/picture.h"
#include "app/scene/kernel_setup.h"
#include "app/scene/scene.h"
#include "render/overlay.h"

namespace {

const char* kScene = R"(name = "units"
[cell]
size = [12, 10, 42]
[gas]
N = 40
e = 0.8
[drive]
law = "sawtooth"
amplitude = 1.5
period = 2.4
[[image]]
phases = ["perigee"]
)";

struct Pictured {
  app::Scene scene;
  std::vector<sim::Vec3> r, v;
  render::Picture picture;
};

Pictured picture_at(double time, double offset, double direction) {
  Pictured p{app::parse_scene(kScene, "units.toml"), {}, {}, {}};
  sim::Kernel k = app::make_kernel(p.scene.cells.at(0));
  p.r = {sim::Vec3(6, 5, 21), sim::Vec3(3, 3, 10)};
  p.v = {sim::Vec3(0, 0, 2.5), sim::Vec3(1, 0, -5)};
  app::CellState c;
  c.r = p.r, c.v = p.v;
  c.time = time, c.phase = time / 2.4, c.offset = offset, c.direction = direction;
  std::vector<sim::Kernel*> kernels = {&k};
  p.picture = app::picture_of(p.scene, p.scene.images.at(0), kernels, std::vector<app::CellState>{c}, "perigee");
  return p;
}

TEST(PictureUnits, TheCellIsDrawnAtItsSizeOverTheRangeItsWallsSweep) {
  const Pictured p = picture_at(0.0, -1.5, 1.0);
  ASSERT_EQ(p.picture.cells.size(), 1u);
  const render::CellView& c = p.picture.cells[0];
  EXPECT_EQ(c.box, Eigen::Vector3d(12, 10, 42));
  EXPECT_NEAR(c.reach, 1.5, 1e-12);  // b: the view frames [-b, Lz + b]
  EXPECT_NEAR(c.wall_offset, -1.5, 1e-12);
}

TEST(PictureUnits, ThePhaseInsetIsSOverBOverOnePeriod) {
  const Pictured p = picture_at(0.6, 0.0, 1.0);
  ASSERT_EQ(p.picture.drive_curve.size(), 65u);
  for (int k = 0; k <= 64; ++k) {
    const double u = k / 64.0;  // t / T
    EXPECT_NEAR(p.picture.drive_curve[k], u <= 0.5 ? -1 + 4 * u : 3 - 4 * u, 1e-12) << k;
  }
  EXPECT_NEAR(p.picture.phase, 0.25, 1e-12);
}

TEST(PictureUnits, TheTextSaysTheScenesVeAndTheLegendSpansTwoVeInTheUnitsOfItsTitle) {
  const Pictured p = picture_at(0.0, -1.5, 1.0);
  ASSERT_EQ(p.picture.text.size(), 2u);
  EXPECT_EQ(p.picture.text[1], "e = 0.8   sawtooth   V_e = 2.5");
  EXPECT_EQ(p.picture.style.legend_title, "V_z");
  EXPECT_NEAR(p.picture.style.color_range, 5.0, 1e-12);  // 2 V_e
  const std::vector<std::string> ticks = {"\u22125", "\u22122.5", "0", "2.5", "5"};
  EXPECT_EQ(render::legend_ticks(p.picture.style), ticks);
  render::Style speed = p.picture.style;
  speed.color_by = render::ColorBy::Speed;  // a sequential map starts at 0
  const std::vector<std::string> from_zero = {"0", "1.25", "2.5", "3.75", "5"};
  EXPECT_EQ(render::legend_ticks(speed), from_zero);
}

}  // namespace
