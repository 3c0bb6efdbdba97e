// Checkpoints: a kernel (and its statistics) saved mid-run, written to HDF5, read back and
// restored into a fresh kernel continues bit for bit: the same frames, the same counters, the
// same statistics as the run that was never stopped.
#include <limits>
#include <cmath>
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/drive.h"
#include "io/checkpoint_file.h"
#include "io/hdf5.h"
#include <hdf5.h>
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

struct Recorded {
  std::vector<uint64_t> bits;  // every frame's time, positions and velocities, bit for bit
  void add(const sim::Frame& f) {
    bits.push_back(std::bit_cast<uint64_t>(f.time));
    bits.push_back(f.collisions);
    for (size_t i = 0; i < f.positions.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        bits.push_back(std::bit_cast<uint64_t>(f.positions[i][a]));
        bits.push_back(std::bit_cast<uint64_t>(f.velocities[i][a]));
      }
    // Rough gases: the spins and orientations too.
    for (size_t i = 0; i < f.angular_velocities.size(); ++i) {
      for (int a = 0; a < 3; ++a) bits.push_back(std::bit_cast<uint64_t>(f.angular_velocities[i][a]));
      for (int a = 0; a < 4; ++a) bits.push_back(std::bit_cast<uint64_t>(f.orientations[i].coeffs()[a]));
    }
  }
};

struct GasRun {
  sim::Kernel kernel;
  sim::StatsAccumulator stats;
  Recorded frames;

  // law: a law's name, or "rough-" and a law's name for a rough gas (every contact rough), or
  // "gravity-" and a law's name for a gas under gravity (on a fixed floor that takes speed: balls
  // come to rest on it), or "jitter-" and a law's name for a gas under g-jitter (two tones).
  GasRun(const std::string& law, double e)
      : kernel(gas(e, law.rfind("rough-", 0) == 0, law.rfind("gravity-", 0) == 0 ? -0.5 : 0.0, law.rfind("jitter-", 0) == 0),
               sim::make_wall_law(drive(law), 60.0)),
        stats(config()) {
    // Subscribers of every kind, attached in the same order by both runs.
    kernel.subscribe(sim::SamplingRule::collisions(97),
                     [this](const sim::Frame& f) { frames.add(f); });
    kernel.subscribe(sim::SamplingRule::time(0.37), [this](const sim::Frame& f) { stats.add(f); });
    kernel.subscribe(sim::SamplingRule::at_phase(0.25),
                     [this](const sim::Frame& f) { stats.add_phase(f); });
    kernel.subscribe(sim::SamplingRule::once_after(40.0),
                     [this](const sim::Frame& f) { frames.add(f); });
  }
  static sim::GasParams gas(double e, bool rough = false, double gravity = 0.0, bool jitter = false) {
    sim::GasParams g;
    g.n = 301, g.e = e, g.seed = 5;  // odd: 3n normals leave a spare pending
    g.gravity = gravity;
    if (jitter) g.jitter = {{0.05, 0.13, 0.2}, {0.02, 1.1, 1.0}};  // the clock's epoch moves its phases
    if (rough) g.rough.beta = 0.4, g.rough.beta_wall = 0.1, g.rough.beta_side = -0.5;
    return g;
  }
  static sim::DriveParams drive(const std::string& law) {
    sim::DriveParams d;
    const size_t dash = law.find('-');
    d.law = sim::law_from_name(dash == std::string::npos ? law : law.substr(dash + 1)), d.amplitude = 1.0, d.period = 2.0;
    if (law.rfind("gravity-", 0) == 0) d.e_wall = 0.8;
    return d;
  }
  static sim::StatsConfig config() {
    sim::StatsConfig c;
    c.pdf_z = {5.0, 30.0};
    c.phase_bins = 4;
    c.time_sampling = true;  // the statistics' frames come every 0.37: the flux's error from Q
    return c;
  }
};

std::vector<uint64_t> bits_of(const sim::StatsResult& r) {
  std::vector<uint64_t> out{r.samples, std::bit_cast<uint64_t>(r.convergence),
                            std::bit_cast<uint64_t>(r.verdict.whole.collisions_per_ball),
                            std::bit_cast<uint64_t>(r.verdict.whole.effective_samples)};
  // Values and errors (the flux's come from the snapshots' heights, phases and walls).
  for (const auto* tables : {&r.profiles, &r.pairs})
    for (const auto& [name, t] : *tables) {
      for (double x : t.value) out.push_back(std::bit_cast<uint64_t>(x));
      for (double x : t.error) out.push_back(std::bit_cast<uint64_t>(x));
    }
  for (const auto& p : {r.pdf[0], r.pdf[1], r.pdf[2], r.phase_pdf_vz}) {
    for (double x : p.count) out.push_back(std::bit_cast<uint64_t>(x));
    for (double x : p.overflow) out.push_back(std::bit_cast<uint64_t>(x));
  }
  for (const auto& [name, t] : r.phase_profiles)
    for (double x : t.value) out.push_back(std::bit_cast<uint64_t>(x));
  return out;
}

// A saw-tooth gas's checkpoint (its kernel under "k.", its statistics under "stats.") after
// `collisions` ball-ball collisions.
sim::Checkpoint saved_after(uint64_t collisions) {
  GasRun a("sawtooth", 0.9);
  a.kernel.run({collisions});
  sim::Checkpoint c;
  a.kernel.save(c, "k.");
  a.stats.save(c, "stats.");
  return c;
}

// Whether a fresh gas refuses `good` with the array `key` (integers or reals) changed by
// `change`: its kernel for a "k." key, its statistics for a "stats." one.
template <typename Value, typename Change>
bool refuses(const sim::Checkpoint& good, const std::string& key, Change change) {
  sim::Checkpoint c = good;
  std::vector<Value> v;
  if constexpr (std::is_same_v<Value, double>) v = c.reals(key);
  else v = c.ints(key);
  change(v);
  c.put(key, v);
  GasRun b("sawtooth", 0.9);
  try {
    if (key.rfind("stats.", 0) == 0) b.stats.restore(c, "stats.");
    else b.kernel.restore(c, "k.");
  } catch (const std::runtime_error&) {
    return true;
  }
  return false;
}

// Whether a fresh gas takes `good` as it is (kernel and statistics).
bool takes(const sim::Checkpoint& good) {
  GasRun b("sawtooth", 0.9);
  try {
    b.kernel.restore(good, "k.");
    b.stats.restore(good, "stats.");
  } catch (const std::runtime_error&) {
    return false;
  }
  return true;
}

class CheckpointResume : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckpointResume, ContinuesBitForBitThroughAnHdf5File) {
  const std::string law = GetParam();
  const double e = law == "static" || law == "gravity-static" ? 1.0 : 0.9;
  if (law.rfind("rough-", 0) == 0) {
    ASSERT_TRUE(GasRun(law, e).kernel.rough());
  }
  GasRun a(law, e);
  // Under g-jitter, saved after the clock has moved its epoch (every 64 periods of 2): the phases
  // of the tones then depend on it, and a resumed run must take it from the checkpoint.
  if (law.rfind("jitter-", 0) == 0) {
    a.kernel.run({UINT64_MAX, 300.0});
    ASSERT_GT(a.kernel.time(), 2 * 64 * 2.0);
  } else {
    a.kernel.run({30000});
  }
  sim::Checkpoint saved;
  a.kernel.save(saved, "kernel.");
  a.stats.save(saved, "stats.");
  const size_t frames_at_save = a.frames.bits.size();
  const uint64_t end = a.kernel.collisions() + 30000;
  a.kernel.run({end});

  // Through a file, as `run --resume` reads it.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("vibrobox-ckpt-" + law + ".h5")).string();
  {
    h5::Handle f = h5::create_file(path);
    io::write_checkpoint(f.id(), "checkpoint", saved);
  }
  sim::Checkpoint loaded;
  {
    h5::Handle f = h5::open_file(path);
    loaded = io::read_checkpoint(f.id(), "checkpoint");
  }
  std::filesystem::remove(path);
  EXPECT_TRUE(loaded == saved);

  GasRun b(law, e);
  b.kernel.restore(loaded, "kernel.");
  b.stats.restore(loaded, "stats.");
  b.kernel.run({end});

  ASSERT_EQ(a.kernel.collisions(), b.kernel.collisions());
  EXPECT_EQ(std::bit_cast<uint64_t>(a.kernel.time()), std::bit_cast<uint64_t>(b.kernel.time()));
  EXPECT_EQ(a.kernel.wall_events(), b.kernel.wall_events());
  EXPECT_EQ(a.kernel.counters().crossings, b.kernel.counters().crossings);
  const std::vector<uint64_t> after(a.frames.bits.begin() + frames_at_save, a.frames.bits.end());
  EXPECT_GT(after.size(), 1000u);
  EXPECT_TRUE(after == b.frames.bits) << law << ": frames after the checkpoint differ";
  EXPECT_TRUE(bits_of(a.stats.result()) == bits_of(b.stats.result()))
      << law << ": statistics differ";
  EXPECT_GT(a.stats.samples(), 10u);
  if (law == "gravity-static") {
    EXPECT_GT(a.kernel.counters().rests, 10u) << "balls came to rest on the floor, and resumed so";
    EXPECT_EQ(a.kernel.counters().rests, b.kernel.counters().rests);
  }
}

INSTANTIATE_TEST_SUITE_P(Laws, CheckpointResume,
                         ::testing::Values("static", "sawtooth", "biparabolic", "sine", "thermal", "rough-sawtooth",
                                           "rough-thermal", "gravity-static", "gravity-biparabolic", "jitter-sawtooth",
                                           "jitter-static"));

TEST(Checkpoint, RefusesAStateOfAnotherSizeOrWithLinksOutOfRange) {
  GasRun a("sawtooth", 0.9);
  a.kernel.run({1000});
  sim::Checkpoint c;
  a.kernel.save(c, "k.");
  sim::GasParams g = GasRun::gas(0.9);
  g.n = 302;
  sim::Kernel other(g, sim::make_wall_law(GasRun::drive("sawtooth"), 60.0));
  EXPECT_THROW(other.restore(c, "k."), std::runtime_error);  // 301 balls into 302
  std::vector<int64_t> bad = c.ints("k.grid.next");
  bad[3] = 100000;
  c.put("k.grid.next", bad);
  GasRun b("sawtooth", 0.9);
  EXPECT_THROW(b.kernel.restore(c, "k."), std::runtime_error);
  sim::Checkpoint missing;
  EXPECT_THROW(b.kernel.restore(missing, "k."), std::runtime_error);
}

// The statistics' collision counts, one per snapshot, are refused when one is negative (in
// order) or when they decrease (none negative): each fault on its own.
TEST(Checkpoint, StatisticsCollisionCountsNegativeOrDecreasingAreRefusedEachOnItsOwn) {
  const sim::Checkpoint good = saved_after(3000);
  const std::vector<int64_t> counts = good.ints("stats.collisions");
  ASSERT_GE(counts.size(), 3u);
  EXPECT_TRUE(refuses<int64_t>(good, "stats.collisions", [](auto& c) { c[0] = -1; }));  // still in order
  EXPECT_TRUE(refuses<int64_t>(good, "stats.collisions", [&](auto& c) {
    std::swap(c[1], c[2]);  // none negative
    ASSERT_NE(c, counts);
  }));
  EXPECT_TRUE(takes(good));
}

// The frame subscribers' tables (their kinds and counters, their times) must each be of the
// run's subscribers: a table of another length is refused even when the other one fits.
TEST(Checkpoint, SubscriberTablesOfAnotherLengthAreRefusedEachOnItsOwn) {
  const sim::Checkpoint good = saved_after(1000);
  // One subscriber more; one fewer.
  EXPECT_TRUE(refuses<int64_t>(good, "k.subscriptions", [](auto& s) { s.insert(s.end(), s.begin(), s.begin() + 4); }));
  EXPECT_TRUE(refuses<double>(good, "k.subscription_times", [](auto& t) { t.resize(t.size() - 2); }));
  EXPECT_TRUE(takes(good));
}

// The cell list's indices are refused one past either end of their range, not only far out:
// a link or head is a ball (0 to N - 1) or none (-1), a ball's cell one of the grid's.
TEST(Checkpoint, GridIndicesJustPastTheirRangeAreRefused) {
  const sim::Checkpoint good = saved_after(1000);
  const int64_t balls = static_cast<int64_t>(good.reals("k.r").size() / 3);
  const int64_t cells = static_cast<int64_t>(good.ints("k.grid.head").size());
  const std::pair<const char*, std::pair<int64_t, int64_t>> keys[] = {
      {"k.grid.head", {-1, balls}}, {"k.grid.next", {-1, balls}}, {"k.grid.prev", {-1, balls}}, {"k.grid.cell", {0, cells}}};
  for (const auto& [key, range] : keys)
    for (const int64_t x : {range.first - 1, range.second})
      EXPECT_TRUE(refuses<int64_t>(good, key, [x](auto& v) { v[v.size() / 2] = x; })) << key << " = " << x;
  EXPECT_TRUE(takes(good));
}

// A state the kernel cannot be in (from a damaged or forged file) is refused, whatever the
// arrays' sizes: NaN, a ball outside the cell, two balls overlapping, a time stamp ahead.
TEST(Checkpoint, RefusesAStateTheKernelCannotBeIn) {
  const sim::Checkpoint good = saved_after(1000);
  const double clock = good.reals("k.clock")[0];
  EXPECT_TRUE(refuses<double>(good, "k.v", [](auto& v) { v[4] = std::nan(""); }));
  EXPECT_TRUE(refuses<double>(good, "k.r", [](auto& r) { r[0] = -3.0; }));  // x outside
  EXPECT_TRUE(refuses<double>(good, "k.r", [](auto& r) { for (int k = 0; k < 3; ++k) r[3 + k] = r[k]; }));  // 1 on 0
  EXPECT_TRUE(refuses<double>(good, "k.t", [clock](auto& t) { t[7] = clock + 1.0; }));
  EXPECT_TRUE(refuses<double>(good, "k.clock", [](auto& c) { c[0] = std::numeric_limits<double>::infinity(); }));
  EXPECT_TRUE(takes(good));  // the untouched state is taken
}

// Integer arrays go into the file in 32 bits where every value fits, in 64 where one does not,
// and come back as they were either way.
TEST(Checkpoint, IntegersAreStoredNarrowWhereTheyFitAndComeBackExact) {
  sim::Checkpoint c;
  c.put("small", std::vector<int64_t>{0, -1, INT32_MAX, INT32_MIN, 7});
  c.put("large", std::vector<int64_t>{1, int64_t{INT32_MAX} + 1, INT64_MIN, INT64_MAX});
  c.put("none", std::vector<int64_t>{});
  const std::string path = (std::filesystem::temp_directory_path() / "vibrobox-ckpt-ints.h5").string();
  {
    h5::Handle f = h5::create_file(path);
    io::write_checkpoint(f.id(), "checkpoint", c);
  }
  auto stored_bytes = [&](const char* name) {
    h5::Handle f = h5::open_file(path);
    const hid_t set = H5Dopen2(f.id(), (std::string("checkpoint/") + name).c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(set);
    const size_t bytes = H5Tget_size(type);
    H5Tclose(type), H5Dclose(set);
    return bytes;
  };
  EXPECT_EQ(stored_bytes("small"), 4u);
  EXPECT_EQ(stored_bytes("large"), 8u);
  sim::Checkpoint back;
  {
    h5::Handle f = h5::open_file(path);
    back = io::read_checkpoint(f.id(), "checkpoint");
  }
  std::filesystem::remove(path);
  EXPECT_TRUE(back == c);
}

}  // namespace
