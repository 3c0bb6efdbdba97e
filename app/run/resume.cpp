#include "app/run/resume.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>
#include <utility>

#include "app/control/progress.h"
#include "io/hdf5.h"

namespace app {

std::string cell_stem(const Scene& scene, size_t i) {
  return scene.name + (scene.cells.size() > 1 ? "-cell" + std::to_string(i + 1) : "");
}

namespace {

// A TOML document flattened in order: "gas.N" -> "1200", "image.1.size" -> "[ 96, 64 ]".
void flatten(const toml::node& node, const std::string& key, std::vector<std::pair<std::string, std::string>>& out) {
  if (const toml::table* t = node.as_table()) {
    for (const auto& [k, v] : *t) flatten(v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), out);
  } else if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
    for (size_t i = 0; i < a->size(); ++i) flatten(*a->get(i), key + "." + std::to_string(i + 1), out);
  } else {
    std::ostringstream text;
    if (const auto* x = node.as_floating_point()) {
      char b[32];  // the shortest text that reads back as the number: 0.8, not 0.80000000000000004
      text << std::string_view(b, std::to_chars(b, b + sizeof b, x->get()).ptr - b);
    } else if (const toml::array* arr = node.as_array()) {
      text << *arr;
    } else {
      node.visit([&](const auto& v) { text << v; });
    }
    out.emplace_back(key, text.str());
  }
}

// The first key two resolved scenes disagree on: "gas.N = 800 in the file, 1200 now".
std::string first_difference(const std::string& written, const std::string& now) {
  std::vector<std::pair<std::string, std::string>> a, b;
  try {
    flatten(toml::parse(written), "", a);
    flatten(toml::parse(now), "", b);
  } catch (const std::exception&) {
    return "";
  }
  const std::map<std::string, std::string> in_file(a.begin(), a.end());
  for (const auto& [key, value] : b) {
    const auto it = in_file.find(key);
    if (it == in_file.end()) return key + " = " + value + " now, not in the file";
    if (it->second != value) return key + " = " + it->second + " in the file, " + value + " now";
  }
  const std::map<std::string, std::string> in_now(b.begin(), b.end());
  for (const auto& [key, value] : a)
    if (!in_now.count(key)) return key + " = " + value + " in the file, not now";
  return "";
}

// The scene a data file was written for ("" when it cannot be read).
std::string scene_of(const std::filesystem::path& path) {
  try {
    const h5::Handle f = h5::open_file(path.string());
    return h5::read_string_attribute(h5::open_group(f.id(), "/parameters").id(), "scene");
  } catch (const std::exception&) {
    return "";
  }
}

// A run killed after putting every data file in place, before removing all the partial files:
// removes the rest. Returns false (touching nothing) unless every cell's data file is in place,
// written for this scene, and every partial file left says its cell's run was done.
bool finish_completed(const Scene& scene, const std::filesystem::path& dir,
                      const std::vector<std::filesystem::path>& partials, bool quiet) {
  const std::string text = scene.resolved_toml();
  for (size_t i = 0; i < partials.size(); ++i) {
    const std::filesystem::path final_path = dir / (cell_stem(scene, i) + ".h5");
    if (!std::filesystem::exists(final_path) || scene_of(final_path) != text) return false;
    if (std::filesystem::exists(partials[i]) && !newest_checkpoint_finished(partials[i])) return false;
  }
  for (const auto& p : partials)
    if (std::filesystem::exists(p)) {
      std::filesystem::remove(p);
      log(quiet, "vibrobox: --resume: the run had completed; removed " + p.string());
    }
  return true;
}

}  // namespace

std::vector<sim::Checkpoint> plan_resume(const Scene& scene, const std::filesystem::path& dir,
                                                   bool checkpointed, RunProgress& progress, bool quiet,
                                                   bool& finished) {
  if (!checkpointed) {
    log(quiet, scene.data.trajectory || scene.data.stats
                   ? "vibrobox: --resume: the scene makes no checkpoints ([checkpoint] every = minutes = 0): "
                     "running from the start"
                   : "vibrobox: --resume: the scene keeps no data file, so no checkpoint: running from the start");
    return {};
  }
  std::vector<std::filesystem::path> files;
  for (size_t i = 0; i < scene.cells.size(); ++i) files.push_back(dir / (cell_stem(scene, i) + ".partial.h5"));
  if (std::any_of(files.begin(), files.end(), [](const auto& f) { return std::filesystem::exists(f); }) &&
      finish_completed(scene, dir, files, quiet)) {
    finished = true;
    return {};
  }
  const auto present = std::count_if(files.begin(), files.end(), [](const auto& f) { return std::filesystem::exists(f); });
  if (present == 0) {
    log(quiet, "vibrobox: --resume: no " + files[0].string() + ": running from the start");
    return {};
  }
  for (const auto& f : files)
    if (!std::filesystem::exists(f))
      throw std::runtime_error("cannot resume: " + f.string() + " is missing while the other cells' partial files are "
                               "there (a run killed as it made its first checkpoint?): start again with --force");
  std::vector<sim::Checkpoint> out = read_checkpoints(files, progress);
  // Read only, so that a refusal leaves the files as they are.
  const std::string text = scene.resolved_toml();
  for (const auto& f : files) {
    const std::string written_for = scene_of(f);
    if (written_for.empty())
      throw std::runtime_error("cannot resume from " + f.string() + ": it has no /parameters scene");
    if (written_for != text) {
      const std::string differs = first_difference(written_for, text);
      throw std::runtime_error("cannot resume from " + f.string() + ": it was written for another scene" +
                               (differs.empty() ? "" : " (" + differs + ")") +
                               ": resume with the scene file and --set options it was begun with, or start "
                               "again with --force");
    }
  }
  log(quiet, "vibrobox: resuming from checkpoint " + std::to_string(progress.serial) + " of " + files[0].string() +
                 (progress.stage == RunProgress::kMovies ? " (making the movies)"
                                                         : " (running cell " + std::to_string(progress.cell + 1) + ")"));
  return out;
}

}  // namespace app
