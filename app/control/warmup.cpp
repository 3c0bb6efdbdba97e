#include "app/control/warmup.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/control/run_control.h"

namespace app {

size_t mser5_truncation(std::span<const double> x) {
  constexpr size_t kBatch = 5;
  const size_t nb = x.size() / kBatch;
  if (nb < 2) return 0;
  std::vector<double> b(nb, 0.0);
  for (size_t i = 0; i < nb; ++i) {
    for (size_t k = 0; k < kBatch; ++k) b[i] += x[i * kBatch + k];
    b[i] /= kBatch;
  }
  // Suffix sums of b and b^2: the statistic of every d in one pass.
  double sum = 0.0, sum2 = 0.0, best = INFINITY;
  size_t best_d = 0;
  std::vector<double> stat(nb);
  for (size_t i = nb; i-- > 0;) {
    sum += b[i], sum2 += b[i] * b[i];
    const double m = static_cast<double>(nb - i);
    stat[i] = (sum2 - sum * sum / m) / (m * m);  // sum (b - mean)^2 / (nb - d)^2
  }
  for (size_t d = 0; d <= nb / 2; ++d)
    if (stat[d] < best) best = stat[d], best_d = d;
  return best_d * kBatch;
}

namespace {

// The fraction of the balls in the middle third of the cell, in the cell frame.
double centre_fraction(const sim::Frame& f, double height) {
  int in = 0;
  for (const sim::Vec3& r : f.positions) {
    const double z = r.z() - f.wall_offset;
    in += z >= height / 3 && z < 2 * height / 3;
  }
  return static_cast<double>(in) / static_cast<double>(std::max<size_t>(f.positions.size(), 1));
}

// Runs `collisions` more collisions in chunks of at most `chunk` collisions and bounded work;
// false when interrupted.
bool run_collisions(sim::Kernel& k, uint64_t collisions, uint64_t chunk, const std::function<bool()>& interrupted,
                    const std::function<void(uint64_t)>& after_chunk, uint64_t start) {
  const uint64_t target = k.collisions() + collisions;
  while (k.collisions() < target) {
    if (interrupted()) return false;
    k.run({std::min(chunk, target - k.collisions()), sim::kInf, kChunkWork});
    after_chunk(k.collisions() - start);
  }
  return true;
}

}  // namespace

WarmupOutcome warm_up_kernel(sim::Kernel& k, const CellScene& cell, const std::function<bool()>& interrupted,
                             const std::function<void(uint64_t)>& after_chunk) {
  WarmupOutcome out;
  const uint64_t start = k.collisions();
  if (!cell.run.warmup_auto) {
    // A hundredth at a time (progress, and a stop within a chunk), at most 2^20 collisions.
    const uint64_t chunk = std::clamp<uint64_t>(cell.run.warmup / 100, 1, uint64_t{1} << 20);
    run_collisions(k, cell.run.warmup, chunk, interrupted, after_chunk, start);
    out.collisions = k.collisions() - start;
    return out;
  }
  const auto n = static_cast<uint64_t>(k.size());
  const uint64_t every = std::max<uint64_t>(1, n / 10), cap = cell.run.warmup_cap * n;
  const auto min_samples = static_cast<size_t>(kWarmupMinPerBall * static_cast<double>(n) / every);
  std::vector<double> energy, centre;
  size_t next_look = min_samples;
  while (k.collisions() - start < cap) {
    const uint64_t step = std::min(every, cap - (k.collisions() - start));
    if (!run_collisions(k, step, step, interrupted, after_chunk, start)) break;
    const sim::Frame f = k.frame();
    energy.push_back(k.kinetic_energy() / static_cast<double>(n));
    centre.push_back(centre_fraction(f, cell.gas.box.z()));
    if (energy.size() < next_look) continue;
    next_look = static_cast<size_t>(std::ceil(1.1 * static_cast<double>(energy.size())));
    // Over when both transients lie in the first quarter of what was run.
    const size_t quarter = energy.size() / 4;
    if (mser5_truncation(energy) <= quarter && mser5_truncation(centre) <= quarter) {
      out.collisions = k.collisions() - start;
      return out;
    }
  }
  out.collisions = k.collisions() - start;
  out.capped = out.collisions >= cap;
  return out;
}

}  // namespace app
