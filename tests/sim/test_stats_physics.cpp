// The paper's statistics on real runs, checked against what the physics predicts: mass balance
// in the cell frame, the mirror symmetry of a symmetric drive, Maxwellian equilibrium between
// equal thermal walls, and the second peak of p(Vz) next to a wall. Fixed seeds; tolerances are
// multiples of the errors the statistics module reports (block errors, counts, or the spread of
// the 4 windows used as replicas).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/pdf_range.h"
#include "sim/snapshot_times.h"
#include "sim/stats.h"
#include "tests/test_seed.h"

namespace {

constexpr int kWhole = 4;  // row of the whole run (rows 0-3: the windows)

struct DrivenRun {
  std::unique_ptr<sim::StatsAccumulator> lab, cell;
  sim::StatsResult lab_result, cell_result;
};

// The paper's case, N = 1200, e = 0.8, ST Sym, b = 1, T = 4, sampled uniformly in time.
const DrivenRun& paper_case() {
  static const DrivenRun run = [] {
    DrivenRun r;
    sim::GasParams gas;
    gas.n = 1200;
    gas.e = 0.8;
    gas.seed = test::seed(2);
    sim::DriveParams drive;  // sawtooth, symmetric
    sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
    k.run({200000});  // warm-up
    sim::StatsConfig c;
    c.pdf_z = {2.0, 30.0, 6.0};
    r.lab = std::make_unique<sim::StatsAccumulator>(c);
    c.cell_frame = true;
    r.cell = std::make_unique<sim::StatsAccumulator>(c);
    k.subscribe(sim::SamplingRule::time(1.3), [&](const sim::Frame& f) {
      r.lab->add(f);
      r.cell->add(f);
    });
    k.run({1200000});
    r.lab_result = r.lab->result();
    r.cell_result = r.cell->result();
    return r;
  }();
  return run;
}

double combined(double a, double b) { return std::sqrt(a * a + b * b); }

TEST(StatsPhysics, CellFrameFluxVanishesWhileTheDirectionsDifferAtTheWalls) {
  const sim::StatsResult& cell = paper_case().cell_result;
  const sim::Table& flux = cell.profiles.at("flux");
  // Each bin within 5 errors (59 bins: a Bonferroni-safe bound for block errors from 40 blocks),
  // and the bins together as a chi^2: mean z^2 within 4 standard deviations of 1.
  int checked = 0;
  double z2 = 0;
  for (int c = 0; c < flux.cols; ++c) {
    ASSERT_GT(flux.err(kWhole, c), 0.0) << c;
    const double z = flux.at(kWhole, c) / flux.err(kWhole, c);
    EXPECT_LT(std::abs(z), 5.0) << "bin " << c;
    z2 += z * z;
    ++checked;
  }
  EXPECT_EQ(checked, 59);
  EXPECT_LT(z2 / checked, 1.0 + 4.0 * std::sqrt(2.0 / checked));
  // Lab frame, next to each wall: N+ != N- and T+ != T- by more than 5 errors.
  const sim::StatsResult& lab = paper_case().lab_result;
  for (const char* pair : {"N", "T"}) {
    const sim::Table& plus = lab.profiles.at(std::string(pair) + "_plus");
    const sim::Table& minus = lab.profiles.at(std::string(pair) + "_minus");
    for (int c : {0, 1, 57, 58}) {
      const double d = plus.at(kWhole, c) - minus.at(kWhole, c);
      EXPECT_GT(std::abs(d), 5 * combined(plus.err(kWhole, c), minus.err(kWhole, c)))
          << pair << " bin " << c;
    }
  }
}

TEST(StatsPhysics, SymmetricDriveIsMirrorSymmetric) {
  const sim::StatsResult& r = paper_case().lab_result;
  const auto& tp = r.profiles.at("T_plus");
  const auto& tm = r.profiles.at("T_minus");
  const auto& fp = r.profiles.at("F_plus");
  const auto& fm = r.profiles.at("F_minus");
  const auto& tx = r.profiles.at("Tx");
  const auto& ty = r.profiles.at("Ty");
  const int bins = tp.cols;
  // 177 checks of block errors from 40 blocks: 5 errors is the t39 1.25e-5 point, 2e-3 over them
  // (4 errors, 5% over them, failed seed 16 of 20 at 4.97 errors in the heap's bin 23).
  const double kZ = 5.0;
  for (int c = 0; c < bins; ++c) {
    const int m = bins - 1 - c;  // the bin at L - z
    EXPECT_LT(std::abs(tp.at(kWhole, c) - tm.at(kWhole, m)), kZ * combined(tp.err(kWhole, c), tm.err(kWhole, m))) << c;
    EXPECT_LT(std::abs(fp.at(kWhole, c) + fm.at(kWhole, m)), kZ * combined(fp.err(kWhole, c), fm.err(kWhole, m))) << c;
    EXPECT_LT(std::abs(tx.at(kWhole, c) - ty.at(kWhole, c)), kZ * combined(tx.err(kWhole, c), ty.err(kWhole, c))) << c;
  }
  // p(Vx | z) symmetric: its odd moments vanish within the spread of the 4 windows. The mean over
  // the spread's standard error is a Student t with 3 degrees of freedom, whose tails are heavy:
  // P(|t| > 6) = 0.9%, which over these 16 checks failed 2 seeds of 20 (scripts/seeds.sh);
  // P(|t| > 30) = 8e-5, 0.13% for the 16. A broken symmetry is the same in every window: t huge.
  const sim::PdfTable& vx = r.pdf[1];
  for (int p = 0; p < vx.positions; ++p) {
    for (int power : {1, 3}) {
      double w[4], mean = 0;
      for (int row = 0; row < 4; ++row) {
        double m = 0, total = 0;
        for (int b = 0; b < vx.bins; ++b) {
          m += vx.counts(row, p, b) * std::pow(vx.v[b], power);
          total += vx.counts(row, p, b);
        }
        w[row] = m / total;
        mean += w[row] / 4;
      }
      double var = 0;
      for (double x : w) var += (x - mean) * (x - mean) / 3;
      EXPECT_LT(std::abs(mean), 30 * std::sqrt(var / 4)) << "position " << vx.z[p] << " power " << power;
    }
  }
}

// Mass conservation's check: the cell-frame flux of row `row` against 0 in its errors: z = flux /
// error in each bin, the chi^2 per bin and the largest |z|.
struct FluxCheck {
  double chi2 = 0.0, worst = 0.0;
  int bins = 0;
  // Each bin within 4 errors, the bins together as a chi^2 within 4 of its standard deviations
  // of 1 (above: a bias; 59 bins under time sampling, 52 runs of the four drives gave 0.44 to
  // 1.58, at most 3.8 errors in a bin), and above 0.25 (below: errors that would hide one; the
  // block errors, 2 to 5 times too large in the heap, gave 0.15 to 0.7).
  bool vanishes() const {
    return worst < 4.0 && chi2 < 1.0 + 4.0 * std::sqrt(2.0 / bins) && chi2 > 0.25;
  }
};
FluxCheck flux_check(const sim::Table& flux, int row) {
  FluxCheck c;
  for (int b = 0; b < flux.cols; ++b) {
    const double z = flux.at(row, b) / flux.err(row, b);
    c.chi2 += z * z;
    c.worst = std::max(c.worst, std::abs(z));
    ++c.bins;
  }
  c.chi2 /= c.bins;
  return c;
}
std::ostream& operator<<(std::ostream& os, const FluxCheck& c) {
  return os << "chi^2 per bin " << c.chi2 << " over " << c.bins << " bins, at most " << c.worst
            << " errors";
}

// Mass conservation under the default time sampling: the cell-frame flux vanishes in every bin for
// each moving wall, symmetric or not. Snapshots every T/10 instead see 10 phases of the drive and
// the flux next to the walls comes out 10 to 75 errors from 0 (chi^2 per bin 10 to 2000). The
// flux's errors are those of time sampling (StatsConfig::time_sampling), close to the spread of
// independent runs in the heap as next to the walls (FluxErrorMatchesTheSpreadOfSixSeeds...);
// its block errors were 2 to 3 times that spread in the heap here, and the check blind there
// (chi^2 per bin 0.15 to 0.7).
TEST(StatsPhysics, CellFrameFluxVanishesUnderTheDefaultTimeSampling) {
  struct Case {
    const char* law;
    double asymmetry;
  };
  for (const Case& c : {Case{"sawtooth", 0.5}, Case{"sawtooth", 0.25}, Case{"biparabolic", 0.5},
                        Case{"biparabolic", 0.25}}) {
    sim::GasParams gas;
    gas.n = 1200;
    gas.e = 0.8;
    gas.seed = test::seed(2);
    sim::DriveParams drive;
    drive.law = sim::law_from_name(c.law);
    drive.asymmetry = c.asymmetry;
    sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
    k.run({240000});  // warm-up: the heap formed
    sim::StatsConfig config;
    config.cell_frame = true;
    config.time_sampling = true;
    sim::StatsAccumulator acc(config);
    k.subscribe(sim::SamplingRule::time(sim::default_snapshot_dt(drive.period)),
                [&](const sim::Frame& f) { acc.add(f); });
    k.run({960000});
    const sim::StatsResult r = acc.result();
    const sim::Table& flux = r.profiles.at("flux");
    for (int b = 0; b < flux.cols; ++b)
      ASSERT_GT(flux.err(kWhole, b), 0.0) << c.law << " " << c.asymmetry << " bin " << b;
    const FluxCheck check = flux_check(flux, kWhole);
    EXPECT_TRUE(check.vanishes()) << c.law << " " << c.asymmetry << ": " << check;
  }
}

// Six independent runs of a heap (N = 1200, e = 0.8, ST Sym: the case above), sampled in time,
// cell frame; per run the statistics with the flux's error of time sampling, the same with its
// block error (StatsConfig::time_sampling off, as under collision sampling: the error quoted
// before), and the first again fed frames whose balls in the bulk (bins 10 to 48, z' in
// [10.5, 49.5)) move up faster by kBulkBias. The warm-up is long: after 200 collisions per ball the
// heap's slow wandering has not reached its spread yet, and the runs' Q (flux_error) spread less
// than in a steady heap.
constexpr int kSeeds = 6;
constexpr double kBulkBias = 0.0011;  // V_e; the block error is about 0.0045 n in every bin here
struct SixRuns {
  std::vector<sim::StatsResult> by_time, by_blocks, biased;
};
const SixRuns& six_runs() {
  static const SixRuns runs = [] {
    SixRuns out;
    for (int s = 0; s < kSeeds; ++s) {
      sim::GasParams gas;
      gas.n = 1200;
      gas.e = 0.8;
      gas.seed = test::seed(40 + s);
      const sim::DriveParams drive;  // sawtooth, symmetric
      sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
      k.run({960000});
      sim::StatsConfig c;
      c.cell_frame = true;
      sim::StatsAccumulator by_blocks(c);
      c.time_sampling = true;
      sim::StatsAccumulator by_time(c), biased(c);
      std::vector<sim::Vec3> v;
      auto feed = [&](const sim::Frame& f) {
        by_time.add(f);
        by_blocks.add(f);
        v.assign(f.velocities.begin(), f.velocities.end());
        for (size_t i = 0; i < v.size(); ++i) {
          const double z = f.positions[i].z() - f.wall_offset;
          if (z >= 10.5 && z < 49.5) v[i].z() += kBulkBias;
        }
        sim::Frame g = f;
        g.velocities = v;
        biased.add(g);
      };
      k.subscribe(sim::SamplingRule::time(sim::default_snapshot_dt(drive.period)), feed);
      k.run({480000});
      out.by_time.push_back(by_time.result());
      out.by_blocks.push_back(by_blocks.result());
      out.biased.push_back(biased.result());
    }
    return out;
  }();
  return runs;
}

// sqrt(mean quoted error^2 / mean variance over the runs) of the whole-run flux, over columns
// [lo, hi) and [cols - hi, cols - lo) (a region and its mirror image) of the bins or pairs.
double error_over_spread(const std::vector<sim::StatsResult>& runs, bool pair, int lo, int hi) {
  double e2 = 0.0, var = 0.0;
  const int cols = (pair ? runs[0].pairs : runs[0].profiles).at("flux").cols;
  for (int c = 0; c < cols; ++c) {
    if (!((c >= lo && c < hi) || (c >= cols - hi && c < cols - lo))) continue;
    double mean = 0.0;
    for (const auto& r : runs)
      mean += (pair ? r.pairs : r.profiles).at("flux").at(kWhole, c) / runs.size();
    for (const auto& r : runs) {
      const sim::Table& t = (pair ? r.pairs : r.profiles).at("flux");
      var += std::pow(t.at(kWhole, c) - mean, 2) / (runs.size() - 1);
      e2 += std::pow(t.err(kWhole, c), 2) / runs.size();
    }
  }
  return std::sqrt(e2 / var);
}

// The flux's quoted error against the spread of six independent runs, next to the walls (the 10
// bins on each side) and in the bulk (the 39 between, the heap). The spread of 6 runs is uncertain
// (5 degrees of freedom per bin), and neighbouring bins' fluxes are correlated (the heap moves as
// one): their spreads pooled over a region count as about 5 independent bins (5.4 to 5.6 from 12
// runs), 25 degrees of freedom, with which a right error's ratio is above 1.5 with probability
// 0.8%, under 1 / 1.5 with 0.03%. The pairs' spread in the bulk is mostly that of the heap's Q
// (flux_error), nearly one variable over the 38 pairs: about 10 degrees of freedom, outside
// [1/2, 2] with probability 0.9% (outside [1/1.5, 1.5] 9%). Over 13 sets of six runs
// (VIBROBOX_TEST_SEED 0 to 12) the ratio was 0.84 to 1.29 next to the walls and 0.78 to 1.13 in the
// bulk, the pairs' 0.86 to 1.24 and 0.64 to 1.20; the block error's 1.5 to 2.2 and 3.6 to 5.1 (the
// pairs' 2.5 to 3.7 and 4.4 to 8.2).
TEST(StatsPhysics, FluxErrorMatchesTheSpreadOfSixSeedsInTheBulkAndAtTheWalls) {
  const SixRuns& runs = six_runs();
  for (const bool pair : {false, true}) {
    // One past the middle column: the bulk and its mirror image meet there.
    const int last = pair ? 29 : 30;
    const double walls = error_over_spread(runs.by_time, pair, 0, 10);
    const double bulk = error_over_spread(runs.by_time, pair, 10, last);
    const double bulk_tolerance = pair ? 2.0 : 1.5;
    EXPECT_GT(walls, 1 / 1.5) << "pairs " << pair;
    EXPECT_LT(walls, 1.5) << "pairs " << pair;
    EXPECT_GT(bulk, 1 / bulk_tolerance) << "pairs " << pair;
    EXPECT_LT(bulk, bulk_tolerance) << "pairs " << pair;
    // The block error overstated it in the bulk, where the heap's Q moves little.
    EXPECT_GT(error_over_spread(runs.by_blocks, pair, 10, last), 2.0) << "pairs " << pair;
  }
}

// The flux of the six runs together (their mean, the error of a mean). Mass conservation holds in
// their errors of time sampling; moving the bulk's balls up by kBulkBias, a quarter of the block
// error in each bulk bin (about one error of time sampling of a run, 2.5 of the six together),
// breaks it; the block errors would not see it (0.6 of theirs together). A single run's check
// saw 0.3 block errors in half the runs: the bias moves every bulk bin alike, as the heap's own
// wandering does. Over 13 sets of six runs: the bias 0.22 to 0.27 block errors; chi^2 per bin 0.67 to 1.31
// unbiased, 2.2 to 7.3 biased (the bound 1.74), 0.24 to 0.54 in the block errors.
sim::Table together(const std::vector<sim::StatsResult>& runs) {
  sim::Table out = runs[0].profiles.at("flux");
  for (int c = 0; c < out.cols; ++c) {
    double sum = 0.0, e2 = 0.0;
    for (const auto& r : runs) {
      sum += r.profiles.at("flux").at(kWhole, c);
      e2 += std::pow(r.profiles.at("flux").err(kWhole, c), 2);
    }
    out.value[kWhole * out.cols + c] = sum / runs.size();
    out.error[kWhole * out.cols + c] = std::sqrt(e2) / runs.size();
  }
  return out;
}

TEST(StatsPhysics, ABulkBiasUnderAThirdOfTheBlockErrorFailsMassConservation) {
  const SixRuns& runs = six_runs();
  // The bias injected, in block errors, bin by bin (the flux is linear in the velocities).
  double bias = 0.0;
  for (int s = 0; s < kSeeds; ++s)
    for (int c = 10; c < 49; ++c) {
      const double d = runs.biased[s].profiles.at("flux").at(kWhole, c) -
                       runs.by_time[s].profiles.at("flux").at(kWhole, c);
      EXPECT_NEAR(d, kBulkBias * runs.by_time[s].profiles.at("n").at(kWhole, c), 1e-9) << c;
      bias += d / runs.by_blocks[s].profiles.at("flux").err(kWhole, c) / (kSeeds * 39);
    }
  EXPECT_GT(bias, 0.2);
  EXPECT_LT(bias, 0.3);
  const FluxCheck plain = flux_check(together(runs.by_time), kWhole);
  const FluxCheck biased = flux_check(together(runs.biased), kWhole);
  EXPECT_TRUE(plain.vanishes()) << plain;
  EXPECT_FALSE(biased.vanishes()) << biased;
  // The block errors: the bias within their chi^2 and under 4 of them in every bin.
  std::vector<sim::StatsResult> old = runs.by_blocks;
  for (int s = 0; s < kSeeds; ++s)
    old[s].profiles.at("flux").value = runs.biased[s].profiles.at("flux").value;
  const FluxCheck blind = flux_check(together(old), kWhole);
  EXPECT_LT(blind.worst, 4.0) << blind;
  EXPECT_LT(blind.chi2, 1.0 + 4.0 * std::sqrt(2.0 / blind.bins)) << blind;
}

// Next to a bi-parabolic wall (peak speed 2 V_e) balls leave at up to 4 V_e plus their own speed:
// the default range holds them all (the old ±5 V_e dropped 0.5% of them at z = 2).
TEST(StatsPhysics, DefaultSpeedRangeHoldsTheBallsOffABiparabolicWall) {
  for (double asymmetry : {0.5, 0.25}) {
    sim::GasParams gas;
    gas.n = 1200;
    gas.e = 0.8;
    gas.seed = test::seed(3);
    sim::DriveParams drive;
    drive.law = sim::Law::Biparabolic;
    drive.asymmetry = asymmetry;
    sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
    k.run({120000});
    sim::StatsConfig wide, old;
    wide.pdf_z = old.pdf_z = {2.0, 58.0};
    wide.pdf_vmax = sim::default_pdf_vmax(drive, gas.t_init);
    wide.pdf_bins = sim::default_pdf_bins(wide.pdf_vmax, drive.v_scale());
    old.pdf_vmax = 5.0;
    sim::StatsAccumulator a(wide), b(old);
    k.subscribe(sim::SamplingRule::collisions(120), [&](const sim::Frame& f) {
      a.add(f);
      b.add(f);
    });
    k.run({480000});
    const sim::StatsResult ra = a.result(), rb = b.result();
    for (int p = 0; p < 2; ++p) {
      const sim::PdfTable& vz = ra.pdf[0];
      double seen = 0;
      for (int bin = 0; bin < vz.bins; ++bin) seen += vz.counts(kWhole, p, bin);
      ASSERT_GT(seen, 2e4) << asymmetry;
      EXPECT_LT(vz.overflow_fraction(kWhole, p), 1e-5) << asymmetry << " z = " << vz.z[p];
      EXPECT_GT(rb.pdf[0].overflow_fraction(kWhole, p), 1e-3) << asymmetry << " z = " << vz.z[p];
    }
  }
}

// Counts of the vz pdf at a position over the whole run.
std::vector<double> vz_counts(const sim::StatsResult& r, int position) {
  std::vector<double> c;
  for (int b = 0; b < r.pdf[0].bins; ++b) c.push_back(r.pdf[0].counts(kWhole, position, b));
  return c;
}

// The largest rise, beyond speed v_min, of a count above the lowest count before it (from v_min
// on), in units of its counting error; and where that peak is.
double second_peak_significance(const std::vector<double>& c, const std::vector<double>& v,
                                double v_min, double* where) {
  double best = 0.0, lowest = 1e300;
  for (size_t b = 0; b < c.size(); ++b) {
    if (v[b] < v_min) continue;
    lowest = std::min(lowest, c[b]);
    const double s = (c[b] - lowest) / std::sqrt(std::max(1.0, c[b] + lowest));
    if (s > best) best = s, *where = v[b];
  }
  return best;
}

TEST(StatsPhysics, SecondPeakBeyondTwiceTheWallSpeedNextToTheWallOnly) {
  const sim::StatsResult& r = paper_case().lab_result;
  ASSERT_DOUBLE_EQ(r.pdf[0].z[0], 2.0);  // the raw bin z' in [1.5, 2.5]
  ASSERT_DOUBLE_EQ(r.pdf[0].z[1], 30.0);
  double where = 0;
  const double wall = second_peak_significance(vz_counts(r, 0), r.pdf[0].v, 1.5, &where);
  EXPECT_GT(wall, 3.0);
  EXPECT_GT(where, 2.0);  // balls leaving the wall that moves at V_e = 1 go at 2 V_e and more
  const double centre = second_peak_significance(vz_counts(r, 1), r.pdf[0].v, 1.5, &where);
  EXPECT_LT(centre, 3.0);
}

// e = 1 between two thermal walls at the same T, dilute: T+ = T- = T everywhere, pdfs Gaussian.
TEST(StatsPhysics, EqualThermalWallsGiveEquilibrium) {
  const double T = 1.0;
  sim::GasParams gas;
  gas.n = 200;
  gas.e = 1.0;
  gas.seed = test::seed(9);
  sim::DriveParams drive;
  drive.law = sim::Law::Thermal;
  drive.t_lower = drive.t_upper = T;
  sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
  k.run({sim::StopRule{UINT64_MAX, 300.0}});
  sim::StatsConfig c;
  c.bins = 10;  // wide bins: enough samples in each
  c.pdf_z = {15.0, 30.0, 45.0};
  sim::StatsAccumulator acc(c);
  k.subscribe(sim::SamplingRule::time(4.0), [&](const sim::Frame& f) { acc.add(f); });
  k.run({sim::StopRule{UINT64_MAX, 12000.0}});
  const sim::StatsResult r = acc.result();
  for (const char* name : {"T_plus", "T_minus", "Tx", "Ty"}) {
    const sim::Table& t = r.profiles.at(name);
    for (int b = 0; b < t.cols; ++b) {
      EXPECT_LT(std::abs(t.at(kWhole, b) - T), 4 * t.err(kWhole, b)) << name << " bin " << b;
      EXPECT_LT(t.err(kWhole, b), 0.1 * T) << name << " bin " << b;
    }
  }
  // Gaussian: the fraction of |v| < sqrt(T) is erf(1/sqrt 2) = 0.6827, of |v| < 2 sqrt(T)
  // 0.9545, for each component; the 4 windows give the error.
  for (int comp = 0; comp < 3; ++comp) {
    const sim::PdfTable& p = r.pdf[comp];
    for (double width : {1.0, 2.0}) {
      const double expected = std::erf(width / std::sqrt(2.0));
      double w[4], mean = 0;
      for (int row = 0; row < 4; ++row) {
        double in = 0, total = 0;
        for (int pos = 0; pos < p.positions; ++pos)
          for (int b = 0; b < p.bins; ++b) {
            total += p.counts(row, pos, b);
            if (std::abs(p.v[b]) < width * std::sqrt(T)) in += p.counts(row, pos, b);
          }
        w[row] = in / total;
        mean += w[row] / 4;
      }
      double var = 0;
      for (double x : w) var += (x - mean) * (x - mean) / 3;
      EXPECT_LT(std::abs(mean - expected), 6 * std::sqrt(var / 4) + 0.005)
          << "component " << comp << " width " << width;
    }
  }
}

}  // namespace
