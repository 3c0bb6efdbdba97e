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

// [[gravity.jitter]]: a tone as given, a band's tones drawn from its seed, the entries summed in
// order; the resolved scene gives the same tones again, a band's seed written out.
TEST(GravityScene, JitterEntriesGiveTheirTonesAndTheResolvedSceneTheSameAgain) {
  const std::string text =
      "[gas]\nseed = 7\n[gravity]\ng = -0.01\n"
      "[[gravity.jitter]]\namplitude = 0.002\nfrequency = 0.37\nphase = 1.5\n"
      "[[gravity.jitter]]\nrms = 0.003\nband = [0.05, 0.5]\ntones = 16\n";
  const app::Scene s = app::parse_scene(text, "j.toml");
  const auto& tones = s.cells[0].gas.jitter;
  ASSERT_EQ(tones.size(), 17u);
  EXPECT_EQ(tones[0], (sim::Tone{0.002, 0.37, 1.5}));
  double square = 0.0;
  for (size_t k = 1; k < tones.size(); ++k) {
    EXPECT_GE(tones[k].frequency, 0.05);
    EXPECT_LT(tones[k].frequency, 0.5);
    square += 0.5 * tones[k].amplitude * tones[k].amplitude;
  }
  EXPECT_NEAR(std::sqrt(square), 0.003, 1e-15);
  const app::Scene again = app::parse_scene(s.resolved_toml(), "again.toml");
  EXPECT_EQ(again.cells[0].gas.jitter, tones);
  EXPECT_EQ(again.resolved_toml(), s.resolved_toml());  // the seed written out: a fixed point
  // A band without a seed draws from the gas's: another gas seed, other tones; with one, the same.
  const app::Scene other = app::parse_scene(text, "j.toml", {"gas.seed=8"});
  EXPECT_NE(other.cells[0].gas.jitter, tones);
  EXPECT_EQ(other.cells[0].gas.jitter[0], tones[0]);
  const std::string seeded = text + "seed = 3\n";
  EXPECT_EQ(app::parse_scene(seeded, "j.toml").cells[0].gas.jitter,
            app::parse_scene(seeded, "j.toml", {"gas.seed=8"}).cells[0].gas.jitter);
  // Without jitter the resolved scene says nothing of it.
  EXPECT_EQ(app::parse_scene("[gravity]\ng = -1.0\n", "g.toml").resolved_toml().find("jitter"), std::string::npos);
}

// Under jitter fixed walls move in the frame the kernel works in: the resting-contact guard, and
// with it gas.wall_rest_speed, applies to them; a cell without gravity may have jitter alone.
TEST(GravityScene, JitterMakesTheGuardApplyToFixedWalls) {
  const std::string jitter = "[[gravity.jitter]]\namplitude = 0.01\nfrequency = 2.0\n";
  const app::Scene s = app::parse_scene("[drive]\nlaw = \"static\"\n[gas]\nwall_rest_speed = 0.002\n" + jitter, "s.toml");
  EXPECT_EQ(s.cells[0].gas.wall_rest_speed, 0.002);
  EXPECT_EQ(s.cells[0].gas.gravity, 0.0);
  EXPECT_EQ(s.cells[0].gas.jitter.size(), 1u);
  EXPECT_THROW(app::parse_scene("[drive]\nlaw = \"static\"\n[gas]\nwall_rest_speed = 0.002\n", "s.toml"), app::SceneError);
}

}  // namespace
