// The steady verdict's maths on hand-made inputs with known answers (sim/convergence.h), and on
// hand-made snapshots through the statistics accumulator: a steady series and a drifting one.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sim/convergence.h"
#include "sim/stats.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Convergence, TermWindowsAddThePhasePartsVarianceOverTheWindowsSamples) {
  // raw = residual + phase part. The windows' means are raw's; tau comes from the residual alone,
  // so the same residual with and without a phase part differ in error^2 by var(phase part) / n
  // exactly: here +a, -a alternating in window j (variance a^2), windows of 60, 90 and 150.
  std::mt19937_64 g(7);
  std::normal_distribution<double> normal;
  const std::vector<int> starts = {0, 60, 150, 300};
  const double a[3] = {0.5, 2.0, 3.0};
  std::vector<double> residual(300), raw(300);
  for (int k = 0; k < 300; ++k) {
    residual[k] = 10.0 + normal(g);
    const int j = k < 60 ? 0 : k < 150 ? 1 : 2;
    raw[k] = residual[k] + (k % 2 == 0 ? a[j] : -a[j]);
  }
  const sim::ConvergenceCriteria c;
  const sim::TermWindows plain = sim::term_windows(residual, residual, starts, c);
  const sim::TermWindows phased = sim::term_windows(raw, residual, starts, c);
  ASSERT_EQ(phased.error.size(), 3u);
  EXPECT_EQ(phased.tau, plain.tau);
  for (int j = 0; j < 3; ++j) {
    const int n = starts[j + 1] - starts[j];
    double mean = 0.0;
    for (int k = starts[j]; k < starts[j + 1]; ++k) mean += raw[k];
    EXPECT_NEAR(phased.mean[j], mean / n, 1e-12) << j;
    EXPECT_NEAR(phased.error[j] * phased.error[j] - plain.error[j] * plain.error[j], a[j] * a[j] / n, 1e-12) << j;
    // The residual's part alone: its variance x 2 tau / n.
    double var = 0.0, m = 0.0;
    for (int k = starts[j]; k < starts[j + 1]; ++k) m += residual[k] / n;
    for (int k = starts[j]; k < starts[j + 1]; ++k) var += (residual[k] - m) * (residual[k] - m) / n;
    EXPECT_NEAR(plain.error[j] * plain.error[j], var * 2.0 * plain.tau / n, 1e-12) << j;
    EXPECT_EQ(phased.effective[j], plain.effective[j]) << j;
  }
}

TEST(Convergence, WindowChi2AboutTheWeightedMean) {
  // Equal errors: about the plain mean 2.5, (1.5^2 + 0.5^2) x 2 = 5.
  EXPECT_DOUBLE_EQ(
      sim::window_chi2(std::vector<double>{1, 2, 3, 4}, std::vector<double>{1, 1, 1, 1}), 5.0);
  // Two windows: (x1 - x2)^2 / (s1^2 + s2^2) whatever the weights, 9 / 5.
  EXPECT_NEAR(sim::window_chi2(std::vector<double>{0, 3}, std::vector<double>{1, 2}), 1.8, 1e-15);
  // Weighted, not plain: errors 1, 1, 3 about (0 + 0 + 9/9) / (2 + 1/9) = 9/19.
  const double m = 9.0 / 19.0;
  EXPECT_NEAR(sim::window_chi2(std::vector<double>{0, 0, 9}, std::vector<double>{1, 1, 3}),
              2 * m * m + (9 - m) * (9 - m) / 9, 1e-14);
  // Undefined: a zero or NaN error, a NaN mean, a single window.
  EXPECT_TRUE(std::isnan(sim::window_chi2(std::vector<double>{1, 2}, std::vector<double>{1, 0})));
  EXPECT_TRUE(
      std::isnan(sim::window_chi2(std::vector<double>{1, kNaN}, std::vector<double>{1, 1})));
  EXPECT_TRUE(std::isnan(sim::window_chi2(std::vector<double>{1}, std::vector<double>{1})));
}

TEST(Convergence, WindowTrendIsTheSlopeOverItsError) {
  // Slope 1 over t = 0..3, S = sum (t - 1.5)^2 = 5: z^2 = 1 x 5; a constant added changes nothing.
  EXPECT_NEAR(sim::window_trend(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 1, 1, 1}),
              5.0, 1e-14);
  EXPECT_NEAR(sim::window_trend(std::vector<double>{7, 8, 9, 10}, std::vector<double>{1, 1, 1, 1}),
              5.0, 1e-14);
  // A rise and fall has no trend, though its windows disagree.
  EXPECT_NEAR(sim::window_trend(std::vector<double>{0, 3, 3, 0}, std::vector<double>{1, 1, 1, 1}),
              0.0, 1e-14);
  EXPECT_GT(sim::window_chi2(std::vector<double>{0, 3, 3, 0}, std::vector<double>{1, 1, 1, 1}),
            8.9);
  // Two windows: the trend is the chi^2, 4 / 5.
  EXPECT_NEAR(sim::window_trend(std::vector<double>{0, 2}, std::vector<double>{1, 2}), 0.8, 1e-14);
  // The same drift spread over 3 degrees in the chi^2, in 1 in the trend: 5 / 3 against 5.
  EXPECT_TRUE(std::isnan(sim::window_trend(std::vector<double>{0, 1}, std::vector<double>{0, 1})));
}

TEST(Convergence, RmsPerDegreeOfFreedomLeavesUndefinedTermsOut) {
  EXPECT_DOUBLE_EQ(sim::rms_per_dof(std::vector<double>{3, 3, kNaN}, 3), 1.0);
  EXPECT_DOUBLE_EQ(sim::rms_per_dof(std::vector<double>{12}, 3), 2.0);
  EXPECT_DOUBLE_EQ(sim::rms_per_dof(std::vector<double>{1, 7}, 1), 2.0);
  EXPECT_TRUE(std::isnan(sim::rms_per_dof(std::vector<double>{kNaN}, 3)));
  EXPECT_TRUE(std::isnan(sim::rms_per_dof({}, 3)));
}

TEST(Convergence, QuantileByNearestRankAndEffectiveSamplesOfTheWorstWindow) {
  const std::vector<double> x = {5, 1, 4, 2, 3, 10, 9, 8, 7, 6};
  EXPECT_EQ(sim::quantile(x, 0.1), 1.0);   // rank 1
  EXPECT_EQ(sim::quantile(x, 0.11), 2.0);  // rank 2
  EXPECT_EQ(sim::quantile(x, 0.5), 5.0);
  EXPECT_EQ(sim::quantile(x, 1.0), 10.0);
  EXPECT_EQ(sim::quantile(x, 0.0), 1.0);  // at least rank 1
  EXPECT_TRUE(std::isnan(sim::quantile({}, 0.5)));
  // Per window the quantile, then the smallest window; a window without series has none.
  EXPECT_EQ(sim::effective_samples({{100, 200, 300}, {50, 60}}, 0.5), 50.0);
  EXPECT_EQ(sim::effective_samples({{100, 200, 300}, {500, 600}}, 0.5), 200.0);
  EXPECT_EQ(sim::effective_samples({{100}, {}}, 0.5), 0.0);
  EXPECT_EQ(sim::effective_samples({}, 0.5), 0.0);
}

TEST(Convergence, Chi2UpperOnePercentPoint) {
  // Tables of chi^2 (Abramowitz & Stegun 26.8): the 99% points for 1, 2, 5, 10, 30 degrees.
  const std::pair<int, double> table[] = {
      {1, 6.634897}, {2, 9.210340}, {5, 15.086272}, {10, 23.209251}, {30, 50.892181}};
  for (const auto& [k, q] : table) EXPECT_NEAR(sim::chi2_upper_1pc(k) / q, 1.0, 0.01) << k;
  // The 99.9% points (the same tables) for 10, 30 and 60 degrees, as trend_limit takes them.
  const std::pair<int, double> tail[] = {{10, 29.588}, {30, 59.703}, {60, 99.607}};
  for (const auto& [k, q] : tail) EXPECT_NEAR(sim::chi2_upper(k, 3.0902323061678132) / q, 1.0, 0.01) << k;
}

TEST(Convergence, TheTrendLimitTightensWithTheBinsDownToItsShare) {
  // 10 bins: a steady trend passes sqrt(29.59 / 10) = 1.72 in 0.1% of runs, over 1.5: 1.5.
  EXPECT_DOUBLE_EQ(sim::trend_limit(10, 1.5, 0.9), 1.5);
  // 60 bins: sqrt(99.61 / 60) = 1.288, under 0.9 x 1.5: 1.35.
  EXPECT_DOUBLE_EQ(sim::trend_limit(60, 1.5, 0.9), 1.35);
  // 30 bins: sqrt(59.70 / 30) = 1.411, between.
  EXPECT_NEAR(sim::trend_limit(30, 1.5, 0.9), std::sqrt(59.703 / 30), 0.01);
  // The threshold of run.until_converged moves both ends: at 1.2, 1.288 is over it (1.2); at 2,
  // 1.288 is under 0.9 x 2 = 1.8 (1.8); at 1.4 with a share of 0.8, between (1.288).
  EXPECT_DOUBLE_EQ(sim::trend_limit(60, 1.2, 0.9), 1.2);
  EXPECT_DOUBLE_EQ(sim::trend_limit(60, 2.0, 0.9), 1.8);
  EXPECT_DOUBLE_EQ(sim::trend_limit(60, 1.4, 0.8), std::sqrt(sim::chi2_upper(60, 3.0902323061678132) / 60));
  EXPECT_NEAR(sim::trend_limit(60, 1.4, 0.8), std::sqrt(99.607 / 60), 0.01);
  EXPECT_DOUBLE_EQ(sim::trend_limit(0, 1.5, 0.9), 1.5);
}

TEST(Convergence, CheckLengthsAndWhatPasses) {
  sim::ConvergenceCriteria c;  // 3 checks, 10% apart
  EXPECT_EQ(sim::check_lengths(1000, c), (std::vector<int64_t>{1000, 900, 800}));
  EXPECT_EQ(sim::check_lengths(10, c), (std::vector<int64_t>{10, 9, 8}));
  EXPECT_EQ(sim::check_lengths(2, c),
            (std::vector<int64_t>{2}));  // 1.8 rounds to 2: no shorter one
  EXPECT_TRUE(sim::check_lengths(1, c).empty());
  sim::ConvergenceCheck k;
  k.number = 1.0, k.effective_samples = c.min_effective_samples,
  k.collisions_per_ball = c.min_collisions_per_ball;
  EXPECT_TRUE(k.passes(c));  // the minima are enough
  k.number = c.threshold;
  EXPECT_FALSE(k.passes(c));  // the number must be below the threshold
  k.number = kNaN;
  EXPECT_FALSE(k.passes(c));
  k.number = 1.0, k.effective_samples = c.min_effective_samples - 1;
  EXPECT_FALSE(k.passes(c));
  k.effective_samples = c.min_effective_samples,
  k.collisions_per_ball = c.min_collisions_per_ball - 0.1;
  EXPECT_FALSE(k.passes(c));
}

// Snapshots of a gas in a 10-bin cell with uniform positions and Gaussian velocities whose
// vz variance grows by `heating` over the first `until` of `planned` snapshots (0: steady),
// `collisions` ball-ball collisions apart; fed a few at a time.
class Gas {
 public:
  Gas(int planned, double heating, uint64_t seed, uint64_t collisions = 30, double until = 1.0)
      : planned_(planned),
        heating_(heating),
        until_(until),
        collisions_(collisions),
        g_(seed),
        acc_(config()) {}
  static sim::StatsConfig config() {
    sim::StatsConfig c;
    c.height = 11.0;
    c.bins = 10;
    c.pdf_z = {};
    return c;
  }
  void feed(int snapshots) {
    std::uniform_real_distribution<double> z(0.5, 10.5);
    std::normal_distribution<double> normal;
    std::vector<sim::Vec3> r(300), v(300);
    for (int j = 0; j < snapshots; ++j, ++done_) {
      const double sd = std::sqrt((1.0 + heating_ * std::min(1.0, done_ / (until_ * planned_))) *
                                  (1.0 + swing * std::sin(2 * M_PI * done_ / period)));
      for (size_t i = 0; i < r.size(); ++i) {
        r[i] = sim::Vec3(1, 1, z(g_));
        v[i] = sim::Vec3(normal(g_), normal(g_), sd * normal(g_));
      }
      sim::Frame f;
      f.time = 0.5 * done_;
      f.collisions = collisions_ * done_;
      f.positions = r;
      f.velocities = v;
      acc_.add(f);
    }
  }
  const sim::StatsAccumulator& stats() const { return acc_; }
  double swing = 0.0, period = 1.0;  // a modulation of the vz variance, of this period (snapshots)

 private:
  int planned_, done_ = 0;
  double heating_, until_;
  uint64_t collisions_;
  std::mt19937_64 g_;
  sim::StatsAccumulator acc_;
};

Gas gas(int snapshots, double heating, uint64_t seed, uint64_t collisions = 30) {
  Gas g(snapshots, heating, seed, collisions);
  g.feed(snapshots);
  return g;
}

TEST(Convergence, IndependentSnapshotsOfASteadyGasAreSteady) {
  const sim::ConvergenceCriteria c;
  const Gas g = gas(4000, 0.0, 11);
  const sim::StatsAccumulator& acc = g.stats();
  const sim::ConvergenceCheck k = acc.check(4000, c);
  // 30 terms of about 1 each, with errors from 16 to 31 blocks: about 1.05; the largest of six.
  EXPECT_LT(k.number, 1.3);
  EXPECT_GT(k.number, 0.8);
  EXPECT_EQ(k.terms, 30);
  // Independent snapshots: every one counts (1000 per window), within the errors' scatter.
  EXPECT_GT(k.effective_samples, 500.0);
  EXPECT_LE(k.effective_samples, 1000.0);
  EXPECT_DOUBLE_EQ(k.collisions_per_ball, 30.0 * 3999 / 300);
  const sim::SteadyVerdict v = acc.verdict(c);
  EXPECT_TRUE(v.steady) << sim::describe(v, c);
  EXPECT_EQ(v.held, 3);
  EXPECT_EQ(acc.result().verdict.steady, true);
  EXPECT_EQ(acc.result().convergence, v.whole.number);
}

TEST(Convergence, AGasHeatedByTenPercentIsNotSteady) {
  // T of every bin rises by 10% over the run: 2.5% a window against errors of about 1%.
  const sim::ConvergenceCriteria c;
  const Gas g = gas(4000, 0.1, 11);
  const sim::StatsAccumulator& acc = g.stats();
  const sim::ConvergenceCheck k = acc.check(4000, c);
  EXPECT_GT(k.number, 2.0);
  EXPECT_NE(k.worst.find("trend of T_"), std::string::npos) << k.worst;
  EXPECT_FALSE(acc.verdict(c).steady);
}

TEST(Convergence, ADriftOfTheFirstWindowsShowsThoughTheLastTwoAgree) {
  // Heated by 10% over the first half, steady after: windows 3 and 4 alike, 1 and 2 cooler.
  const sim::ConvergenceCriteria c;
  Gas g(4000, 0.1, 11, 30, 0.5);
  g.feed(4000);
  const sim::ConvergenceCheck k = g.stats().check(4000, c);
  EXPECT_GT(k.number, 2.0) << k.worst;
  EXPECT_FALSE(g.stats().verdict(c).steady);
  // The last two windows alone (the number before) would not see it: their T agree.
  const sim::StatsResult r = g.stats().result();
  const sim::Table& t = r.profiles.at("T_plus");
  double z2 = 0;
  for (int b = 0; b < t.cols; ++b)
    z2 += std::pow(t.at(3, b) - t.at(2, b), 2) /
          (std::pow(t.err(3, b), 2) + std::pow(t.err(2, b), 2));
  EXPECT_LT(std::sqrt(z2 / t.cols), 1.5);
}

TEST(Convergence, ASlowModulationIsNotCountedAsIndependentSamples) {
  // T swings by 30% with a period of 250 snapshots, 4 periods a window: the window means agree,
  // but within a window the snapshots are correlated over lengths the blocks cannot resolve.
  const sim::ConvergenceCriteria c;
  Gas g(4000, 0.0, 11);
  g.swing = 0.3, g.period = 250;
  g.feed(4000);
  const sim::ConvergenceCheck k = g.stats().check(4000, c);
  EXPECT_LT(k.number, c.threshold);
  EXPECT_LT(k.effective_samples, c.min_effective_samples);
  EXPECT_FALSE(g.stats().verdict(c).steady);
}

TEST(Convergence, TooFewSnapshotsOrCollisionsPerBallAreNotSteady) {
  const sim::ConvergenceCriteria c;
  // 200 independent snapshots: 50 a window, fewer than the 100 effective samples asked.
  const sim::SteadyVerdict few = gas(200, 0.0, 11).stats().verdict(c);
  EXPECT_FALSE(few.steady);
  EXPECT_LT(few.whole.effective_samples, c.min_effective_samples);
  // Enough snapshots, but 2 collisions per ball between snapshots... 4000 x 1 / 300 = 13 per ball.
  const sim::SteadyVerdict quick = gas(4000, 0.0, 11, 1).stats().verdict(c);
  EXPECT_FALSE(quick.steady);
  EXPECT_NEAR(quick.whole.collisions_per_ball, 3999.0 / 300, 1e-12);
  EXPECT_EQ(quick.held, 0);
}

TEST(Convergence, TheVerdictMustHoldAtEveryCheck) {
  // The number fluctuates with the length; a threshold that the whole run passes and the 90%
  // check does not: not steady. Above all three: steady.
  sim::ConvergenceCriteria c;
  const Gas g = gas(4000, 0.0, 12);
  const sim::StatsAccumulator& acc = g.stats();
  const double whole = acc.check(4000, c).number, shorter = acc.check(3600, c).number;
  ASSERT_LT(whole, shorter);  // so with this seed
  c.threshold = shorter;
  const sim::SteadyVerdict v = acc.verdict(c);
  EXPECT_FALSE(v.steady);
  EXPECT_EQ(v.held, 1);
  EXPECT_EQ(v.whole.number, whole);
  c.threshold = std::max({whole, shorter, acc.check(3200, c).number}) + 1e-9;
  EXPECT_TRUE(acc.verdict(c).steady);
  EXPECT_EQ(acc.verdict(c).held, 3);
}

TEST(Convergence, WatchJudgesWhenTheSnapshotsGrewAndAgreesWithTheVerdict) {
  // A strict threshold, so that the steady gas's number (about 1) fails it at some lengths: the
  // watch is seen judging more than once.
  sim::ConvergenceCriteria c;
  c.threshold = 1.1;
  Gas g(4000, 0.0, 11);
  g.feed(100);
  sim::ConvergenceWatch watch(g.stats(), c, 0.1);
  // Fed one snapshot at a time: judged only where the count passes a power of 1.1, not before
  // the shortest check has 100 snapshots per window (at 500 snapshots), and, after a verdict
  // too short by its suggested length, not before 90% of it (skip_until).
  std::vector<int64_t> judged, skip;
  std::vector<int64_t> skip_at(4001, 0);  // the watch's skip_until after snapshot m (a checkpoint's)
  int64_t stop = 0;
  for (int m = 101; m <= 4000 && !stop; ++m) {
    g.feed(1);
    const bool steady = watch.steady();
    skip_at[m] = watch.skip_until();
    if (watch.last().whole.samples == m) {
      judged.push_back(m);
      skip.push_back(watch.skip_until());
      EXPECT_EQ(steady, g.stats().verdict(c).steady) << m;
      sim::SteadyVerdict samples_only = watch.last();
      samples_only.failed_number = NAN;
      const double suggested = sim::suggested_length(samples_only, c);
      if (!steady && suggested > watch.last().whole.collisions_per_ball)
        EXPECT_EQ(watch.skip_until(), static_cast<int64_t>(0.9 * m * suggested / watch.last().whole.collisions_per_ball));
    }
    if (steady) stop = m;
  }
  ASSERT_GE(judged.size(), 2u);
  EXPECT_GE(judged.front(), 500);
  for (size_t j = 1; j < judged.size(); ++j) {
    EXPECT_GE(judged[j], std::max<double>(1.1 * judged[j - 1] - 2, skip[j - 1])) << judged[j];
    EXPECT_LE(judged[j], 1.1 * std::max<double>(judged[j - 1], skip[j - 1]) + 2) << judged[j];
  }
  // It stops at the first point judged steady: a steady gas of 300 balls, 0.1 collisions per
  // ball a snapshot, needs 625 snapshots for the collisions per ball (50) of the shortest check.
  ASSERT_GT(stop, 0);
  EXPECT_EQ(stop, judged.back());
  EXPECT_GE(stop, 625);
  // A watch made now takes the snapshots so far as the chunk before: nothing judged yet.
  sim::ConvergenceWatch late(g.stats(), c, 0.1);
  EXPECT_FALSE(late.steady());
  EXPECT_EQ(late.last().whole.samples, 0);
  // So a run resumed from a checkpoint before the stop stops where the uninterrupted one did,
  // also where the verdict already held between two points of the grid (a watch judging at
  // once would stop there).
  Gas probe(4000, 0.0, 11);
  probe.feed(static_cast<int>(judged[judged.size() - 2]));
  int64_t early = 0;
  for (int64_t m = judged[judged.size() - 2] + 1; m < stop && !early; ++m) {
    probe.feed(1);
    if (probe.stats().verdict(c).steady) early = m;
  }
  ASSERT_GT(early, 0);  // so with this seed
  for (const int64_t resumed : {early - 1, stop - 1, int64_t{400}}) {
    Gas again(4000, 0.0, 11);
    again.feed(static_cast<int>(resumed));
    sim::ConvergenceWatch watch_again(again.stats(), c, 0.1, skip_at[resumed]);
    int64_t m = resumed;
    do again.feed(1), ++m;
    while (!watch_again.steady() && m < 4000);
    EXPECT_EQ(m, stop) << "resumed at " << resumed;
  }
}

}  // namespace

namespace calibration {

// A synthetic run for the verdict: 59 bins x 3 quantities of independent AR(1) series of unit
// variance and tau_int `tau`, n snapshots, each plus a linear drift of `drift` (first to last
// snapshot); 0.1 collisions per ball a snapshot. Judged as StatsAccumulator::verdict does: at
// check_lengths, windows of equal length, each term through term_windows and judge.
sim::SteadyVerdict synthetic_verdict(int n, double tau, double drift, uint64_t seed,
                                     const sim::ConvergenceCriteria& c) {
  const double rho = (2 * tau - 1) / (2 * tau + 1), kick = std::sqrt(1 - rho * rho);
  std::mt19937_64 g(seed);
  std::normal_distribution<double> normal;
  std::vector<std::vector<double>> series(3 * 59, std::vector<double>(n));
  for (auto& x : series) {
    double v = normal(g);
    for (int k = 0; k < n; ++k) x[k] = (v = rho * v + kick * normal(g)) + drift * (k / (n - 1.0) - 0.5);
  }
  const std::vector<std::string> names = {"n", "T_plus", "T_minus"};
  auto check = [&](int64_t m) {
    sim::ConvergenceCheck out;
    out.samples = m;
    out.collisions_per_ball = 0.1 * (m - 1);
    std::vector<int> starts;
    for (int j = 0; j <= 4; ++j) starts.push_back(static_cast<int>(m * j / 4));
    std::vector<std::vector<sim::TermWindows>> terms(3);
    for (size_t t = 0; t < series.size(); ++t) {
      const std::span<const double> x(series[t].data(), m);
      terms[t / 59].push_back(sim::term_windows(x, x, starts, c));
    }
    sim::judge(terms, names, c, out);
    return out;
  };
  return sim::judge_lengths(n, c, check);
}

}  // namespace calibration

// 150 effective samples per window at the shortest check (80% of the run): tau 2, 3000
// snapshots (750 a window; 600 at 80%: 600 / (2 x 2) = 150).
constexpr int kCalibrationSnapshots = 3000;
constexpr double kCalibrationTau = 2.0;
double window_error() { return std::sqrt(2 * kCalibrationTau / (kCalibrationSnapshots / 4.0)); }

TEST(VerdictCalibration, AStationaryRunOf150EffectiveSamplesIsSteadyIn95PercentOfSeeds) {
  const sim::ConvergenceCriteria c;
  int steady = 0;
  for (int s = 0; s < 40; ++s) {
    const sim::SteadyVerdict v =
        calibration::synthetic_verdict(kCalibrationSnapshots, kCalibrationTau, 0.0, 100 + s, c);
    steady += v.steady;
    // Its effective samples are the estimate's, within the estimate's error of 750 / 4 = 187.
    EXPECT_NEAR(v.whole.effective_samples / 187.5, 1.0, 0.3) << s;
  }
  EXPECT_GE(steady, 38);
  std::printf("stationary: steady in %d of 40\n", steady);
}

TEST(VerdictCalibration, ADriftOfTwoWindowErrorsIsNotSteadyIn95PercentOfSeeds) {
  const sim::ConvergenceCriteria c;
  int steady = 0;
  for (int s = 0; s < 40; ++s)
    steady += calibration::synthetic_verdict(kCalibrationSnapshots, kCalibrationTau, 2.0 * window_error(), 200 + s, c)
                  .steady;
  EXPECT_LE(steady, 2);
  // (Over 400 seeds: 4 steady; with the trend held to the threshold itself, 39: 90% caught.)
  std::printf("drift of 2 window errors: steady in %d of 40\n", steady);
}

TEST(VerdictCalibration, SuggestedLengthScalesTheShortestCheckToWhatPasses) {
  // 100 collisions per ball, 40 effective samples per window: the shortest check (80%) needs
  // 100 x 100 / (40 x 0.8) = 312.5 collisions per ball; with 5% of series uncertain, times
  // 1.25 x (1 + 2 x 0.05) = 1.375: 429.6875; up to 2 digits, 430.
  const sim::ConvergenceCriteria c;
  sim::SteadyVerdict v;
  v.whole.samples = 1001, v.whole.collisions_per_ball = 100, v.whole.effective_samples = 40;
  v.whole.number = 1.2, v.whole.tau_int = 12.5, v.whole.unresolved = 0.05;
  EXPECT_DOUBLE_EQ(sim::suggested_length(v, c), 430.0);
  // tau_int in collisions per ball: 12.5 snapshots of 0.1.
  EXPECT_NEAR(sim::tau_in_collisions_per_ball(v.whole), 1.25, 1e-12);
  // Few collisions per ball instead: 50 / 0.8 = 62.5, x 1.375 = 85.9375 -> 86 (at least the run).
  v.whole.collisions_per_ball = 10, v.whole.effective_samples = 1000;
  EXPECT_DOUBLE_EQ(sim::suggested_length(v, c), 86.0);
  // Every series uncertain: times 1.25 x 3.
  v.whole.unresolved = 1.0;
  EXPECT_DOUBLE_EQ(sim::suggested_length(v, c), 240.0);
  // Not known (a file of an older vibrobox): taken as every series uncertain.
  v.whole.unresolved = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(sim::suggested_length(v, c), 240.0);
  v.whole.unresolved = 0.05;
  v.steady = true;
  EXPECT_TRUE(std::isnan(sim::suggested_length(v, c)));
  v.steady = false, v.whole.effective_samples = 0;
  EXPECT_TRUE(std::isnan(sim::suggested_length(v, c)));
  // A check that failed on its number, 1.8 against 1.5: (1.8 / 1.2)^2 = 2.25 times the run, 225.
  v.whole.effective_samples = 1000, v.whole.collisions_per_ball = 100, v.failed_number = 1.8;
  EXPECT_DOUBLE_EQ(sim::suggested_length(v, c), 230.0);
}

TEST(VerdictCalibration, AFailedVerdictListsItsFailuresApartAndSaysWhatToDo) {
  const sim::ConvergenceCriteria c;
  sim::SteadyVerdict v;
  v.whole.samples = 1001, v.whole.collisions_per_ball = 100, v.whole.effective_samples = 40;
  v.whole.number = 1.73, v.whole.worst = "scatter of n", v.whole.tau_int = 12.5, v.whole.unresolved = 0.05;
  const std::string d = sim::describe(v, c);
  EXPECT_EQ(d,
            "not steady: failed: convergence 1.73 (scatter of n) >= 1.5; 40 effective samples per window < 100 "
            "(tau_int 1.25 collisions per ball, 5% of series uncertain); passed: 100 collisions per ball >= 50. "
            "Next: about 430 collisions per ball for 100 effective samples per window: --set "
            "run.collisions_per_ball=430, or run.until_converged; the windows disagree (scatter of n): the gas was "
            "still changing, so warm it up longer (run.warmup) or run longer");
  // Every check of the whole run passed, a shorter one did not.
  v.whole.number = 1.2, v.whole.effective_samples = 150, v.held = 1;
  const std::string h = sim::describe(v, c);
  EXPECT_NE(h.find("failed: held at 1 of 3 checks"), std::string::npos) << h;
  v.held = 3, v.steady = true;
  EXPECT_EQ(sim::describe(v, c).rfind("steady: convergence 1.2 (scatter of n) < 1.5, 150 effective samples per window >= 100", 0), 0u)
      << sim::describe(v, c);
}

TEST(VerdictCalibration, UncertainSeriesAreCountedApartNotAsZero) {
  // tau 20 snapshots in windows of 500: every series' estimate is uncertain (its own error over
  // 20%), yet each window holds about 500 / 40 = 12.5 effective samples, and the verdict says so,
  // with the fraction uncertain beside it (an unresolved series once counted as 0).
  const sim::ConvergenceCriteria c;
  const sim::SteadyVerdict v = calibration::synthetic_verdict(2000, 20.0, 0.0, 7, c);
  EXPECT_GT(v.whole.unresolved, 0.5);
  EXPECT_NEAR(v.whole.effective_samples / 12.5, 1.0, 0.5);
  EXPECT_NEAR(v.whole.tau_int / 20.0, 1.0, 0.5);
}
