// `vibrobox bench study`: the study it runs is the shipped one (scenes/paper-study.toml, its 144
// cases by name and overrides) with every case at 1000 collisions per ball, whatever its N;
// `bench study-steady` runs it as shipped.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/scene/scene.h"
#include "app/study/sweep.h"
#include "bench/bench.h"

namespace {

namespace fs = std::filesystem;

TEST(BenchStudy, RunsThePapersCasesAtAThousandCollisionsPerBall) {
  const fs::path dir = fs::temp_directory_path() / ("vibrobox-test-bench-study-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const app::Sweep bench = app::load_sweep(bench::write_study(dir, 1000).string());
  const app::Sweep shipped = app::load_sweep(std::string(VIBROBOX_SOURCE_DIR) + "/scenes/paper-study.toml");
  ASSERT_EQ(bench.cases.size(), 144u);
  ASSERT_EQ(bench.cases.size(), shipped.cases.size());
  for (size_t i = 0; i < bench.cases.size(); ++i) {
    const app::SweepCase& c = bench.cases[i];
    EXPECT_EQ(c.name, shipped.cases[i].name);
    const app::Scene s = app::parse_scene(c.scene_toml, c.name + ".toml");
    const app::Scene paper = app::parse_scene(shipped.cases[i].scene_toml, c.name + ".toml");
    EXPECT_EQ(s.run.collisions, 1000u * static_cast<uint64_t>(s.gas.n)) << c.name;
    // The shipped study: until steady, at most 10^4 collisions per ball, after the automatic warm-up.
    EXPECT_EQ(paper.run.collisions, 10000u * static_cast<uint64_t>(s.gas.n)) << c.name;
    EXPECT_EQ(paper.run.until_converged, std::optional<double>(1.5)) << c.name;
    EXPECT_FALSE(s.run.until_converged) << c.name;
    EXPECT_TRUE(paper.run.warmup_auto && s.run.warmup_auto) << c.name;
    EXPECT_EQ(s.gas.n, paper.gas.n);
    EXPECT_EQ(s.drive.law, paper.drive.law);
    EXPECT_DOUBLE_EQ(s.gas.e, paper.gas.e);
  }
  // As shipped: the same file.
  const app::Sweep as_shipped = app::load_sweep(bench::write_study(dir, 0).string());
  ASSERT_EQ(as_shipped.cases.size(), 144u);
  for (size_t i = 0; i < as_shipped.cases.size(); ++i) EXPECT_EQ(as_shipped.cases[i].hash, shipped.cases[i].hash);
  fs::remove_all(dir);
}

}  // namespace
