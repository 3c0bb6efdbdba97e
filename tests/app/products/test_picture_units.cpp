// A picture's overlays at units that are not the paper's: a saw-tooth of b = 1.5, T = 2.4 (V_e =
// 2.5) shaking a 12 x 10 x 42 cell. The cell is drawn at its own size over the range its walls
// sweep (the amplitude), the phase inset is s / b over one period (in [-1, 1]), the text says the
// scene's V_e, and the colour legend spans the scene's default range, 2 V_e, in the units its
// title names (V_z). Values written by hand, compared to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/products/picture.h"
#include "app/scene/kernel_setup.h"
#include "app/scene/scene.h"
#include "render/overlay.h"
#include "sim/drive.h"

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
  const Pictured p = picture_at(6.0, -1.5, 1.0);
  ASSERT_EQ(p.picture.text.size(), 2u);
  // The time in drive periods (T = 2.4), the simulated time beside it, the phase and moment.
  EXPECT_EQ(p.picture.text[0], "t / T = 2.50, t = 6.00   phase 2.50 (perigee)");
  EXPECT_EQ(p.picture.text[1], "e = 0.8   sawtooth   V_e = 2.5");
  EXPECT_EQ(p.picture.style.legend_title, "V_z / V_e");
  EXPECT_NEAR(p.picture.style.color_range, 5.0, 1e-12);  // 2 V_e, in the scene's units
  // Ticked in V_e: the range over V_e = 2.5.
  const std::vector<std::string> ticks = {"\u22122", "\u22121", "0", "1", "2"};
  EXPECT_EQ(render::legend_ticks(p.picture.style), ticks);
  render::Style speed = p.picture.style;
  speed.color_by = render::ColorBy::Speed;  // a sequential map starts at 0
  const std::vector<std::string> from_zero = {"0", "0.5", "1", "1.5", "2"};
  EXPECT_EQ(render::legend_ticks(speed), from_zero);
}

// The text of a scene as read, for one state of its cells (at t, phase t / T).
render::Picture picture_of_text(const std::string& text, double t) {
  const app::Scene s = app::parse_scene(text, "x.toml");
  std::vector<std::unique_ptr<sim::WallLaw>> laws;
  std::vector<const sim::WallLaw*> views;
  std::vector<app::CellState> cells;
  static const std::vector<sim::Vec3> r = {sim::Vec3(5, 5, 5), sim::Vec3(9, 9, 30)}, v = {sim::Vec3(0, 0, 1), sim::Vec3(1, 0, 0)};
  for (const auto& c : s.cells) {
    laws.push_back(sim::make_wall_law(c.drive, c.gas.box.z()));
    views.push_back(laws.back().get());
    app::CellState st;
    st.r = r, st.v = v, st.time = t, st.phase = std::fmod(t / c.drive.period, 1.0);
    cells.push_back(st);
  }
  return app::picture_of(s, s.images.at(0), views, cells, "apogee");
}

// Thermal and static walls have no phase: the text gives the time alone, no phase, no apogee,
// and no inset; a spin legend is in V_e / D.
TEST(PictureUnits, WallsThatDoNotMoveShowNoPhase) {
  for (const char* law : {"thermal", "static"}) {
    const render::Picture p = picture_of_text(std::string("[gas]\nN = 2\nbeta = 0.5\n[drive]\nlaw = \"") + law +
                                                  "\"\n[[image]]\ncolor = \"spin\"\n", 7.25);
    ASSERT_EQ(p.text.size(), 2u) << law;
    EXPECT_EQ(p.text[0], "t = 7.25") << law;
    EXPECT_TRUE(p.drive_curve.empty()) << law;
    EXPECT_LT(p.phase, 0.0) << law;
    EXPECT_EQ(p.style.legend_title, "|ω| D / V_e") << law;
  }
}

// Several cells: each caption names its drive and, where its walls move, its phase and its own
// inset of its law; the shared line says the time, with no inset of its own.
TEST(PictureUnits, EachCellSaysItsOwnPhaseOnlyWhereItsWallsMove) {
  const std::string two = "[[cell]]\n[cell.gas]\nN = 2\n[[cell]]\n[cell.gas]\nN = 2\n[cell.drive]\nlaw = \"";
  const render::Picture mixed = picture_of_text(two + "thermal\"\n[[image]]\n", 3.0);
  ASSERT_EQ(mixed.cells.size(), 2u);
  EXPECT_NE(mixed.cells[0].caption.find("phase 0.75"), std::string::npos) << mixed.cells[0].caption;
  EXPECT_EQ(mixed.cells[1].caption.find("phase"), std::string::npos) << mixed.cells[1].caption;
  EXPECT_EQ(mixed.text.at(0), "t / T = 0.75, t = 3.00 (apogee)");
  EXPECT_TRUE(mixed.drive_curve.empty());
  EXPECT_EQ(mixed.cells[0].drive_curve.size(), 65u);
  EXPECT_NEAR(mixed.cells[0].drive_curve[16], 0.0, 1e-12);  // the saw-tooth: -1 at 0, 0 at T/4, 1 at T/2
  EXPECT_NEAR(mixed.cells[0].drive_curve[32], 1.0, 1e-12);
  EXPECT_NEAR(mixed.cells[0].phase, 0.75, 1e-12);
  EXPECT_TRUE(mixed.cells[1].drive_curve.empty());  // thermal walls: none
  EXPECT_LT(mixed.cells[1].phase, 0.0);
  // Each cell its own law: a bi-parabola beside a saw-tooth.
  const render::Picture two_laws = picture_of_text(two + "biparabolic\"\n[[image]]\n", 3.0);
  EXPECT_NE(two_laws.cells[0].drive_curve, two_laws.cells[1].drive_curve);
  EXPECT_TRUE(two_laws.drive_curve.empty());
}

}  // namespace

namespace {

// A stored orientation is read as (w, x, y, z) from its own four numbers, and only those: the
// next stored one (here not a unit quaternion's first number) is not touched, whichever of the
// four is the largest.
TEST(StoredOrientation, ReadsItsOwnFourComponentsInWxyzOrder) {
  const double s = std::sqrt(0.25);
  const double stored[] = {0.5, -0.5, 0.5, -s, 7.0, 7.0, 7.0, 7.0};
  const Eigen::Quaterniond q = app::stored_orientation(stored, "test");
  EXPECT_EQ(q.w(), 0.5);
  EXPECT_EQ(q.x(), -0.5);
  EXPECT_EQ(q.y(), 0.5);
  EXPECT_EQ(q.z(), -s);
  const double off[] = {0.6, 0.0, 0.0, 0.6};
  try {
    app::stored_orientation(off, "an orientation");
    ADD_FAILURE() << "a quaternion of norm 0.85 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("an orientation is not a unit quaternion", 0), 0u) << e.what();
  }
}

}  // namespace
