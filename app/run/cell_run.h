// One cell's simulation and the outputs attached to it, as the pipeline runs it.
#pragma once

#include <cstdint>
#include <memory>

#include "io/output_file.h"
#include "app/scene/scene.h"
#include "io/h5md.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace app {

struct CellRun {
  const CellScene& spec;
  sim::Kernel kernel;
  std::unique_ptr<io::OutputFile> data_file;  // resumable (<stem>.partial.h5) when checkpointed
  io::H5mdHeader header;
  std::unique_ptr<io::H5mdWriter> writer;
  std::unique_ptr<io::OutputFile> final_file;  // checkpointed: the data file written anew at the end
  std::unique_ptr<sim::StatsAccumulator> stats;
  uint64_t start_collisions = 0;  // where the run proper begins (after the warm-up)
  double start_time = 0.0;
  bool warmup_capped = false;  // run.warmup = "auto" reached run.warmup_cap
  int64_t watch_skip = 0;      // run.until_converged: no verdict below this many snapshots
  bool finished = false;  // its run proper is done
};

}  // namespace app
