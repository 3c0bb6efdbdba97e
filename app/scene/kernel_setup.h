// From a resolved scene to the simulator's objects: a cell's kernel and its statistics.
#pragma once

#include "app/scene/scene.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace app {

// The statistics a scene asks for, for one of its cells (its own height and binning).
sim::StatsConfig stats_config(const CellScene& cell);

// The kernel of one cell of a scene, in its initial state.
sim::Kernel make_kernel(const CellScene& cell);

}  // namespace app
