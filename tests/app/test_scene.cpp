// Scene reading: defaults, overrides, the resolved scene, the shipped scenes, and the corpus of
// bad scenes (tests/data/bad/, one mistake each, its expected message on the first line).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "app/param_reader.h"
#include "app/scene.h"
#include "app/sweep.h"

namespace {

namespace fs = std::filesystem;

TEST(Scene, DefaultsAreThePapersCase) {
  const app::Scene s = app::parse_scene("", "empty.toml");
  EXPECT_EQ(s.name, "empty");
  EXPECT_EQ(s.gas.n, 1200);
  EXPECT_DOUBLE_EQ(s.gas.e, 0.8);
  EXPECT_EQ(s.drive.law, "sawtooth");
  EXPECT_DOUBLE_EQ(s.drive.v_scale(), 1.0);
  EXPECT_DOUBLE_EQ(s.gas.t_init, 1.0);  // V_e^2
  EXPECT_EQ(s.run.collisions, 120000u);  // 100 N
  EXPECT_EQ(s.run.snapshot_every, 120u);  // N / 10
  EXPECT_EQ(s.gas.box, sim::Vec3(20, 20, 60));
}

// The guards' defaults scale with the drive: wall_rest_speed is 1e-3 V_e, tc 1e-6.
TEST(Scene, GuardDefaultsScaleWithTheDrive) {
  const app::Scene a = app::parse_scene("", "a.toml");
  EXPECT_DOUBLE_EQ(a.gas.wall_rest_speed, 1e-3);
  EXPECT_DOUBLE_EQ(a.gas.tc, 1e-6);
  const app::Scene b = app::parse_scene("[drive]\nperiod = 2.0\namplitude = 3.0\n", "b.toml");
  EXPECT_DOUBLE_EQ(b.drive.v_scale(), 6.0);
  EXPECT_DOUBLE_EQ(b.gas.wall_rest_speed, 6e-3);
}

// --set in a scene of several cells: a scene-wide key sets every cell, whether the cells set it
// themselves or fall back on the scene's table; cell.K.key sets one (the README's claim).
TEST(Scene, SetInAMultiCellSceneSetsEveryCellOrOne) {
  const std::string fig1 = std::string(VIBROBOX_SOURCE_DIR) + "/scenes/fig1.toml";
  const app::Scene all = app::load_scene(fig1, {"gas.N=500", "gas.e=0.5"});
  ASSERT_EQ(all.cells.size(), 3u);
  for (const auto& c : all.cells) {
    EXPECT_EQ(c.gas.n, 500);
    EXPECT_DOUBLE_EQ(c.gas.e, 0.5);
  }
  const app::Scene one = app::load_scene(fig1, {"cell.2.gas.N=700"});
  EXPECT_EQ(one.cells[0].gas.n, 1200);
  EXPECT_EQ(one.cells[1].gas.n, 700);
  EXPECT_EQ(one.cells[2].gas.n, 400);
  // One cell sets N, the other falls back on [gas].
  const std::string mixed = "[gas]\nN = 100\n[run]\ncollisions = 100\n[[cell]]\ngas.N = 200\n[[cell]]\nlabel = \"b\"\n";
  const app::Scene m = app::parse_scene(mixed, "m.toml", {"gas.N=300"});
  EXPECT_EQ(m.cells[0].gas.n, 300);
  EXPECT_EQ(m.cells[1].gas.n, 300);
}

// run.quality: the presets of the run length and of movies (scenes/README.md).
TEST(Scene, QualityPresetsSetRunLengthAndMovieLook) {
  const std::string movie = "[gas]\nN = 500\n[[movie]]\nduration = 1.0\n";
  const app::Scene plain = app::parse_scene(movie, "p.toml");
  const app::Scene draft = app::parse_scene("[run]\nquality = \"draft\"\n" + movie, "d.toml");
  const app::Scene paper = app::parse_scene("[run]\nquality = \"paper\"\n" + movie, "q.toml");
  EXPECT_EQ(plain.run.collisions, 50000u);  // 100 N, the paper's protocol
  EXPECT_EQ(draft.run.collisions, 10000u);  // 20 N
  EXPECT_EQ(paper.run.collisions, 50000u);
  for (const app::Scene* s : {&plain, &draft}) {
    const app::MovieSpec& m = s->movies.at(0);
    EXPECT_EQ(m.look.width, 1280);
    EXPECT_EQ(m.look.height, 720);
    EXPECT_EQ(m.crf, 23);
    EXPECT_EQ(m.preset, "veryfast");
  }
  const app::MovieSpec& m = paper.movies.at(0);
  EXPECT_EQ(m.look.width, 1920);
  EXPECT_EQ(m.look.height, 1080);
  EXPECT_EQ(m.crf, 18);
  EXPECT_EQ(m.preset, "slow");
}

TEST(Scene, OverridesTakeTomlValuesOrBareWords) {
  const app::Scene s = app::parse_scene("[gas]\nN = 100\n", "x.toml",
                                        {"gas.N=500", "drive.law=biparabolic", "gas.e=0.9",
                                         "run.collisions=1000", "run.sampling=time"});
  EXPECT_EQ(s.gas.n, 500);
  EXPECT_EQ(s.drive.law, "biparabolic");
  EXPECT_DOUBLE_EQ(s.gas.e, 0.9);
  EXPECT_EQ(s.run.collisions, 1000u);
  ASSERT_TRUE(s.run.snapshot_dt.has_value());
  EXPECT_DOUBLE_EQ(*s.run.snapshot_dt, 0.4);  // T / 10
}

TEST(Scene, BadOverridesAreRefused) {
  EXPECT_THROW(app::parse_scene("", "x.toml", {"gas.N"}), app::SceneError);
  try {
    app::parse_scene("", "x.toml", {"gas.N=0"});
    FAIL();
  } catch (const app::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("--set gas.N=0"), std::string::npos) << e.what();
  }
}

TEST(Scene, ResolvedSceneReadsBackToTheSameScene) {
  const app::Scene a = app::parse_scene("[drive]\nlaw = \"thermal\"\nT0 = 2.0\n", "x.toml");
  const app::Scene b = app::parse_scene(a.resolved_toml(), "x.toml");
  EXPECT_EQ(a.resolved_toml(), b.resolved_toml());
  EXPECT_DOUBLE_EQ(b.drive.t_upper, 4.0);  // T1 defaults to 2 T0
  bool found = false;
  for (const auto& [key, value] : a.flattened())
    if (key == "gas.N") found = std::get<int64_t>(value) == 1200;
  EXPECT_TRUE(found);
}

TEST(Scene, ShippedScenesAreValid) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(VIBROBOX_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    if (app::is_sweep_file(entry.path().string())) {
      EXPECT_NO_THROW(app::load_sweep(entry.path().string())) << entry.path();
      continue;
    }
    EXPECT_NO_THROW(app::load_scene(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(Scene, EveryBadSceneIsRefusedWithItsMessage) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(VIBROBOX_SOURCE_DIR "/tests/data/bad")) {
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << entry.path();
    const std::string expected = first.substr(10);
    try {
      app::load_scene(entry.path().string());
      ADD_FAILURE() << entry.path() << " was accepted";
    } catch (const app::SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(expected), std::string::npos) << "got: " << what;
      // Located: the file, a line and a column.
      const std::regex located(".*" + entry.path().filename().string() + ":[0-9]+:[0-9]+: .*");
      EXPECT_TRUE(std::regex_match(what, located)) << what;
    }
    ++n;
  }
  EXPECT_GE(n, 20);
}

}  // namespace
