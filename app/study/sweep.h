// A study of many cases from one file (`vibrobox sweep`): a base scene, keys to vary (a
// cartesian product, times explicit [[case]] tables), fixed overrides. Each case runs in its own
// process (so one failing case is reported and the others finish), with its figure set and a
// thumbnail; results are cached by a hash of the resolved scene and the program version, so a
// second run simulates nothing that is done and an interrupted sweep resumes. The study gets
// summary figures across cases, a manifest and an index.html contact sheet.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace app {

struct SweepCase {
  std::string name;                    // folder name under cases/
  std::vector<std::string> overrides;  // KEY=VALUE, as --set takes them
  std::string group;                   // for the contact sheet: the case's drive and e, say
  int table = 0, variant = 0;          // index of its [[case]] table, and of its other varied keys
  std::string order_key;               // within a group: the first varied key's value
  double order_value = 0;
  std::string scene_toml;              // the resolved case scene, with its figures and thumbnail
  std::string hash;                    // of scene_toml and the program version
};

struct Sweep {
  std::filesystem::path file, base;
  std::vector<SweepCase> cases;
  std::string first_key;  // the first varied key (summary figures plot against it)
};

// Whether a TOML file is a sweep file (it names a base scene) rather than a scene.
bool is_sweep_file(const std::string& path);

// Reads the sweep file and resolves every case (each case's scene is validated here, before any
// work). Throws SceneError with file:line:column.
Sweep load_sweep(const std::string& path);

struct SweepOptions {
  std::filesystem::path out_dir;  // default out/<sweep file name>
  int jobs = 0;                   // 0: one per core
  bool quiet = false;
};

// The study's folder: out_dir, or out/<sweep file name> when it is empty.
std::filesystem::path sweep_out_dir(const Sweep& sweep, const std::filesystem::path& out_dir);

// Runs what is not done yet; returns the exit code (0, or 1 if some case failed).
int run_sweep(const Sweep& sweep, const SweepOptions& options, const std::string& self);

}  // namespace app
