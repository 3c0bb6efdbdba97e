#include "app/study/sweep_case.h"

#include <fstream>
#include <sstream>

#include "app/study/process.h"
#include "app/study/sweep.h"

namespace app {

namespace fs = std::filesystem;

fs::path case_dir(const fs::path& out, const SweepCase& c) {
  return out / "cases" / c.name;
}

bool is_done(const fs::path& dir, const std::string& hash) {
  std::ifstream in(dir / "done");
  std::string h;
  return in && std::getline(in, h) && h == hash;
}

std::string failure_of(const fs::path& dir) {
  std::ifstream in(dir / "failed");
  if (!in) return "";
  std::string line;
  std::getline(in, line);
  return line.empty() ? "failed" : line;
}

namespace {

// An interrupted run's files (its checkpoints), to be continued with `run --resume`.
bool is_partial(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.ends_with(".partial.h5") || (n.find(".partial-") != std::string::npos && n.ends_with(".mp4"));
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void prepare_case(const fs::path& dir, const SweepCase& c) {
  // The same case interrupted before (same resolved scene): keep its partial files, so that the
  // run resumes from its last checkpoint; anything else starts afresh.
  if (fs::exists(dir / "scene.toml") && read_text(dir / "scene.toml") == c.scene_toml) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (!is_partial(entry.path())) fs::remove_all(entry.path());
  } else {
    fs::remove_all(dir);
  }
  fs::create_directories(dir);
  std::ofstream scene(dir / "scene.toml");
  scene << c.scene_toml;
  if (!scene.flush()) throw std::runtime_error("cannot write " + (dir / "scene.toml").string());
}

pid_t spawn_case(const std::string& self, const fs::path& dir) {
  return spawn_logged(
      {self, "run", (dir / "scene.toml").string(), "--out", dir.string(), "--force", "--resume"},
      dir / "case.log");
}

void record_end(const fs::path& dir, const SweepCase& c, const std::string& message) {
  // One record at a time: a done case has no failure record, and the reverse.
  fs::remove(dir / (message.empty() ? "failed" : "done"));
  if (message.empty())
    std::ofstream(dir / "done") << c.hash << "\n";
  else
    std::ofstream(dir / "failed") << message << "\n";
}

std::vector<CaseStatus> case_states(const Sweep& sw, const fs::path& out) {
  std::vector<CaseStatus> st(sw.cases.size());
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    st[i].dir = case_dir(out, sw.cases[i]);
    if (is_done(st[i].dir, sw.cases[i].hash)) {
      st[i].state = "done";
    } else if (std::string m = failure_of(st[i].dir); !m.empty()) {
      st[i].state = "failed";
      st[i].message = m;
    }
  }
  return st;
}

}  // namespace app
