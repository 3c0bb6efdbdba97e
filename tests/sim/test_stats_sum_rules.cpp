// Sum rules of the statistics (sim/stats.h), from short real runs of every wall law, smooth and
// rough, in the lab and the cell frame. By PHYSICS.md's definitions, with m = 1 and the sums of
// one bin over m snapshots (vz in the frame the run asks for):
//   N+- = #(+-) / m, P+- = sum_(+-) vz^2 / m, T+- = P+- / N+-, Tz = sum vz^2 / #, n = # / m,
// so that N+ T+ + N- T- = P+ + P- = n Tz exactly in real numbers, N+ + N- = n (no ball has vz = 0
// exactly), F+ + F- = n <Vz> = flux, 3 T_tr = Tx + Ty + Tz; and for rough gases, with the spin
// energies I w^2 split the same way, N+ T_rot+ + N- T_rot- = n T_rot, 3 T_rot = the axes' sum and
// R T_tr = T_rot. Every window row, every bin, the pairs of bins and the phase profiles. And n Tz,
// n T_rot and n Tx of the whole run equal the test's own sums over the frames it was fed.
// Tolerance: each side is a sum of at most K positive terms (the snapshots fed to the table x the
// balls) in another order, so the two differ by at most K u of their size (u = 2^-53, the bound of
// recursive summation): K = 100 x 90 for the profiles and pairs (1e-12), and the phase frames x 90
// for the phase profiles, which are fed every period / 37 of the whole run. Signed sums (the
// fluxes) are compared relative to the sum of |vz|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

constexpr double kUnit = 0x1p-53;  // unit round-off
constexpr int kBins = 12, kSnapshots = 100;

struct Case {
  sim::Law law;
  bool rough, cell;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return sim::law_name(info.param.law) + (info.param.rough ? "_rough" : "_smooth") +
         (info.param.cell ? "_cell" : "_lab");
}

// What the test sums itself over the frames of the whole run, per bin: count, sum of vz^2 (the
// run's frame), sum of vx^2, sum of I w^2, sum of |vz|, and the balls with vz = 0 exactly.
struct Reference {
  std::vector<double> count, vz2, vx2, w2, abs_vz, zero;
  int frames = 0;
};

class StatsSumRules : public testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case p = GetParam();
    sim::GasParams gas;
    gas.box = Vec3(8.0, 7.0, 21.0);  // not the default cell
    gas.n = 90;
    gas.e = 0.85;
    gas.seed = 17;
    gas.t_init = 1.6;
    if (p.rough) gas.rough = {0.4, 0.3, 0.2, 0.1};  // beta, q, beta_wall, beta_side
    sim::DriveParams d;
    d.law = p.law;
    d.amplitude = 1.5, d.period = 3.0, d.asymmetry = 0.3;  // V_e = 2
    d.e_wall = 0.9;
    d.t_lower = 0.7, d.t_upper = 1.9;
    sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
    config.height = gas.box.z();
    config.bins = kBins;
    config.windows = 4;
    config.blocks = 5;
    config.cell_frame = p.cell;
    config.phase_bins = 6;
    config.inertia = p.rough ? gas.rough.inertia() : 0.0;
    acc = std::make_unique<sim::StatsAccumulator>(config);
    k.run({1500});  // away from the start
    ref = {std::vector<double>(kBins, 0.0), std::vector<double>(kBins, 0.0), std::vector<double>(kBins, 0.0),
           std::vector<double>(kBins, 0.0), std::vector<double>(kBins, 0.0), std::vector<double>(kBins, 0.0)};
    const double width = (config.height - 1.0) / kBins, inertia = config.inertia;
    auto limited = sim::SamplingRule::collisions(9);
    limited.limit = kSnapshots;
    k.subscribe(limited, [&, width, inertia](const sim::Frame& f) {
      acc->add(f);
      ++ref.frames;
      for (size_t i = 0; i < f.positions.size(); ++i) {
        const int b = std::clamp(static_cast<int>(std::floor((f.positions[i].z() - f.wall_offset - 0.5) / width)),
                                 0, kBins - 1);
        const double vz = f.velocities[i].z() - (GetParam().cell ? f.wall_speed : 0.0);
        ref.count[b] += 1.0, ref.vz2[b] += vz * vz, ref.vx2[b] += f.velocities[i].x() * f.velocities[i].x();
        ref.abs_vz[b] += std::abs(vz), ref.zero[b] += vz == 0.0;
        if (inertia > 0.0) ref.w2[b] += inertia * f.angular_velocities[i].squaredNorm();
      }
    });
    k.subscribe(sim::SamplingRule::time(d.period / 37.0), [&](const sim::Frame& f) {
      acc->add_phase(f);
      ++phase_frames;
    });
    k.run({9 * kSnapshots + 5});  // past the last frame's collision
    ASSERT_EQ(ref.frames, kSnapshots);
    result = acc->result();
  }

  sim::StatsConfig config;
  std::unique_ptr<sim::StatsAccumulator> acc;
  Reference ref;
  sim::StatsResult result;
  int phase_frames = 0;
  // The relative bound K u on the reordering of K terms (at least 1e-12).
  double rel(int frames) const { return std::max(1e-12, frames * 90.0 * kUnit); }
};

// a == b to rel of scale (scale: the size of the terms summed).
struct Close {
  double rel;
  void operator()(double a, double b, double scale, const std::string& what) const {
    EXPECT_NEAR(a, b, rel * std::max(scale, 1e-300)) << what;
  }
};

// A + or - part of a product N T: 0 where the part is empty (T undefined there).
double part(double n, double t) { return n > 0.0 ? n * t : 0.0; }

// The identities between the columns of one table set, at every row and column where n > 0.
void check_tables(const std::map<std::string, sim::Table>& t, bool rough, const std::string& where, double rel) {
  const Close expect_close{rel};
  const sim::Table& n = t.at("n");
  for (int r = 0; r < n.rows; ++r)
    for (int c = 0; c < n.cols; ++c) {
      const double count = n.at(r, c);
      if (!(count > 0.0)) continue;
      auto v = [&](const char* name) { return t.at(name).at(r, c); };
      const std::string at = where + " row " + std::to_string(r) + " col " + std::to_string(c);
      const double ntz = count * v("Tz");
      expect_close(v("N_plus") + v("N_minus"), count, count, at + ": N+ + N- = n");
      expect_close(part(v("N_plus"), v("T_plus")) + part(v("N_minus"), v("T_minus")), ntz, ntz,
                   at + ": N+ T+ + N- T- = n Tz");
      expect_close(v("P_plus") + v("P_minus"), ntz, ntz, at + ": P+ + P- = n Tz");
      const double f_scale = std::abs(v("F_plus")) + std::abs(v("F_minus"));
      expect_close(v("F_plus") + v("F_minus"), count * v("Vz_mean"), f_scale, at + ": F+ + F- = n <Vz>");
      expect_close(v("F_plus") + v("F_minus"), v("flux"), f_scale, at + ": F+ + F- = flux");
      const double sum_t = v("Tx") + v("Ty") + v("Tz");
      if (t.count("T_tr")) expect_close(3.0 * v("T_tr"), sum_t, sum_t, at + ": 3 T_tr = Tx + Ty + Tz");
      if (!rough) continue;
      const double ntr = count * v("T_rot");
      expect_close(part(v("N_plus"), v("T_rot_plus")) + part(v("N_minus"), v("T_rot_minus")), ntr, ntr,
                   at + ": N+ T_rot+ + N- T_rot- = n T_rot");
      expect_close(v("Trot_x") + v("Trot_y") + v("Trot_z"), 3.0 * v("T_rot"), 3.0 * v("T_rot"),
                   at + ": 3 T_rot = Trot_x + Trot_y + Trot_z");
      expect_close(v("R") * v("T_tr"), v("T_rot"), v("T_rot"), at + ": R T_tr = T_rot");
    }
}

TEST_P(StatsSumRules, PlusAndMinusPartsAddUpToTheWholeInEveryBinPairAndPhase) {
  check_tables(result.profiles, GetParam().rough, "profiles", rel(ref.frames));
  check_tables(result.pairs, GetParam().rough, "pairs", rel(ref.frames));
  check_tables(result.phase_profiles, GetParam().rough, "phase", rel(phase_frames));
}

// Every ball is in one bin of every snapshot: the densities of a row sum to N, in each window,
// the whole run and each phase bin (the run's 9 x 100 collisions span many periods, so that every
// phase bin has snapshots).
TEST_P(StatsSumRules, TheDensitiesOfEveryRowSumToTheNumberOfBallsInEveryWindowAndPhase) {
  for (const auto* table : {&result.profiles.at("n"), &result.phase_profiles.at("n")}) {
    ASSERT_GT(table->rows, 1);
    for (int r = 0; r < table->rows; ++r) {
      double sum = 0.0;
      for (int c = 0; c < table->cols; ++c) sum += table->at(r, c);
      EXPECT_NEAR(sum, 90.0, 90.0 * rel(std::max(ref.frames, phase_frames))) << "row " << r;
    }
  }
}

TEST_P(StatsSumRules, WholeRunTotalsEqualTheSumsOverTheFramesInTheRunsFrame) {
  const Close expect_close{rel(ref.frames)};
  const int whole = config.windows;
  const double m = ref.frames;
  auto v = [&](const char* name, int c) { return result.profiles.at(name).at(whole, c); };
  int seen = 0;
  for (int c = 0; c < kBins; ++c) {
    ASSERT_EQ(ref.zero[c], 0.0) << "a ball with vz = 0 exactly: N+ + N- = n would not hold";
    if (ref.count[c] == 0.0) continue;
    ++seen;
    const std::string at = "bin " + std::to_string(c);
    expect_close(v("n", c), ref.count[c] / m, ref.count[c] / m, at + ": n");
    expect_close(v("P_plus", c) + v("P_minus", c), ref.vz2[c] / m, ref.vz2[c] / m, at + ": P+ + P-");
    expect_close(part(v("N_plus", c), v("T_plus", c)) + part(v("N_minus", c), v("T_minus", c)),
                 ref.vz2[c] / m, ref.vz2[c] / m, at + ": N+ T+ + N- T-");
    expect_close(v("n", c) * v("Tx", c), ref.vx2[c] / m, ref.vx2[c] / m, at + ": n Tx");
    expect_close(v("F_plus", c) - v("F_minus", c), ref.abs_vz[c] / m, ref.abs_vz[c] / m, at + ": F+ - F- = sum |vz|");
    if (!GetParam().rough) continue;
    expect_close(3.0 * v("n", c) * v("T_rot", c), ref.w2[c] / m, ref.w2[c] / m, at + ": 3 n T_rot");
    expect_close(3.0 * (part(v("N_plus", c), v("T_rot_plus", c)) + part(v("N_minus", c), v("T_rot_minus", c))),
                 ref.w2[c] / m, ref.w2[c] / m, at + ": 3 (N+ T_rot+ + N- T_rot-)");
  }
  EXPECT_GE(seen, kBins / 2);  // the gas spread over the cell
}

std::vector<Case> every_case() {
  std::vector<Case> out;
  for (sim::Law law : {sim::Law::Sawtooth, sim::Law::Biparabolic, sim::Law::Sine, sim::Law::Thermal, sim::Law::Static})
    for (bool rough : {false, true})
      for (bool cell : {false, true}) out.push_back({law, rough, cell});
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryLawSmoothAndRoughLabAndCell, StatsSumRules, testing::ValuesIn(every_case()), case_name);

}  // namespace
