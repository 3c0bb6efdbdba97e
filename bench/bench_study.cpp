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
#include "io/data_file.h"
#include "io/hdf5.h"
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

// The ball-ball collisions the cases ran, warm-ups included (each data file's /run).
uint64_t cases_collisions(const app::Sweep& sweep, const fs::path& out) {
  uint64_t n = 0;
  for (const app::SweepCase& c : sweep.cases) {
    const fs::path data = app::case_dir(out, c) / (c.name + ".h5");
    try {
      h5::Handle f = io::open_data_file(data.string());
      h5::Handle g = h5::open_group(f.id(), "run");
      n += static_cast<uint64_t>(h5::read_double_attribute(g.id(), "collisions"));
    } catch (const std::exception&) {
    }
  }
  return n;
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
  std::string text = scenes::paper_study_toml;
  if (collisions_per_ball > 0) {
    // The shipped [set] (until steady, with a cap) gives way to one fixed length.
    if (const size_t set = text.find("\n[set]"); set != std::string::npos) {
      const size_t next = text.find("\n[", set + 1);
      text.erase(set, next == std::string::npos ? std::string::npos : next - set);
    }
    text += "\n[set]\n\"run.collisions_per_ball\" = " + std::to_string(collisions_per_ball) + "\n";
  }
  write_text(sweep, text);
  return sweep;
}

namespace {

// The study through the sweep on every core: wall time, the rate over what its cases ran, the
// largest case's memory, the steady count (the others named on stderr), as lines named `name`.
void run_study(std::ostream& out, const Options& options, int per_ball, const std::string& name) {
  const TempDir dir;
  const app::Sweep sweep = app::load_sweep(write_study(dir.path, per_ball).string());
  const fs::path results = dir.path / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = app::run_sweep(sweep, {results, 0, false}, options.self);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);  // ru_maxrss: the largest case's, in KiB
  const int steady = steady_cases(sweep, results);
  const double ran = static_cast<double>(cases_collisions(sweep, results));
  const char* n = name.c_str();
  char line[512];
  std::snprintf(line, sizeof line,
                "study.%s: %.0f s\nstudy.%s_rate: %.3g collisions/s\n"
                "study.%s_case_peak_memory: %.0f MB\nstudy.%s_steady: %d cases of %zu\n",
                n, s, n, ran / s, n, children.ru_maxrss / 1024.0, n, steady, sweep.cases.size());
  out << line << std::flush;
  if (rc != 0) throw std::runtime_error("bench study: some cases failed (above)");
}

}  // namespace

void study(std::ostream& out, const Options& options) { run_study(out, options, 1000, "paper_1000N"); }

void study_steady(std::ostream& out, const Options& options) { run_study(out, options, 0, "paper_until_steady"); }

}  // namespace bench
