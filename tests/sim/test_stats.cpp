// The statistics module on hand-made snapshots with known answers: binning, pair averages,
// windows, block errors, pdf normalisation, cell-frame velocities.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/block_average.h"
#include "sim/checkpoint.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

struct Snapshot {
  std::vector<Vec3> r, v;
  sim::Frame frame(double t, double offset = 0.0, double speed = 0.0) const {
    sim::Frame f;
    f.time = t;
    f.wall_offset = offset;
    f.wall_speed = speed;
    f.positions = r;
    f.velocities = v;
    return f;
  }
};

sim::StatsConfig small_config() {
  sim::StatsConfig c;
  c.height = 11.0;  // ball centres in [0.5, 10.5]: 10 bins of width 1
  c.bins = 10;
  c.pdf_z = {1.0, 5.2};
  c.pdf_bins = 4;
  c.pdf_vmax = 2.0;  // speed bins [-2,-1), [-1,0), [0,1), [1,2)
  c.windows = 2;
  c.blocks = 2;
  return c;
}

TEST(Stats, BinsProfilesAndPairs) {
  sim::StatsAccumulator acc(small_config());
  // Bin 0 (z in [0.5, 1.5)): one ball up at vz = 2, one down at -1; bin 1: one ball, vz = 0.5.
  Snapshot s{{Vec3(1, 1, 0.7), Vec3(1, 1, 1.4), Vec3(1, 1, 2.0)},
             {Vec3(1, 0, 2), Vec3(0, 3, -1), Vec3(0, 0, 0.5)}};
  for (int k = 0; k < 4; ++k) acc.add(s.frame(k));
  const sim::StatsResult r = acc.result();
  ASSERT_EQ(r.z.size(), 10u);
  EXPECT_DOUBLE_EQ(r.z[0], 1.0);
  EXPECT_DOUBLE_EQ(r.z_pair[0], 1.5);
  const int whole = 2;  // rows: window 1, window 2, whole run
  auto at = [&](const char* name, int c) { return r.profiles.at(name).at(whole, c); };
  EXPECT_DOUBLE_EQ(at("n", 0), 2.0);
  EXPECT_DOUBLE_EQ(at("N_plus", 0), 1.0);
  EXPECT_DOUBLE_EQ(at("N_minus", 0), 1.0);
  EXPECT_DOUBLE_EQ(at("F_plus", 0), 2.0);
  EXPECT_DOUBLE_EQ(at("F_minus", 0), -1.0);
  EXPECT_DOUBLE_EQ(at("P_plus", 0), 4.0);
  EXPECT_DOUBLE_EQ(at("P_minus", 0), 1.0);
  EXPECT_DOUBLE_EQ(at("T_plus", 0), 4.0);
  EXPECT_DOUBLE_EQ(at("T_minus", 0), 1.0);
  EXPECT_DOUBLE_EQ(at("Vz_mean", 0), 0.5);
  EXPECT_DOUBLE_EQ(at("Tx", 0), 0.5);
  EXPECT_DOUBLE_EQ(at("Ty", 0), 4.5);
  EXPECT_DOUBLE_EQ(at("Tz", 0), 2.5);
  EXPECT_DOUBLE_EQ(at("flux", 0), 1.0);
  EXPECT_TRUE(std::isnan(at("T_plus", 5)));  // empty bin: undefined, not zero
  EXPECT_DOUBLE_EQ(at("n", 5), 0.0);
  // Pairs: bins 0 and 1 averaged; ratios from the pair sums.
  const auto& pair = r.pairs.at("n");
  EXPECT_DOUBLE_EQ(pair.at(whole, 0), 1.5);
  EXPECT_DOUBLE_EQ(r.pairs.at("T_plus").at(whole, 0), (4.0 + 0.25) / 2.0);
  EXPECT_DOUBLE_EQ(r.pairs.at("n").at(whole, 1), 0.5);
  // Identical snapshots: zero block error.
  EXPECT_DOUBLE_EQ(r.profiles.at("n").err(whole, 0), 0.0);
}

TEST(Stats, WindowsAreEqualInTimeAndErrorsComeFromBlocks) {
  sim::StatsConfig c = small_config();
  sim::StatsAccumulator acc(c);
  // Snapshots at t = 0..7; n in bin 0 alternates between blocks: 1 ball in t < 2, 3 balls after.
  for (int t = 0; t < 8; ++t) {
    Snapshot s;
    const int balls = t < 2 ? 1 : 3;
    for (int k = 0; k < balls; ++k) {
      s.r.emplace_back(1, 1 + 2 * k, 1.0);
      s.v.emplace_back(0, 0, 1);
    }
    acc.add(s.frame(t));
  }
  const sim::StatsResult r = acc.result();
  ASSERT_EQ(r.window_edges.size(), 3u);
  EXPECT_DOUBLE_EQ(r.window_edges[1], 3.5);
  const auto& n = r.profiles.at("n");
  // Window 1 = t 0..3 (n = 1, 1, 3, 3), window 2 = t 4..7 (n = 3).
  EXPECT_DOUBLE_EQ(n.at(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(n.at(1, 0), 3.0);
  EXPECT_DOUBLE_EQ(n.at(2, 0), 2.5);  // whole run: (1 + 1 + 6 x 3) / 8
  // Two blocks in window 1: means 1 and 3, so the error is |3 - 1| / 2 = 1.
  EXPECT_DOUBLE_EQ(n.err(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(n.err(1, 0), 0.0);
}

TEST(Stats, PdfsAreNormalisedAndCountsKept) {
  sim::StatsAccumulator acc(small_config());
  Snapshot s{{Vec3(1, 1, 1.0), Vec3(1, 1, 1.2), Vec3(1, 1, 1.3), Vec3(1, 1, 5.0)},
             {Vec3(0.5, 0, -1.5), Vec3(-0.5, 0, 0.5), Vec3(0, 0, 0.7), Vec3(0, 0, 9.0)}};
  acc.add(s.frame(0));
  acc.add(s.frame(1));
  const sim::StatsResult r = acc.result();
  const auto& vz = r.pdf[0];
  ASSERT_EQ(vz.positions, 2);
  EXPECT_DOUBLE_EQ(vz.z[0], 1.0);
  EXPECT_DOUBLE_EQ(vz.z[1], 5.0);  // the centre of the raw bin holding z = 5.2
  const int whole = 2;
  EXPECT_DOUBLE_EQ(vz.counts(whole, 0, 0), 2.0);  // -1.5, twice
  EXPECT_DOUBLE_EQ(vz.counts(whole, 0, 2), 4.0);  // 0.5 and 0.7, twice
  // Normalised over the range with bin width 1: 2/6 and 4/6.
  EXPECT_DOUBLE_EQ(vz.at(whole, 0, 0), 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(vz.at(whole, 0, 2), 4.0 / 6.0);
  // Out of range (vz = 9): in no speed bin but in the overflow above; that position has no other
  // ball.
  double sum = 0;
  for (int b = 0; b < 4; ++b) sum += vz.counts(whole, 1, b);
  EXPECT_EQ(sum, 0.0);
  EXPECT_DOUBLE_EQ(vz.outside(whole, 1, 1), 2.0);
  EXPECT_DOUBLE_EQ(vz.outside(whole, 1, 0), 0.0);
  EXPECT_DOUBLE_EQ(vz.outside(whole, 0, 1), 0.0);
  // vx pdf at z = 1: 0.5 in [0, 1), -0.5 in [-1, 0), 0 in [0, 1).
  EXPECT_DOUBLE_EQ(r.pdf[1].counts(whole, 0, 2), 4.0);
  EXPECT_DOUBLE_EQ(r.pdf[1].counts(whole, 0, 1), 2.0);
}

// Balls beyond the speed range are counted per row and position, below and above, and the pdf
// is the density of all the balls there: Σ value dv = 1 - the fraction outside.
TEST(Stats, BallsOutsideTheSpeedRangeAreCountedAsOverflow) {
  sim::StatsConfig c = small_config();  // V_e = 1 in mind: vmax = 2, 4 bins of width 1
  c.phase_bins = 2;
  sim::StatsAccumulator acc(c);
  // At z = 1: one ball at 10 V_e, one at -10 (vx = 0.5), two in range; at z = 5: one at 2 exactly
  // (the range is [-2, 2): above).
  Snapshot s{
      {Vec3(1, 1, 1.0), Vec3(1, 1, 1.1), Vec3(1, 1, 1.2), Vec3(1, 1, 1.3), Vec3(1, 1, 5.0)},
      {Vec3(0, 0, 10.0), Vec3(0.5, 0, -10.0), Vec3(0, 0, 0.5), Vec3(0, 0, -1.5), Vec3(0, 0, 2.0)}};
  for (int t = 0; t < 4; ++t) {
    sim::Frame f = s.frame(t);
    f.phase = 0.25;
    acc.add(f);
    acc.add_phase(f);
  }
  const sim::StatsResult r = acc.result();
  const int whole = 2;
  const sim::PdfTable& vz = r.pdf[0];
  ASSERT_EQ(vz.overflow.size(), 3u * 2 * 2);  // [rows][positions][below, above]
  EXPECT_DOUBLE_EQ(vz.outside(whole, 0, 0), 4.0);
  EXPECT_DOUBLE_EQ(vz.outside(whole, 0, 1), 4.0);
  EXPECT_DOUBLE_EQ(vz.outside(0, 0, 1), 2.0);  // window 1: two snapshots
  EXPECT_DOUBLE_EQ(vz.outside(whole, 1, 1), 4.0);
  EXPECT_DOUBLE_EQ(vz.overflow_fraction(whole, 0), 0.5);
  EXPECT_DOUBLE_EQ(vz.overflow_fraction(whole, 1), 1.0);
  // value = count / (all 16 balls seen at z = 1 x dv = 1): 4/16 at -1.5, 4/16 at 0.5.
  EXPECT_DOUBLE_EQ(vz.at(whole, 0, 0), 4.0 / 16.0);
  EXPECT_DOUBLE_EQ(vz.at(whole, 0, 2), 4.0 / 16.0);
  double integral = 0;
  for (int b = 0; b < vz.bins; ++b) integral += vz.at(whole, 0, b) * 1.0;
  EXPECT_DOUBLE_EQ(integral, 1.0 - vz.overflow_fraction(whole, 0));
  // vx of the same balls: all in range, nothing outside.
  EXPECT_DOUBLE_EQ(r.pdf[1].outside(whole, 0, 0) + r.pdf[1].outside(whole, 0, 1), 0.0);
  // Phase-resolved the same: 4 frames in phase bin 0.
  const sim::PdfTable& ph = r.phase_pdf_vz;
  EXPECT_DOUBLE_EQ(ph.outside(0, 0, 0), 4.0);
  EXPECT_DOUBLE_EQ(ph.outside(0, 0, 1), 4.0);
  EXPECT_DOUBLE_EQ(ph.at(0, 0, 2), 4.0 / 16.0);
  EXPECT_DOUBLE_EQ(ph.outside(1, 0, 0), 0.0);
  // Through a checkpoint: the same counts, and a forged overflow entry is refused.
  sim::Checkpoint saved;
  acc.save(saved, "s.");
  sim::StatsAccumulator back(c);
  back.restore(saved, "s.");
  EXPECT_EQ(back.result().pdf[0].overflow, vz.overflow);
  EXPECT_EQ(back.result().phase_pdf_vz.overflow, ph.overflow);
  std::vector<int64_t> entries = saved.ints("s.pdf_entries");
  entries[0] = (int64_t{3} << 28) | 2;  // an overflow "bin" 2: neither below nor above
  saved.put("s.pdf_entries", entries);
  EXPECT_THROW(sim::StatsAccumulator(c).restore(saved, "s."), std::runtime_error);
}

TEST(Stats, RoughGasAddsRotationalTemperaturesTheirSplitAndTheOmegaPdf) {
  sim::StatsConfig c = small_config();
  c.inertia = 0.1;  // I = q m (D/2)^2 with q = 2/5
  sim::StatsAccumulator acc(c);
  // Bin 0: A up (vz = 2) spinning at (1, 2, 3), B down (vz = -1) at (0, 0, 1); bin 1: C; bin 4
  // (the second pdf position): D spinning at omega_x = -7, beyond the omega_x range
  // w = vmax / sqrt(I) = 6.32.
  Snapshot s{{Vec3(1, 1, 0.7), Vec3(1, 1, 1.4), Vec3(1, 1, 2.0), Vec3(1, 1, 5.2)},
             {Vec3(1, 0, 2), Vec3(0, 2, -1), Vec3(0, 0, 0.5), Vec3(0, 0, 0)}};
  const std::vector<Vec3> w = {Vec3(1, 2, 3), Vec3(0, 0, 1), Vec3(2, 0, 0), Vec3(-7, 0, 0)};
  for (int k = 0; k < 4; ++k) {
    sim::Frame f = s.frame(k);
    f.angular_velocities = w;
    acc.add(f);
  }
  EXPECT_TRUE(acc.rough());
  const sim::StatsResult r = acc.result();
  auto at = [&](const char* name, int col) { return r.profiles.at(name).at(2, col); };
  EXPECT_DOUBLE_EQ(at("Trot_x", 0), 0.1 * 1.0 / 2);
  EXPECT_DOUBLE_EQ(at("Trot_y", 0), 0.1 * 4.0 / 2);
  EXPECT_DOUBLE_EQ(at("Trot_z", 0), 0.1 * 10.0 / 2);
  EXPECT_DOUBLE_EQ(at("T_rot", 0), 0.1 * 15.0 / 6);
  EXPECT_DOUBLE_EQ(at("T_rot_plus", 0), 0.1 * 14.0 / 3);  // A alone moves up
  EXPECT_DOUBLE_EQ(at("T_rot_minus", 0), 0.1 * 1.0 / 3);
  EXPECT_DOUBLE_EQ(at("T_tr", 0), 10.0 / 6);               // (1 + 4 + 4 + 1) / (3 x 2)
  EXPECT_DOUBLE_EQ(at("R", 0), 0.15);                       // Tz = 2.5 differs from T_tr
  EXPECT_DOUBLE_EQ(at("Trot_x", 1), 0.4);
  EXPECT_TRUE(std::isnan(at("T_rot_plus", 1)) == false);   // C moves up
  EXPECT_TRUE(std::isnan(at("T_rot_minus", 1)));            // and none down
  EXPECT_DOUBLE_EQ(r.pairs.at("T_rot").at(2, 0), 0.1 * (15.0 + 4.0) / 9);
  // omega_x's pdf over [-6.32, 6.32) in bins as wide as the velocities' (1): 13 of 0.973; A at
  // omega_x = 1 in bin 7, B at 0 in bin 6, D below the range.
  const sim::PdfTable& p = r.pdf_wx;
  ASSERT_EQ(p.positions, 2);
  EXPECT_EQ(r.pdf[0].v[1], -2.0 + 1.5 * (2 * 2.0 / 4));  // the speeds' axis, to the bit as before
  ASSERT_EQ(p.bins, 13);
  const double dw = 2 * 2.0 / std::sqrt(0.1) / 13;
  EXPECT_NEAR(p.v[0], -6 * dw, 1e-12);
  EXPECT_DOUBLE_EQ(p.counts(2, 0, 7), 4.0);
  EXPECT_DOUBLE_EQ(p.counts(2, 0, 6), 4.0);
  EXPECT_NEAR(p.at(2, 0, 7), 0.5 / dw, 1e-12);
  EXPECT_DOUBLE_EQ(p.outside(2, 1, 0), 4.0);
  // Through a checkpoint, the same; a smooth gas's accumulator has none of it.
  sim::Checkpoint saved;
  acc.save(saved, "s.");
  sim::StatsAccumulator back(c);
  back.restore(saved, "s.");
  EXPECT_EQ(back.result().profiles.at("T_rot_plus").at(2, 0), at("T_rot_plus", 0));
  EXPECT_EQ(back.result().profiles.at("R").at(2, 1), at("R", 1));
  EXPECT_EQ(back.result().pdf_wx.count, p.count);
  sim::StatsAccumulator smooth(small_config());
  smooth.add(s.frame(0));
  EXPECT_EQ(smooth.result().profiles.count("T_rot"), 0u);
  EXPECT_EQ(smooth.result().pdf_wx.positions, 0);
  EXPECT_THROW(acc.add(s.frame(5)), std::invalid_argument);  // a rough gas's frame lacks its spins
}

// A ball with vz = 0 is in neither split, for its spin as for its translation: with one ball
// up, one at vz = 0 and one down in a bin, the + and - sums hold one ball each, and the sum rule
// N+ T_rot+ + N- T_rot- + (the still ball's I w^2 / 3) = N T_rot holds exactly.
TEST(Stats, ABallWithNoVerticalSpeedIsInNeitherSplitOfItsSpinNorOfItsTranslation) {
  sim::StatsConfig c = small_config();
  c.inertia = 0.1;
  sim::StatsAccumulator acc(c);
  Snapshot s{{Vec3(1, 1, 0.6), Vec3(2, 1, 0.8), Vec3(3, 1, 1.0)}, {Vec3(0, 0, 1), Vec3(0.5, 0, 0), Vec3(0, 0, -2)}};
  const std::vector<Vec3> w = {Vec3(1, 0, 0), Vec3(0, 3, 0), Vec3(0, 0, 2)};
  for (int k = 0; k < 4; ++k) {
    sim::Frame f = s.frame(k);
    f.angular_velocities = w;
    acc.add(f);
  }
  const sim::StatsResult r = acc.result();
  auto at = [&](const char* name) { return r.profiles.at(name).at(2, 0); };
  EXPECT_DOUBLE_EQ(at("n"), 3.0);
  EXPECT_DOUBLE_EQ(at("N_plus"), 1.0);
  EXPECT_DOUBLE_EQ(at("N_minus"), 1.0);
  EXPECT_DOUBLE_EQ(at("T_plus"), 1.0);
  EXPECT_DOUBLE_EQ(at("T_minus"), 4.0);
  EXPECT_DOUBLE_EQ(at("T_rot_plus"), 0.1 * 1.0 / 3);
  EXPECT_DOUBLE_EQ(at("T_rot_minus"), 0.1 * 4.0 / 3);
  EXPECT_DOUBLE_EQ(at("T_rot"), 0.1 * 14.0 / 9);
  EXPECT_NEAR(at("N_plus") * at("T_rot_plus") + at("N_minus") * at("T_rot_minus") + 0.1 * 9.0 / 3,
              at("n") * at("T_rot"), 1e-15);
}

TEST(Stats, CellFrameSubtractsTheWallSpeedAndBinsInTheCellFrame) {
  sim::StatsConfig c = small_config();
  c.cell_frame = true;
  sim::StatsAccumulator acc(c);
  // The wall is at s = 3 moving at +1: a ball at lab z = 4 (cell z' = 1) with vz = 1.5 has
  // cell-frame vz = 0.5.
  Snapshot s{{Vec3(1, 1, 4.0)}, {Vec3(0, 0, 1.5)}};
  acc.add(s.frame(0, 3.0, 1.0));
  acc.add(s.frame(1, 3.0, 1.0));
  const sim::StatsResult r = acc.result();
  EXPECT_DOUBLE_EQ(r.profiles.at("n").at(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(r.profiles.at("F_plus").at(2, 0), 0.5);
}

TEST(Stats, PhaseResolvedProfilesFallInTheirPhaseBins) {
  sim::StatsConfig c = small_config();
  c.phase_bins = 4;
  sim::StatsAccumulator acc(c);
  Snapshot s{{Vec3(1, 1, 1.0)}, {Vec3(0, 0, 1.0)}};
  sim::Frame f = s.frame(0);
  f.phase = 0.3;  // bin 1
  acc.add_phase(f);
  const sim::StatsResult r = acc.result();
  ASSERT_EQ(r.phase.size(), 4u);
  EXPECT_DOUBLE_EQ(r.phase[1], 0.375);
  EXPECT_DOUBLE_EQ(r.phase_profiles.at("n").at(1, 0), 1.0);
  EXPECT_TRUE(std::isnan(r.phase_profiles.at("n").at(0, 0)));  // no sample in bin 0
  EXPECT_DOUBLE_EQ(r.phase_pdf_vz.counts(1, 0, 3), 1.0);
}

// The flux's error under time sampling (StatsAccumulator's flux_error) on one ball, by hand.
// Q_b = dz (balls above bin b) + the ball's height above b's floor when in b; snapshots at
// t = 0..4 (h = 1, span 4); with so few snapshots a single phase bin, and no wall motion (the
// drive's term is 0). error^2 = 2 var(Q) / span^2 + the block error^2 of the remainder
// D_k = F_k - (Q_k+1 - Q_k) / h.
TEST(Stats, FluxErrorUnderTimeSamplingFromTheSumsItIsTheDerivativeOf) {
  sim::StatsConfig c = small_config();  // 10 bins of width 1 from z = 0.5, 2 windows, 2 blocks
  c.time_sampling = true;
  sim::StatsAccumulator acc(c), by_blocks(small_config());
  const double z[5] = {1.2, 1.5, 2.3, 2.1, 1.9}, vz[5] = {0.5, 1.0, -0.5, -0.2, 0.4};
  for (int k = 0; k < 5; ++k) {
    Snapshot s{{Vec3(1, 1, z[k])}, {Vec3(0, 0, vz[k])}};
    acc.add(s.frame(k));
    by_blocks.add(s.frame(k));
  }
  const sim::StatsResult r = acc.result(), old = by_blocks.result();
  const sim::Table& flux = r.profiles.at("flux");
  const int whole = 2;  // 5 snapshots in 4 blocks: D's 4 values one per block
  // Bin 0 (z in [0.5, 1.5)): Q = 0.7, 1, 1, 1, 1 (the ball in it at 0.2 above, then above it),
  // F = 0.5, 0, 0, 0, 0; D = 0.2, 0, 0, 0, less their mean 0.05: 0.15, -0.05, -0.05, -0.05,
  // whose block error is sqrt(0.03 / 3 / 4); var(Q) = 0.072 / 4.
  EXPECT_NEAR(flux.err(whole, 0), std::sqrt(2 * (0.072 / 4) / 16 + 0.03 / 3 / 4), 1e-12);
  // Bin 1: Q = 0, 0, 0.8, 0.6, 0.4, F = 0, 1, -0.5, -0.2, 0.4; D = 0, 0.2, -0.3, 0, less -0.025:
  // sum of squares 0.1275; var(Q) = 0.512 / 4.
  EXPECT_NEAR(flux.err(whole, 1), std::sqrt(2 * (0.512 / 4) / 16 + 0.1275 / 3 / 4), 1e-12);
  // The pair of bins 0 and 1: the mean of their F and Q. Q = 0.35, 0.5, 0.9, 0.8, 0.7
  // (var 0.2 / 4), D = 0.1, 0.1, -0.15, 0, less 0.0125: sum of squares 0.041875.
  EXPECT_NEAR(r.pairs.at("flux").err(whole, 0), std::sqrt(2 * (0.2 / 4) / 16 + 0.041875 / 3 / 4),
              1e-12);
  // Window 2, t = 2..4 (span 2, 2 blocks): bin 1's Q = 0.8, 0.6, 0.4 (var 0.08 / 2), D = -0.3, 0.
  EXPECT_NEAR(flux.err(1, 1), std::sqrt(2 * (0.08 / 2) / 4 + 0.045 / 1 / 2), 1e-12);
  // Window 1 has 2 snapshots, too few for D's blocks: the block error, |1 - 0| / 2 in bin 1.
  EXPECT_DOUBLE_EQ(flux.err(0, 1), 0.5);
  // Sampled by collisions: the block error, of block means 0.5, -0.5, -0.2, 0.4 in bin 1.
  EXPECT_NEAR(old.profiles.at("flux").err(whole, 1), std::sqrt(0.69 / 3 / 4), 1e-12);
  // Bins of width dz = 2 (a 21 high cell): the ball crosses into bin 1 and back, and Q_0 counts it
  // dz = 2 while above. z = 1.2, 2.0, 2.8, 3.1, 2.2: Q_0 = 0.7, 1.5, 2, 2, 1.7 (var 1.148 / 4),
  // F_0 = 0.5, 1, 0, 0, 0.4; D = -0.3, 0.5, 0, 0.3, less 0.125: sum of squares 0.3675.
  {
    sim::StatsConfig wide = c;
    wide.height = 21.0;
    sim::StatsAccumulator two(wide);
    const double zw[5] = {1.2, 2.0, 2.8, 3.1, 2.2};
    for (int k = 0; k < 5; ++k) {
      Snapshot s{{Vec3(1, 1, zw[k])}, {Vec3(0, 0, vz[k])}};
      two.add(s.frame(k));
    }
    EXPECT_NEAR(two.result().profiles.at("flux").err(whole, 0),
                std::sqrt(2 * (1.148 / 4) / 16 + 0.3675 / 3 / 4), 1e-12);
  }
  // Only the flux's errors change: its values, and every other profile's values and errors, are
  // the same bits.
  auto bits = [](double x) { return std::isnan(x) ? 0 : std::bit_cast<uint64_t>(x); };
  for (const bool pair : {false, true})
    for (const auto& [name, t] : pair ? r.pairs : r.profiles)
      for (size_t i = 0; i < t.value.size(); ++i) {
        const sim::Table& o = (pair ? old.pairs : old.profiles).at(name);
        EXPECT_EQ(bits(t.value[i]), bits(o.value[i])) << name << " " << pair << " " << i;
        if (name != "flux") {
          EXPECT_EQ(bits(t.error[i]), bits(o.error[i])) << name << " " << pair << " " << i;
        }
      }
}

// What the drive does at a phase is the same in every period: no noise. A ball at rest in the
// lab seen at 20 phases exactly (h = T / 20), the wall a triangle wave s(t): Q follows s, the
// cell-frame flux -ds/dt, both functions of the phase alone, and the flux's error is 0 where its
// blocks (of half a period) see an error. And a ball at rest while the frames' wall speed jumps
// at random from snapshot to snapshot (as a saw-tooth's does at a kink, between two snapshots):
// the cell-frame flux -ds/dt n that Q does not follow is the drive's, and no noise either.
TEST(Stats, FluxErrorLeavesOutWhatTheDriveDoesAtEachPhase) {
  sim::StatsConfig c = small_config();
  c.cell_frame = true;
  c.windows = 1;
  c.blocks = 40;
  sim::StatsConfig by_blocks = c;
  c.time_sampling = true;
  for (const bool jumps : {false, true}) {
    sim::StatsAccumulator acc(c), old(by_blocks);
    uint64_t state = 12345;
    for (int k = 0; k <= 400; ++k) {  // 20 periods: 20 phase bins of 20 snapshots
      Snapshot s{{Vec3(1, 1, 5.2)}, {Vec3(0, 0, 0)}};
      const double phase = (k % 20 + 0.5) / 20, tri = phase < 0.5 ? phase : 1 - phase;
      double offset = 0.4 * tri - 0.1, speed = phase < 0.5 ? 0.8 : -0.8;
      if (jumps) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        offset = 0.0, speed = (state >> 63) ? 1.0 : -1.0;
      }
      sim::Frame f = s.frame(0.25 * k, offset, speed);
      f.phase = phase;
      acc.add(f);
      old.add(f);
    }
    const int bin = 4;  // z' = 5.2 - s in [5.1, 5.3]: bin 4 throughout
    const sim::StatsResult r = acc.result(), o = old.result();
    EXPECT_EQ(r.profiles.at("n").at(1, bin), 1.0);
    EXPECT_LT(r.profiles.at("flux").err(1, bin), 1e-12) << jumps;
    EXPECT_GT(o.profiles.at("flux").err(1, bin), 1e-3) << jumps;
  }
}

// The flux's error needs every snapshot's heights, phase and wall: a checkpoint keeps them (its
// error comes back to the bit), and one of a vibrobox before them is refused, naming them.
TEST(Stats, CheckpointKeepsTheFluxErrorsSumsAndAnOlderOneIsRefused) {
  sim::StatsConfig c = small_config();
  c.time_sampling = true;
  c.cell_frame = true;
  sim::StatsAccumulator acc(c);
  for (int k = 0; k < 7; ++k) {
    Snapshot s{{Vec3(1, 1, 1.2 + 0.3 * k), Vec3(1, 3, 6.0 - 0.2 * k)},
               {Vec3(0, 0, 0.3 * k - 1), Vec3(0, 0, 0.5)}};
    sim::Frame f = s.frame(0.4 * k, 0.1 * k, 0.25);
    f.phase = 0.1 * k;
    acc.add(f);
  }
  sim::Checkpoint saved;
  acc.save(saved, "s.");
  sim::StatsAccumulator back(c);
  back.restore(saved, "s.");
  const sim::StatsResult r = acc.result(), b = back.result();
  for (const auto* t : {&r.profiles.at("flux"), &r.pairs.at("flux")})
    for (double e : t->error) EXPECT_TRUE(std::isfinite(e));
  EXPECT_EQ(b.profiles.at("flux").error, r.profiles.at("flux").error);
  EXPECT_EQ(b.pairs.at("flux").error, r.pairs.at("flux").error);
  // The checkpoint of a vibrobox before the flux's error: no heights, phases, walls.
  sim::Checkpoint older;
  for (const auto& [key, values] : saved.real_arrays())
    if (key != "s.heights" && key != "s.phases" && key != "s.wall_offsets" &&
        key != "s.wall_speeds")
      older.put(key, std::span<const double>(values));
  for (const auto& [key, values] : saved.int_arrays())
    older.put(key, std::span<const int64_t>(values));
  try {
    sim::StatsAccumulator(c).restore(older, "s.");
    ADD_FAILURE() << "an older checkpoint restored";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing s.heights"), std::string::npos) << e.what();
  }
}

TEST(BlockAverage, KnownSeries) {
  // Blocks of two: means 1, 2, 3, 4 -> mean 2.5, sd 1.291, error 0.6455.
  const std::vector<double> x = {0, 2, 1, 3, 2, 4, 3, 5};
  const sim::Estimate e = sim::block_estimate(x, 4);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.error, std::sqrt(5.0 / 3.0 / 4.0), 1e-15);
  EXPECT_EQ(sim::block_estimate({1.0}, 4).error, 0.0);  // too short to tell
}

}  // namespace
