// Scene reading: defaults, overrides, the resolved scene, the shipped scenes, and the corpus of
// bad scenes (tests/data/bad/, one mistake each, its expected message on the first line).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "app/scene/param_reader.h"
#include "app/scene/kernel_setup.h"
#include "app/scene/scene.h"
#include "app/study/sweep.h"

namespace {

namespace fs = std::filesystem;

TEST(Scene, DefaultsAreThePapersCase) {
  const app::Scene s = app::parse_scene("", "empty.toml");
  EXPECT_EQ(s.name, "empty");
  EXPECT_EQ(s.gas.n, 1200);
  EXPECT_DOUBLE_EQ(s.gas.e, 0.8);
  EXPECT_EQ(s.drive.law, sim::Law::Sawtooth);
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

// run.collisions_per_ball: N times it, in each cell by its own N, the snapshots' default
// following; not with run.collisions, not for a single ball.
TEST(Scene, CollisionsPerBallScaleWithEachCellsN) {
  const app::Scene s = app::parse_scene("[gas]\nN = 300\n[run]\ncollisions_per_ball = 1000\n", "c.toml");
  EXPECT_EQ(s.run.collisions, 300000u);
  EXPECT_EQ(s.run.snapshot_every, 30u);
  const app::Scene swept = app::parse_scene("[run]\ncollisions_per_ball = 7\n", "s.toml", {"gas.N=4500"});
  EXPECT_EQ(swept.run.collisions, 31500u);
  const app::Scene cells = app::parse_scene(
      "[run]\ncollisions_per_ball = 10\n[[cell]]\ngas.N = 200\n[[cell]]\ngas.N = 50\n", "m.toml");
  EXPECT_EQ(cells.cells[0].run.collisions, 2000u);
  EXPECT_EQ(cells.cells[1].run.collisions, 500u);
  // The resolved scene says the length it ran: N times the key, which it does not repeat.
  const app::Scene again = app::parse_scene(s.resolved_toml(), "again.toml");
  EXPECT_EQ(again.run.collisions, 300000u);
  EXPECT_THROW(app::parse_scene("[run]\ncollisions = 5\ncollisions_per_ball = 5\n", "b.toml"), app::SceneError);
  EXPECT_THROW(app::parse_scene("[gas]\nN = 1\n[run]\ncollisions_per_ball = 5\n", "o.toml"), app::SceneError);
  EXPECT_THROW(app::parse_scene("[run]\ncollisions_per_ball = 0\n", "z.toml"), app::SceneError);
}

TEST(Scene, OverridesTakeTomlValuesOrBareWords) {
  const app::Scene s = app::parse_scene("[gas]\nN = 100\n", "x.toml",
                                        {"gas.N=500", "drive.law=biparabolic", "gas.e=0.9",
                                         "run.collisions=1000", "run.sampling=time"});
  EXPECT_EQ(s.gas.n, 500);
  EXPECT_EQ(s.drive.law, sim::Law::Biparabolic);
  EXPECT_DOUBLE_EQ(s.gas.e, 0.9);
  EXPECT_EQ(s.run.collisions, 1000u);
  ASSERT_TRUE(s.run.snapshot_dt.has_value());
  EXPECT_DOUBLE_EQ(*s.run.snapshot_dt,
                   4.0 / (9.0 + 0.6180339887498949));  // T / (9 + golden conjugate)
  EXPECT_TRUE(s.warnings.empty());
}

// The default time between snapshots is no simple fraction of the drive period, for every law
// (static and thermal walls take drive.period); a user's that is gets a located warning, not an
// error, on a moving wall only.
TEST(Scene, SnapshotsInTimeDoNotLockToTheDrive) {
  for (const char* law : {"sawtooth", "biparabolic", "sine", "static", "thermal"}) {
    const app::Scene s = app::parse_scene(
        "", "x.toml", {std::string("drive.law=") + law, "drive.period=2.5", "run.sampling=time"});
    const double x = *s.run.snapshot_dt / 2.5;
    for (int q = 1; q <= 1000; ++q)
      ASSERT_GT(std::abs(q * x - std::round(q * x)), 4e-4) << law << " q = " << q;
    EXPECT_TRUE(s.warnings.empty()) << law;
    // The resolved scene holds it, and reads back without a warning.
    EXPECT_TRUE(app::parse_scene(s.resolved_toml(), "x.toml").warnings.empty()) << law;
  }
  const app::Scene locked =
      app::parse_scene("[run]\nsampling = \"time\"\nsnapshot_dt = 0.4\n", "x.toml");
  ASSERT_EQ(locked.warnings.size(), 1u);
  const std::string& w = locked.warnings[0];
  EXPECT_EQ(w.find("x.toml:3:15: run.snapshot_dt = 0.4"), 0u) << w;
  EXPECT_NE(w.find(": 1/10 of the drive period T = 4: "), std::string::npos) << w;
  EXPECT_NE(w.find("only 10 phases"), std::string::npos) << w;
  EXPECT_NE(w.find("0.4158854091"), std::string::npos) << w;  // what to use instead
  EXPECT_EQ(
      app::parse_scene("", "x.toml", {"run.sampling=time", "run.snapshot_dt=1.3"})
          .warnings.at(0)
          .find("--set run.snapshot_dt=1.3: run.snapshot_dt = 1.3: 13/40 of the drive period"),
      0u);
  EXPECT_NE(app::parse_scene("", "x.toml", {"run.sampling=time", "run.snapshot_dt=8"})
                .warnings.at(0)
                .find("only one phase of the drive (stroboscopic)"),
            std::string::npos);
  // Not said: fixed walls, snapshots on collisions, a spacing no fraction approximates.
  EXPECT_TRUE(app::parse_scene("", "x.toml",
                               {"drive.law=thermal", "run.sampling=time", "run.snapshot_dt=0.4"})
                  .warnings.empty());
  // Snapshots on collisions: a spacing in time does not apply, and is refused as such.
  try {
    app::parse_scene("", "x.toml", {"run.snapshot_dt=0.4"});
    ADD_FAILURE() << "run.snapshot_dt accepted with sampling = collisions";
  } catch (const app::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("applies to sampling = \"time\" only"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(app::parse_scene("", "x.toml", {"run.sampling=time", "run.snapshot_dt=0.1047197551"})
                  .warnings.empty());
  // Several cells sharing [run]: said once.
  const app::Scene two = app::parse_scene(
      "[run]\nsampling = \"time\"\nsnapshot_dt = 0.5\n[[cell]]\n[[cell]]\n[cell.gas]\nN = 300\n",
      "x.toml");
  EXPECT_EQ(two.warnings.size(), 1u);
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
  EXPECT_TRUE(a == b);  // every setting, compared as values
  EXPECT_DOUBLE_EQ(b.drive.t_upper, 4.0);  // T1 defaults to 2 T0
  bool found = false;
  for (const auto& [key, value] : a.flattened())
    if (key == "gas.N") found = std::get<int64_t>(value) == 1200;
  EXPECT_TRUE(found);
}

// Cells of different heights each bin their own: bins = Lz - 1, the paper's pdf positions as
// fractions of that cell's height, the speed range from that cell's drive; explicit keys apply to
// every cell (validated against each), a [[cell]]'s own stats table wins; the resolved scene
// reads back to the same binning.
TEST(Scene, EachCellBinsItsOwnHeight) {
  const std::string text =
      "[[cell]]\nsize = [20, 20, 60]\n[[cell]]\nsize = [20, 20, 30]\n[cell.drive]\nlaw = "
      "\"biparabolic\"\n";
  const app::Scene s = app::parse_scene(text, "x.toml");
  ASSERT_EQ(s.cells.size(), 2u);
  const app::StatsSettings &a = s.cells[0].stats, &b = s.cells[1].stats;
  EXPECT_EQ(a.bins, 59);
  EXPECT_EQ(b.bins, 29);
  ASSERT_EQ(b.pdf_z.size(), 10u);
  EXPECT_DOUBLE_EQ(b.pdf_z.front(), 1.0);  // L/30
  EXPECT_DOUBLE_EQ(b.pdf_z.back(), 27.0);  // 9L/10
  EXPECT_DOUBLE_EQ(a.pdf_z.back(), 54.0);
  EXPECT_DOUBLE_EQ(a.pdf_vmax, 7.0);  // saw-tooth: 2 V_e + 5 V_e
  EXPECT_DOUBLE_EQ(b.pdf_vmax, 9.0);  // bi-parabola: 2 x 2 V_e + 5 V_e
  EXPECT_EQ(a.pdf_bins, 140);
  EXPECT_EQ(b.pdf_bins, 180);
  const sim::StatsConfig c = app::stats_config(s.cells[1]);
  EXPECT_DOUBLE_EQ(c.height, 30.0);
  EXPECT_EQ(c.bins, 29);
  EXPECT_EQ(c.pdf_z, b.pdf_z);
  EXPECT_DOUBLE_EQ(c.pdf_vmax, 9.0);
  // The resolved scene: the binning in each [[cell]], and the same again when read back.
  const app::Scene again = app::parse_scene(s.resolved_toml(), "x.toml");
  EXPECT_EQ(again.resolved_toml(), s.resolved_toml());
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.cells[i].stats.bins, s.cells[i].stats.bins);
    EXPECT_EQ(again.cells[i].stats.pdf_z, s.cells[i].stats.pdf_z);
    EXPECT_EQ(again.cells[i].stats.pdf_bins, s.cells[i].stats.pdf_bins);
    EXPECT_DOUBLE_EQ(again.cells[i].stats.pdf_vmax, s.cells[i].stats.pdf_vmax);
  }
  // ...and an override of the whole scene still reaches every cell of the resolved one.
  const app::Scene set = app::parse_scene(s.resolved_toml(), "x.toml", {"stats.bins=20"});
  EXPECT_EQ(set.cells[0].stats.bins, 20);
  EXPECT_EQ(set.cells[1].stats.bins, 20);
  const app::Scene n500 = app::parse_scene(s.resolved_toml(), "x.toml", {"gas.N=500"});
  EXPECT_EQ(n500.cells[0].gas.n, 500);
  EXPECT_EQ(n500.cells[1].gas.n, 500);
  // Explicit keys apply to every cell; a cell's own wins.
  const app::Scene explicit_bins =
      app::parse_scene(text + "[stats]\nbins = 12\npdf_z = [3.0, 20.0]\n", "x.toml");
  EXPECT_EQ(explicit_bins.cells[1].stats.bins, 12);
  EXPECT_EQ(explicit_bins.cells[1].stats.pdf_z, (std::vector<double>{3.0, 20.0}));
  const app::Scene own = app::parse_scene(text + "[cell.stats]\nbins = 7\n", "x.toml");
  EXPECT_EQ(own.cells[0].stats.bins, 59);
  EXPECT_EQ(own.cells[1].stats.bins, 7);
  // An explicit position outside a cell: refused, naming the cell, at the key.
  try {
    app::parse_scene(text + "[stats]\npdf_z = [3.0, 45.0]\n", "x.toml");
    FAIL() << "a pdf position outside cell 2 was accepted";
  } catch (const app::SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("x.toml:8:9: stats.pdf_z"), 0u) << what;
    EXPECT_NE(what.find("position 45.000000 is outside cell 2: each must be in [0.5, 29.500000] "
                        "(its height is 30)"),
              std::string::npos)
        << what;
  }
  // Not a key of a cell's stats table: the scene's own keys.
  EXPECT_THROW(app::parse_scene(text + "[cell.stats]\nframe = \"cell\"\n", "x.toml"),
               app::SceneError);
}

// The resolved scene of one cell keeps its [stats] table, all its keys in it.
TEST(Scene, ResolvedSceneOfOneCellHoldsItsBinningInStats) {
  const app::Scene s = app::parse_scene("[cell]\nsize = [20, 20, 30]\n", "x.toml");
  const std::string t = s.resolved_toml();
  const toml::table parsed = toml::parse(t);
  EXPECT_EQ(parsed["stats"]["bins"].value<int64_t>(), 29);
  EXPECT_EQ(parsed["stats"]["pdf_bins"].value<int64_t>(), 140);
  EXPECT_EQ(parsed["stats"]["pdf_vmax"].value<double>(), 7.0);
  EXPECT_EQ(parsed["stats"]["pdf_z"].as_array()->size(), 10u);
  EXPECT_FALSE(parsed["cell"]["stats"]);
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

// Every shipped scene, written as its resolved TOML and read back, is the same Scene value, and a
// changed setting is seen by the comparison.
TEST(Scene, EveryShippedSceneReadsBackFromItsResolvedTextAsTheSameValue) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VIBROBOX_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".toml" || app::is_sweep_file(entry.path().string())) continue;
    const app::Scene a = app::load_scene(entry.path().string());
    app::Scene b = app::parse_scene(a.resolved_toml(), a.file);
    b.warnings = a.warnings;  // located messages: they name the line of the text they came from
    EXPECT_TRUE(a == b) << entry.path();
    b.cells.back().gas.e += 1e-12;
    EXPECT_FALSE(a == b) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 5);
}

// A movie's from and to: a simulated time or drive periods ("10T" of T = 2.5), to instead of a
// duration, after from; kept by the resolved scene.
TEST(Scene, MovieFromAndToAreTimesOrPeriods) {
  const std::string head = "[drive]\nperiod = 2.5\n[[movie]]\n";
  const app::Scene a = app::parse_scene(head + "from = \"10T\"\nto = 40.5\n", "x.toml");
  EXPECT_DOUBLE_EQ(*a.movies[0].from, 25.0);
  EXPECT_DOUBLE_EQ(*a.movies[0].to, 40.5);
  EXPECT_TRUE(a.movies == app::parse_scene(a.resolved_toml(), "x.toml").movies);
  const app::Scene b = app::parse_scene(head + "from = 3\n", "x.toml");
  EXPECT_DOUBLE_EQ(*b.movies[0].from, 3.0);
  EXPECT_FALSE(b.movies[0].to);
  for (const char* bad : {"to = 5\nduration = 2\n", "from = 9\nto = 9\n", "from = \"ten\"\n", "from = \"-1T\"\n",
                          "to = -2\n", "from = true\n", "from = \"3 T\"\n"})
    EXPECT_THROW(app::parse_scene(head + bad, "x.toml"), app::SceneError) << bad;
}

// H.264 level 6.2's bounds, to the macroblock: 8192 x 4352 (139 264 blocks) at 120 fps (16 711 680
// a second) is taken; a row of blocks more, or a frame a second more, is refused.
TEST(Scene, MovieSizesStopAtH264sLargestLevel) {
  EXPECT_NO_THROW(app::parse_scene("[[movie]]\nsize = [8192, 4352]\nfps = 120\n", "x.toml"));
  EXPECT_NO_THROW(app::parse_scene("[[movie]]\nsize = [8178, 4338]\nfps = 120\n", "x.toml"));  // rounded up to blocks
  EXPECT_THROW(app::parse_scene("[[movie]]\nsize = [8192, 4368]\nfps = 1\n", "x.toml"), app::SceneError);
  EXPECT_THROW(app::parse_scene("[[movie]]\nsize = [8192, 4352]\nfps = 121\n", "x.toml"), app::SceneError);
  EXPECT_THROW(app::parse_scene("[[movie]]\nsize = [8194, 4352]\nfps = 1\n", "x.toml"), app::SceneError);
}

// A [[plot]]'s letters and axis ranges are read, and kept by the resolved scene (a resume, a
// study's case) exactly.
TEST(Scene, PlotLettersAndRangesReadBackFromTheResolvedScene) {
  const std::string text = "[[plot]]\nfigure = \"fig4a\"\nletters = false\nxlim = \"-3.3:5.1\"\nylim = \"1e-5:\"\n"
                           "[[plot]]\nfigure = \"fig4b\"\nylim = \":0.1\"\n";
  const app::Scene a = app::parse_scene(text, "x.toml");
  ASSERT_EQ(a.plots.size(), 2u);
  EXPECT_FALSE(a.plots[0].style.letters);
  EXPECT_EQ(a.plots[0].style.xlim, (app::AxisLimits{-3.3, 5.1}));
  EXPECT_EQ(a.plots[0].style.ylim, (app::AxisLimits{1e-5, std::nullopt}));
  EXPECT_EQ(a.plots[1].style.ylim, (app::AxisLimits{std::nullopt, 0.1}));
  EXPECT_TRUE(a.plots[1].style.letters);
  EXPECT_FALSE(a.plots[1].style.xlim.lo || a.plots[1].style.xlim.hi);
  const app::Scene b = app::parse_scene(a.resolved_toml(), "x.toml");
  EXPECT_TRUE(a.plots == b.plots);
  EXPECT_EQ(app::parse_limits(app::limits_text({0.1, 1.0 / 3})), (app::AxisLimits{0.1, 1.0 / 3}));
}

// The command line's conveniences (issue 19): KEY=none unsets a key, in the scene's tables and in
// every cell's; integral numbers are integers; synonyms are suggested; no empty allowed value.
TEST(Scene, NoneUnsetsAKeyEverywhere) {
  const std::string text = "[run]\nuntil_converged = 0.1\n[[cell]]\n[[cell]]\n[cell.run]\nuntil_converged = 0.2\n";
  const app::Scene set = app::parse_scene(text, "x.toml");
  ASSERT_TRUE(set.cells[1].run.until_converged.has_value());
  const app::Scene unset = app::parse_scene(text, "x.toml", {"run.until_converged=none"});
  for (const auto& c : unset.cells) EXPECT_FALSE(c.run.until_converged.has_value());
  EXPECT_EQ(app::parse_scene("", "x.toml", {"gas.N=500", "gas.N=none"}).gas.n, 1200);  // the default again
  EXPECT_EQ(app::parse_scene("", "x.toml", {"name=\"none\""}).name, "none");               // quoted: a string
}

TEST(Scene, IntegralNumbersAreIntegersAndSynonymsAreSuggested) {
  EXPECT_EQ(app::parse_scene("", "x.toml", {"gas.N=1e3"}).gas.n, 1000);
  EXPECT_EQ(app::parse_scene("[run]\ncollisions = 2.0e4\n", "x.toml").run.collisions, 20000u);
  EXPECT_THROW(app::parse_scene("", "x.toml", {"gas.N=1000.5"}), app::SceneError);
  const auto message = [](const std::vector<std::string>& o) {
    try {
      app::parse_scene("", "x.toml", o);
    } catch (const app::SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"gas.restitution=0.9"}).find("did you mean gas.e?"), std::string::npos);
  EXPECT_NE(message({"gas.temperature=2"}).find("did you mean gas.T_init?"), std::string::npos);
  const std::string quality = message({"run.quality=best"});
  EXPECT_NE(quality.find("\"draft\", \"paper\""), std::string::npos) << quality;
  EXPECT_EQ(quality.find("\"\""), std::string::npos) << quality;
}

// An unknown table made by a --set (bogus.key=1 makes the table bogus) is said at the --set.
TEST(Scene, AnUnknownTableOfASetNamesTheSet) {
  try {
    app::parse_scene("", "x.toml", {"bogus.key=1"});
    FAIL() << "accepted";
  } catch (const app::SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set bogus.key=1: unknown key bogus", 0), 0u) << e.what();
  }
}

// --set KEY.N+1.x adds a table to a list of N (a first where the scene has none); further on, or
// into what is not a list of tables, is refused, saying how many there are and which index adds.
TEST(Scene, ASetOnePastAListsEndAddsATableAndFurtherIsRefused) {
  const app::Scene a = app::parse_scene("[[movie]]\nfps = 24\n", "a.toml", {"image.1.size=[640,480]"});
  ASSERT_EQ(a.images.size(), 1u);
  EXPECT_EQ(a.images[0].width, 640);
  EXPECT_EQ(a.images[0].height, 480);
  ASSERT_EQ(a.movies.size(), 1u);
  const app::Scene b = app::parse_scene("[[movie]]\nfps = 24\n", "b.toml", {"movie.2.fps=12", "movie.1.fps=25"});
  ASSERT_EQ(b.movies.size(), 2u);
  EXPECT_EQ(b.movies[0].fps, 25);
  EXPECT_EQ(b.movies[1].fps, 12);
  auto refusal = [](const std::string& text, const std::string& set) {
    try {
      app::parse_scene(text, "c.toml", {set});
    } catch (const app::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("[[movie]]\nfps = 24\n", "movie.3.fps=12"),
            "--set movie.3.fps=12: movie has 1 table, not 3 (movie.2 adds one)");
  EXPECT_EQ(refusal("", "image.2.size=[640,480]"), "--set image.2.size=[640,480]: image has 0 tables, not 2 (image.1 adds one)");
  EXPECT_EQ(refusal("", "image.0.size=[640,480]"), "--set image.0.size=[640,480]: image counts from 1: image.1 is the first (and adds one: the scene has none)");
}

// An image's phases after the warm-ups (the default) or after the runs; times take no `after`.
TEST(Scene, ImagePhasesAfterTheWarmUpOrTheRun) {
  const app::Scene a = app::parse_scene("[[image]]\nphases = [\"perigee\"]\n", "a.toml");
  EXPECT_FALSE(a.images[0].after_run);
  const app::Scene b = app::parse_scene("[[image]]\nphases = [\"perigee\"]\nafter = \"run\"\n", "b.toml");
  EXPECT_TRUE(b.images[0].after_run);
  EXPECT_NE(b.resolved_toml().find("after = 'run'"), std::string::npos) << b.resolved_toml();
  EXPECT_TRUE(app::parse_scene(b.resolved_toml(), "again.toml").images[0].after_run);
  EXPECT_THROW(app::parse_scene("[[image]]\nphases = [\"perigee\"]\nafter = \"end\"\n", "c.toml"), app::SceneError);
  EXPECT_THROW(app::parse_scene("[[image]]\ntimes = [4.0]\nafter = \"run\"\n", "d.toml"), app::SceneError);
  // A movie's look has no phases, and no `after` in its resolved table.
  const app::Scene m = app::parse_scene("[[movie]]\nduration = 1\n", "m.toml");
  EXPECT_EQ(m.resolved_toml().find("after"), std::string::npos);
}
