// The statistics in the data file, under /stats (INTERFACE.md): written after a run, read back
// by `vibrobox stats` and the plots. Not under /observables, which MDAnalysis reads by frame.
#pragma once

#include <string>

#include "io/hdf5.h"
#include "sim/stats.h"

namespace io {

struct StatsMeta {
  double v_e = 1.0;
  std::string sampling = "collisions";  // "collisions" or "time"
  std::string frame = "lab";            // velocities: "lab" or "cell"
};

void write_stats(hid_t file, const sim::StatsResult& result, const StatsMeta& meta);

// Reads /stats back (profiles, pairs, pdfs, convergence and the steady verdict, unknown in files
// of older versions); throws h5::Error with the missing path.
sim::StatsResult read_stats(hid_t file, StatsMeta* meta);

}  // namespace io
