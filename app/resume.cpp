#include "app/resume.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "sim/hdf5.h"

namespace app {

std::string cell_stem(const Scene& scene, size_t i) {
  return scene.name + (scene.cells.size() > 1 ? "-cell" + std::to_string(i + 1) : "");
}

namespace {

void log(bool quiet, const std::string& line) {
  if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
}

// A run killed after putting every data file in place, before removing all the partial files:
// removes the rest. Returns false (touching nothing) unless every cell's data file is in place.
bool finish_completed(const Scene& scene, const std::filesystem::path& dir,
                      const std::vector<std::filesystem::path>& partials, bool quiet) {
  for (size_t i = 0; i < partials.size(); ++i)
    if (!std::filesystem::exists(dir / (cell_stem(scene, i) + ".h5"))) return false;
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
  if (!std::filesystem::exists(files[0])) {
    log(quiet, "vibrobox: --resume: no " + files[0].string() + ": running from the start");
    return {};
  }
  std::vector<sim::Checkpoint> out = read_checkpoints(files, progress);
  // Read only, so that a refusal leaves the files as they are.
  const std::string text = scene.resolved_toml();
  for (const auto& f : files)
    if (sim::h5::read_string_attribute(sim::h5::open_group(sim::h5::open_file(f.string()).id(), "/parameters").id(),
                                       "scene") != text)
      throw std::runtime_error("cannot resume from " + f.string() +
                               ": it was written for another scene (resume with the scene file and --set "
                               "options it was begun with, or start again with --force)");
  log(quiet, "vibrobox: resuming from checkpoint " + std::to_string(progress.serial) + " of " + files[0].string() +
                 (progress.stage == RunProgress::kMovies ? " (making the movies)"
                                                         : " (running cell " + std::to_string(progress.cell + 1) + ")"));
  return out;
}

}  // namespace app
