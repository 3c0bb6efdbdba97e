#include "app/run/resources.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace app {
namespace {

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  return buf;
}

}  // namespace

void check_resources(const Scene& scene, const std::filesystem::path& dir) {
  double disk = 0, memory = 0;
  for (const CellScene& c : scene.cells) {
    const RunSettings& r = c.run;
    double frames = r.sampling == Sampling::Time ? (r.time ? *r.time / *r.snapshot_dt : 0.0)
                                         : static_cast<double>(r.collisions) / r.snapshot_every;
    if (r.sampling == Sampling::Time && !r.time) frames = static_cast<double>(r.collisions) / std::max(1, c.gas.n / 10);
    if (scene.data.trajectory) disk += frames * (48.0 * c.gas.n + 64.0);
    // Per snapshot: 9 sums per bin, and about a fifth of the balls in some pdf bin, 3 components.
    // Twice that for the vectors' spare capacity, and a checkpoint holds one more copy in its own
    // types (the pdf entries as 8-byte integers) while it is written: 17 GB were seen where the
    // sums alone came to 3.4 GB.
    const double copies = scene.checkpoint.enabled() ? 5.0 : 2.0;
    if (scene.data.stats) memory += copies * frames * (72.0 * c.stats.bins + 12.0 * 0.2 * c.gas.n);
    // The kernel: a ball's record, candidate, cell links, queue leaf and frame copy.
    memory += 256.0 * c.gas.n;
  }
  // A checkpointed run writes its data file anew beside the partial one when it ends.
  const bool checkpointed = scene.checkpoint.enabled();
  if (checkpointed) disk *= 2;
  const auto space = std::filesystem::space(dir);
  if (disk > 0.9 * static_cast<double>(space.available))
    throw std::runtime_error("the trajectory would need about " + gib(disk) + (checkpointed ? " (twice, as it ends: "
                             "the partial file and the final one)" : "") + " and " + dir.string() + " has " +
                             gib(static_cast<double>(space.available)) +
                             " free: set data.trajectory = false, or snapshot less often (run.snapshot_every)");
  const double ram = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  if (memory > 0.8 * ram)
    throw std::runtime_error("the gas and its statistics would hold about " + gib(memory) +
                             " in memory and the machine has " + gib(ram) +
                             ": fewer balls (gas.N), snapshot less often (run.snapshot_every) or keep fewer pdf positions");
}

}  // namespace app
