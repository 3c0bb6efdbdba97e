// `vibrobox bench study`: the paper's systematic study (scenes/paper-study.toml, built into the
// binary) at 1000 collisions per ball, run as `vibrobox sweep` runs it (one case per core, each
// with its figure set and thumbnail, the study's summary, manifest and contact sheet) in a fresh
// temporary folder, removed afterwards. One run, minutes long: its wall time, the largest case's
// peak memory, and how many cases the convergence number calls steady (the others named).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/products/figures.h"
#include "app/scene/scene.h"
#include "app/study/sweep.h"
#include "app/study/sweep_case.h"
#include "bench/bench.h"
#include "sim/convergence.h"
#include "study_scenes.h"

namespace bench {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary one, removed with everything in it.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "vibrobox-bench-study-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("bench study: cannot make a folder in " + pattern);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("bench study: cannot write " + path.string());
}

// Cases whose data file says steady; the others on stderr, with what their verdict found.
int steady_cases(const app::Sweep& sweep, const fs::path& out) {
  int steady = 0;
  for (const app::SweepCase& c : sweep.cases) {
    const fs::path data = app::case_dir(out, c) / (c.name + ".h5");
    std::string why = "no data file";
    if (fs::exists(data)) {
      const app::RunData run = app::read_run_data(data.string());
      if (run.stats.verdict_known && run.stats.verdict.steady) {
        ++steady;
        continue;
      }
      why = run.stats.verdict_known ? sim::describe(run.stats.verdict, run.stats.criteria) : "no verdict";
    }
    std::fprintf(stderr, "bench study: not steady: %s (%s)\n", c.name.c_str(), why.c_str());
  }
  return steady;
}

}  // namespace

fs::path write_study(const fs::path& dir, int collisions_per_ball) {
  write_text(dir / "study-base.toml", scenes::study_base_toml);
  const fs::path sweep = dir / "paper-study.toml";
  write_text(sweep, std::string(scenes::paper_study_toml) + "\n[set]\n\"run.collisions_per_ball\" = " +
                        std::to_string(collisions_per_ball) + "\n");
  return sweep;
}

void study(std::ostream& out, const Options& options) {
  constexpr int kPerBall = 1000;
  const TempDir dir;
  const app::Sweep sweep = app::load_sweep(write_study(dir.path, kPerBall).string());
  uint64_t collisions = 0;  // what the cases' resolved scenes ask for, every cell
  for (const app::SweepCase& c : sweep.cases)
    for (const app::CellScene& cell : app::parse_scene(c.scene_toml, c.name + ".toml").cells)
      collisions += cell.run.collisions;
  const fs::path results = dir.path / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = app::run_sweep(sweep, {results, 0, false}, options.self);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);  // ru_maxrss: the largest case's, in KiB
  const int steady = steady_cases(sweep, results);
  char line[256];
  std::snprintf(line, sizeof line,
                "study.paper_1000N: %.0f s\nstudy.paper_1000N_rate: %.3g collisions/s\n"
                "study.paper_1000N_case_peak_memory: %.0f MB\nstudy.paper_1000N_steady: %d cases of %zu\n",
                s, collisions / s, children.ru_maxrss / 1024.0, steady, sweep.cases.size());
  out << line << std::flush;
  if (rc != 0) throw std::runtime_error("bench study: some cases failed (above)");
}

}  // namespace bench
