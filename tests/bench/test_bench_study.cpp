// `vibrobox bench study`: the study it runs is the shipped one (scenes/paper-study.toml, its 144
// cases by name and overrides) with every case at 1000 collisions per ball, whatever its N.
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
    EXPECT_EQ(paper.run.collisions, 100u * static_cast<uint64_t>(s.gas.n)) << c.name;  // the paper's length
    EXPECT_EQ(s.gas.n, paper.gas.n);
    EXPECT_EQ(s.drive.law, paper.drive.law);
    EXPECT_DOUBLE_EQ(s.gas.e, paper.gas.e);
  }
  fs::remove_all(dir);
}

}  // namespace
