// The paper's statistics on real runs, checked against what the physics predicts: mass balance
// in the cell frame, the mirror symmetry of a symmetric drive, Maxwellian equilibrium between
// equal thermal walls, and the second peak of p(Vz) next to a wall. Fixed seeds; tolerances are
// multiples of the errors the statistics module reports (block errors, counts, or the spread of
// the 4 windows used as replicas).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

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

// Mass conservation under the default time sampling: the cell-frame flux vanishes in every bin for
// each moving wall, symmetric or not. Snapshots every T/10 instead see 10 phases of the drive and
// the flux next to the walls comes out 10 to 75 errors from 0 (chi^2 per bin 10 to 2000).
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
    sim::StatsAccumulator acc(config);
    k.subscribe(sim::SamplingRule::time(sim::default_snapshot_dt(drive.period)),
                [&](const sim::Frame& f) { acc.add(f); });
    k.run({960000});
    const sim::StatsResult r = acc.result();
    const sim::Table& flux = r.profiles.at("flux");
    // Each bin within 4 errors, and the 59 together as a chi^2 within 4 of its standard deviations.
    // (The flux's block errors are safe, not small: the bin flux is the time derivative of a
    // bounded sum, so block means anticorrelate; against 16 seeds of ST Sym they are 1.2-1.8 times
    // the spread of the seeds at the walls and about 4 times in the heap.)
    double z2 = 0;
    for (int b = 0; b < flux.cols; ++b) {
      ASSERT_GT(flux.err(kWhole, b), 0.0) << c.law << " " << c.asymmetry << " bin " << b;
      const double z = flux.at(kWhole, b) / flux.err(kWhole, b);
      EXPECT_LT(std::abs(z), 4.0) << c.law << " " << c.asymmetry << " bin " << b;
      z2 += z * z;
    }
    EXPECT_LT(z2 / flux.cols, 1.0 + 4.0 * std::sqrt(2.0 / flux.cols))
        << c.law << " " << c.asymmetry;
  }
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
