// run.warmup = "auto": a warm-up that ends when the start-up transient is over.
//
// The gas starts uniform at T_init; a driven gas then heats or cools and, when dense, gathers into
// its cluster. Two observables follow that: the kinetic energy per ball and the fraction of the
// balls in the middle third of the cell (cell frame), sampled every N/10 collisions. The end of
// the transient is found by MSER-5 (K. P. White, Simulation 69, 323 (1997); White, Cobb & Spratt,
// WSC 2000; recommended by Hoad, Robinson & Davies, J. Oper. Res. Soc. 62, 1019 (2011)): the
// series is cut into batch means of 5, and the truncation d* is the one that minimises the
// squared standard error of what is left, sum_{i>=d} (b_i - mean_d)^2 / (nb - d)^2, over d up to
// half the batches. The warm-up ends, at a point of a geometric grid (every 10% more samples, at
// least min_per_ball collisions per ball), when both series' d* fall in their first half: the
// transient is then shorter than what was run, and everything run so far is discarded (at most
// twice what MSER would have cut). It stops at its cap (run.warmup_cap collisions per ball) and
// says so; the verdict then tells whether the run is steady.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "app/scene/scene.h"
#include "sim/kernel.h"

namespace app {

// MSER-5's truncation of x, in samples (a multiple of 5); 0 for fewer than 2 batches.
size_t mser5_truncation(std::span<const double> x);

struct WarmupOutcome {
  uint64_t collisions = 0;  // ball-ball collisions of the warm-up
  bool capped = false;      // it reached run.warmup_cap before MSER-5 said the transient ended
};

// Warms the kernel up as the cell's run.warmup asks ("auto" or a number of collisions), in chunks
// of at most kChunkWork kernel work, calling `after_chunk` after each (progress); stops early,
// with what it did so far, once `interrupted` says so.
WarmupOutcome warm_up_kernel(sim::Kernel& kernel, const CellScene& cell, const std::function<bool()>& interrupted,
                             const std::function<void(uint64_t)>& after_chunk);

// Collisions per ball a warm-up runs at the least before it may end ("auto").
inline constexpr double kWarmupMinPerBall = 20.0;

}  // namespace app
