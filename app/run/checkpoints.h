// Checkpoints of a run (README, "Checkpoints"): every cell's data file holds, under
// /checkpoint/s<serial>, the state its run needs to continue exactly (its kernel, its
// statistics, its image captures, the movies' progress, the run's own), written at a
// collision count or a wall-clock interval and flushed. A file keeps its last two checkpoints,
// so that a run killed between the files of two cells resumes from one that all of them hold.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "app/run/cell_run.h"
#include "app/scene/scene.h"
#include "sim/checkpoint.h"

namespace app {

// The run's own progress, the same in every cell's checkpoint.
struct RunProgress {
  int64_t serial = 0;
  int64_t stage = 0;         // kMovies: the movies are being made; kRun: the run proper
  int64_t cell = 0;          // the cell running (stage kRun)
  double t0 = 0;             // the end of the warm-ups: images and movies count from it
  static constexpr int64_t kMovies = 0, kRun = 1;
};

// When a checkpoint is due: every `every` collisions (over all cells) or `minutes` of wall clock.
class CheckpointClock {
 public:
  CheckpointClock(const CheckpointSettings& settings, uint64_t collisions);
  bool due(uint64_t collisions) const;
  void reset(uint64_t collisions);

 private:
  CheckpointSettings settings_;
  uint64_t last_collisions_;
  std::chrono::steady_clock::time_point last_time_;
};

// What else goes into a cell's checkpoint (image captures, movies), and takes it back.
using CheckpointPart = std::function<void(sim::Checkpoint&, size_t cell)>;
using RestorePart = std::function<void(const sim::Checkpoint&, size_t cell)>;

// Writes checkpoint progress.serial into every cell's data file and flushes each.
void write_checkpoints(const std::vector<std::unique_ptr<CellRun>>& cells, const RunProgress& progress,
                       const CheckpointPart& extra);

// The newest checkpoint that every one of the files holds, one per file; fills progress.
// Throws std::runtime_error naming the file when one is broken or none is common.
std::vector<sim::Checkpoint> read_checkpoints(const std::vector<std::filesystem::path>& files,
                                              RunProgress& progress);

// Whether the newest checkpoint of a partial file says its cell's run proper was done (false
// when it cannot be read).
bool newest_checkpoint_finished(const std::filesystem::path& file);

// A cell's state into and out of its checkpoint; restore expects the cell's outputs attached
// as in the run that wrote it (the same subscribers in the same order).
void restore_cell(CellRun& cell, const sim::Checkpoint& c);

}  // namespace app
