// `run --resume`: what an interrupted run left in its output folder, and where to go on from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/run/checkpoints.h"
#include "app/scene/scene.h"
#include "sim/checkpoint.h"

namespace app {

// The stem of cell i's data file: <name>, or <name>-cell<k> in a scene of several cells.
std::string cell_stem(const Scene& scene, size_t i);

// The checkpoints to resume from, one per cell, with the run's progress; none for a fresh start
// (said on stderr: no checkpoints in this scene, no partial file). finished: the run had put
// every data file in place (its leftover partial files are removed; only the figures remain).
// Throws std::runtime_error naming the file when a partial file is broken or of another scene.
std::vector<sim::Checkpoint> plan_resume(const Scene& scene, const std::filesystem::path& dir, bool checkpointed,
                                         RunProgress& progress, bool quiet, bool& finished);

}  // namespace app
