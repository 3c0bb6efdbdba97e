// A checkpoint is read back only when every index in it names something that exists: each packed
// index is refused one past its range (and below 0) and taken at the ends of its range. The
// queue's leaves (sim/event_queue.h) and the pdf entries of the statistics (sim/stats.cpp: the
// component in the top 4 bits, the pdf height in the next 12, the speed bin in the low 16; an
// overflow entry's bin is 0, below, or 1, above).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

// The checkpoint with one integer array changed.
sim::Checkpoint with(const sim::Checkpoint& good, const std::string& key,
                     const std::function<void(std::vector<int64_t>&)>& change) {
  sim::Checkpoint c = good;
  std::vector<int64_t> x = c.ints(key);
  change(x);
  c.put(key, x);
  return c;
}

sim::Kernel small_kernel() {
  sim::GasParams gas;
  gas.box = Vec3(6.0, 6.0, 12.0);
  gas.n = 20;  // 20 balls: the queue has 32 leaves, 12 of them empty
  gas.seed = 5;
  sim::DriveParams d;
  d.law = sim::Law::Sawtooth;
  return sim::Kernel(gas, sim::make_wall_law(d, gas.box.z()));
}

TEST(CheckpointRanges, AQueueEntryNamingALeafPastTheLastOrBelowTheFirstIsRefused) {
  sim::Kernel a = small_kernel();
  a.run({300});
  sim::Checkpoint good;
  a.save(good, "k.");
  const std::vector<int64_t>& index = good.ints("k.queue.index");
  const int64_t leaves = static_cast<int64_t>(index.size()) / 2;  // nodes: 2 x leaves (node 0 unused)
  ASSERT_EQ(leaves, 32);
  for (int64_t bad : {leaves, leaves + 1, int64_t{-1}}) {
    sim::Kernel b = small_kernel();
    EXPECT_THROW(b.restore(with(good, "k.queue.index", [&](auto& x) { x[1] = bad; }), "k."), std::runtime_error)
        << "index " << bad;
  }
  sim::Kernel b = small_kernel();
  EXPECT_NO_THROW(b.restore(good, "k."));
}

// Each of a ball's event times alone not a number: the checkpoint is refused.
TEST(CheckpointRanges, AnyOneEventTimeThatIsNotANumberIsRefused) {
  sim::Kernel a = small_kernel();
  a.run({300});
  sim::Checkpoint good;
  a.save(good, "k.");
  for (const char* key : {"k.cand_t", "k.cross_t", "k.last_collision"}) {
    sim::Checkpoint c = good;
    std::vector<double> x = c.reals(key);
    x[3] = std::nan("");
    c.put(key, x);
    sim::Kernel b = small_kernel();
    EXPECT_THROW(b.restore(c, "k."), std::runtime_error) << key;
  }
}

sim::StatsConfig pdf_config(bool rough) {
  sim::StatsConfig c;
  c.height = 11.0;
  c.bins = 10;
  c.pdf_z = {1.0, 5.2};  // two pdf heights
  c.pdf_bins = 4;
  c.pdf_vmax = 2.0;
  c.windows = 1;
  c.blocks = 2;
  c.inertia = rough ? 0.1 : 0.0;
  return c;
}

// A checkpoint of two snapshots; its pdf entries replaced by one entry packed from (component,
// height, bin).
sim::Checkpoint pdf_checkpoint(bool rough, uint32_t component, uint32_t height, uint32_t bin) {
  sim::StatsAccumulator acc(pdf_config(rough));
  const std::vector<Vec3> r{Vec3(1, 1, 1.0), Vec3(1, 1, 5.2)}, v{Vec3(0.5, -0.5, 1.5), Vec3(0.1, 0.2, -0.3)},
      w{Vec3(0.2, 0.0, 0.0), Vec3(-0.1, 0.0, 0.0)};
  for (int k = 0; k < 2; ++k) {
    sim::Frame f;
    f.time = k;
    f.positions = r;
    f.velocities = v;
    if (rough) f.angular_velocities = w;
    acc.add(f);
  }
  sim::Checkpoint c;
  acc.save(c, "s.");
  const int64_t packed = (int64_t{component} << 28) | (int64_t{height} << 16) | bin;
  c.put("s.pdf_entries", std::vector<int64_t>{packed});
  c.put("s.pdf_starts", std::vector<int64_t>{0, 1});
  return c;
}

bool taken(bool rough, uint32_t component, uint32_t height, uint32_t bin) {
  try {
    sim::StatsAccumulator(pdf_config(rough)).restore(pdf_checkpoint(rough, component, height, bin), "s.");
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

TEST(CheckpointRanges, APdfEntryIsTakenAtTheEndsOfItsRangesAndRefusedOnePast) {
  constexpr uint32_t kBins = 4, kHeights = 2;
  for (uint32_t comp = 0; comp < 3; ++comp) {  // vx, vy, vz: a speed bin of [0, pdf_bins)
    EXPECT_TRUE(taken(false, comp, 0, 0));
    EXPECT_TRUE(taken(false, comp, kHeights - 1, kBins - 1));
    EXPECT_FALSE(taken(false, comp, 0, kBins)) << comp;
    EXPECT_FALSE(taken(false, comp, kHeights, 0)) << comp;
  }
  for (uint32_t comp = 3; comp < 6; ++comp) {  // their overflows: bin 0 (below) or 1 (above)
    EXPECT_TRUE(taken(false, comp, 0, 0)) << comp;
    EXPECT_TRUE(taken(false, comp, kHeights - 1, 1)) << comp;
    EXPECT_FALSE(taken(false, comp, 0, 2)) << comp;
  }
  EXPECT_FALSE(taken(false, 6, 0, 0));  // omega_x's entries: a rough gas's only
  EXPECT_FALSE(taken(false, 7, 0, 0));
  EXPECT_TRUE(taken(true, 7, 0, 1));    // omega_x's overflow, above
  EXPECT_FALSE(taken(true, 7, 0, 2));
  EXPECT_FALSE(taken(true, 8, 0, 0));   // no component 8
}

}  // namespace
