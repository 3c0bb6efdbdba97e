// [gravity] in a scene: g as given, or from Γ = b ω² / |g| of the drive; per cell, falling back
// on the scene's; kept exactly by the resolved scene (a resumed run and a stored file rebuild the
// same kernel), and absent from it without gravity (the scene is then as before).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/scene/scene.h"

namespace {

TEST(GravityScene, GammaSetsGravityFromTheDrivesAmplitudeAndPeriod) {
  // b = 1.5, T = 3: b ω² = 1.5 (2π/3)^2; Γ = 6 gives g = -b ω² / 6, towards the lower wall.
  const app::Scene s = app::parse_scene(
      "[drive]\nlaw = \"sine\"\namplitude = 1.5\nperiod = 3.0\n[gravity]\ngamma = 6\n", "g.toml");
  const double omega = 2.0 * std::numbers::pi / 3.0;
  EXPECT_NEAR(s.cells[0].gas.gravity, -1.5 * omega * omega / 6.0, 1e-15);
  const app::Scene given = app::parse_scene("[gravity]\ng = 0.25\n", "h.toml");
  EXPECT_EQ(given.cells[0].gas.gravity, 0.25);  // along +z: towards the upper wall
}

TEST(GravityScene, TheResolvedSceneKeepsGravityToTheBitAndSaysNothingWithout) {
  const app::Scene s = app::parse_scene("[drive]\nlaw = \"biparabolic\"\n[gravity]\ngamma = 3.7\n", "g.toml");
  const app::Scene again = app::parse_scene(s.resolved_toml(), "again.toml");
  EXPECT_EQ(again.cells[0].gas.gravity, s.cells[0].gas.gravity);
  EXPECT_NE(s.resolved_toml().find("[gravity]"), std::string::npos);
  const app::Scene none = app::parse_scene("", "none.toml");
  EXPECT_EQ(none.cells[0].gas.gravity, 0.0);
  EXPECT_EQ(none.resolved_toml().find("gravity"), std::string::npos);
}

TEST(GravityScene, EachCellHasItsOwnGravityOrTheScenes) {
  const std::string cells =
      "[gravity]\ng = -1.0\n"
      "[[cell]]\nlabel = \"ground\"\n"
      "[[cell]]\nlabel = \"flight\"\n[cell.gravity]\ng = -0.01\n"
      "[[cell]]\nlabel = \"orbit\"\n[cell.gravity]\ng = 0.0\n";
  const app::Scene s = app::parse_scene(cells, "c.toml");
  ASSERT_EQ(s.cells.size(), 3u);
  EXPECT_EQ(s.cells[0].gas.gravity, -1.0);
  EXPECT_EQ(s.cells[1].gas.gravity, -0.01);
  EXPECT_EQ(s.cells[2].gas.gravity, 0.0);
  const app::Scene again = app::parse_scene(s.resolved_toml(), "again.toml");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(again.cells[i].gas.gravity, s.cells[i].gas.gravity) << i;
  // --set gravity.g sets every cell, as gas.N does: those that set it and those that fall back.
  const app::Scene set = app::parse_scene(cells, "c.toml", {"gravity.g=-2"});
  for (int i = 0; i < 3; ++i) EXPECT_EQ(set.cells[i].gas.gravity, -2.0) << i;
  const app::Scene one = app::parse_scene(cells, "c.toml", {"cell.3.gravity.g=-3"});
  EXPECT_EQ(one.cells[0].gas.gravity, -1.0);
  EXPECT_EQ(one.cells[2].gas.gravity, -3.0);
}

}  // namespace
