// The automatic warm-up (app/control/warmup.h): MSER-5's truncation on hand-built series, the
// defaults of run.warmup by drive, a warm-up that ends on a driven gas and one that reaches its
// cap; and the verdict's effective samples on the issue's case (ST Sym, N = 3000, e = 0.9, 5000
// collisions per ball after the automatic warm-up) against an independent estimate of tau_int
// (Geyer's initial positive sequence over the whole autocovariance, by FFT) of the same series.
#include <gtest/gtest.h>

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "app/control/warmup.h"
#include "app/scene/kernel_setup.h"
#include "app/scene/scene.h"
#include "sim/stats.h"

namespace {

TEST(Mser5, TruncatesAStepAtItsEnd) {
  // 10 samples at 10, then 40 at 0: batch means 10, 10, 0 x 8. Cutting the first two batches
  // leaves a constant (statistic 0): d* = 2 batches, 10 samples.
  std::vector<double> x(10, 10.0);
  x.resize(50, 0.0);
  EXPECT_EQ(app::mser5_truncation(x), 10u);
  // Cut further than half the batches is not looked at: a step at 40 of 50 gives d* <= 5 batches.
  std::vector<double> late(40, 0.0);
  late.resize(50, 10.0);
  EXPECT_LE(app::mser5_truncation(late), 25u);
  // Fewer than two batches: nothing to cut.
  EXPECT_EQ(app::mser5_truncation(std::vector<double>(9, 1.0)), 0u);
}

TEST(Mser5, StatisticIsTheSquaredErrorOfWhatIsLeft) {
  // Batches 4, 0, 2, 2 (of 5 equal samples each): d = 0: mean 2, squares 4+4+0+0 = 8, / 16 =
  // 0.5; d = 1: mean 4/3, (16+4+4)/9 / 9 = 0.296; d = 2: 0 -> d* = 2 (10 samples).
  std::vector<double> x;
  for (double b : {4.0, 0.0, 2.0, 2.0}) x.insert(x.end(), 5, b);
  EXPECT_EQ(app::mser5_truncation(x), 10u);
  // A stationary noise keeps (nearly) everything.
  std::mt19937_64 g(3);
  std::normal_distribution<double> normal;
  std::vector<double> noise(5000);
  for (double& v : noise) v = normal(g);
  EXPECT_LT(app::mser5_truncation(noise), 1250u);
}

app::Scene scene(const std::string& text) { return app::parse_scene(text, "test.toml"); }

TEST(AutoWarmup, IsTheDefaultOfDrivenCellsOnly) {
  const std::string gas = "name = \"w\"\n[gas]\nN = 200\n[drive]\nlaw = ";
  for (const char* law : {"\"sawtooth\"", "\"biparabolic\"", "\"sine\"", "\"thermal\""})
    EXPECT_TRUE(scene(gas + law + "\n").cells[0].run.warmup_auto) << law;
  const app::Scene fixed = scene(gas + "\"static\"\n");
  EXPECT_FALSE(fixed.cells[0].run.warmup_auto);
  EXPECT_EQ(fixed.cells[0].run.warmup, 0u);
  const app::Scene set = scene(gas + "\"sawtooth\"\n[run]\nwarmup = 500\n");
  EXPECT_FALSE(set.cells[0].run.warmup_auto);
  EXPECT_EQ(set.cells[0].run.warmup, 500u);
  EXPECT_THROW(scene(gas + "\"sawtooth\"\n[run]\nwarmup = \"soon\"\n"), std::exception);
  EXPECT_THROW(scene(gas + "\"sawtooth\"\n[run]\nwarmup = 500\nwarmup_cap = 10\n"), std::exception);
}

TEST(AutoWarmup, EndsOnADrivenGasAndStopsAtItsCap) {
  // A driven gas started hot (T_init = 4 V_e^2) cools to its steady state within tens of
  // collisions per ball: the warm-up ends after its floor and well before its cap.
  app::Scene s = scene("name = \"w\"\n[gas]\nN = 400\ne = 0.8\nT_init = 4.0\n[drive]\nlaw = \"sawtooth\"\n");
  sim::Kernel k = app::make_kernel(s.cells[0]);
  uint64_t reported = 0;
  const app::WarmupOutcome w = app::warm_up_kernel(k, s.cells[0], [] { return false; },
                                                   [&](uint64_t done) { reported = done; });
  EXPECT_FALSE(w.capped);
  EXPECT_EQ(w.collisions, k.collisions());
  EXPECT_EQ(reported, w.collisions);
  EXPECT_GE(w.collisions, app::kWarmupMinPerBall * 400);
  EXPECT_LT(w.collisions, 1000u * 400);
  // The same scene with a cap below the floor: stopped at the cap, said so.
  s.cells[0].run.warmup_cap = 5;
  sim::Kernel capped = app::make_kernel(s.cells[0]);
  const app::WarmupOutcome c = app::warm_up_kernel(capped, s.cells[0], [] { return false; }, [](uint64_t) {});
  EXPECT_TRUE(c.capped);
  EXPECT_EQ(c.collisions, 5u * 400);
  // A stop asked for at once: nothing run.
  sim::Kernel stopped = app::make_kernel(s.cells[0]);
  EXPECT_EQ(app::warm_up_kernel(stopped, s.cells[0], [] { return true; }, [](uint64_t) {}).collisions, 0u);
}

// Geyer's initial positive sequence (Geyer, Stat. Sci. 7, 473 (1992)): with the autocovariance
// gamma(t) of the centred series (by FFT, zero-padded), Gamma_k = gamma(2k) + gamma(2k + 1) summed
// while positive; tau = (-gamma(0) + 2 sum Gamma_k) / (2 gamma(0)).
double geyer_tau(std::span<const double> x) {
  const size_t n = x.size();
  double mean = 0;
  for (double v : x) mean += v / n;
  size_t len = 1;
  while (len < 2 * n) len *= 2;
  std::vector<double> padded(len, 0.0);
  for (size_t k = 0; k < n; ++k) padded[k] = x[k] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> f;
  fft.fwd(f, padded);
  for (auto& c : f) c = std::norm(c);
  std::vector<double> acov;
  fft.inv(acov, f);
  for (double& a : acov) a /= n;
  double sum = 0;
  for (size_t k = 0; 2 * k + 1 < n; ++k) {
    const double big = acov[2 * k] + acov[2 * k + 1];
    if (big <= 0) break;
    sum += big;
  }
  return std::max(0.5, (-acov[0] + 2 * sum) / (2 * acov[0]));
}

TEST(AutoWarmup, TheIssuesCaseHasTheEffectiveSamplesAnIndependentEstimateGives) {
  // ST Sym, N = 3000, e = 0.9: warmed up automatically, then 5000 collisions per ball with a
  // snapshot every N/10 collisions (50000 snapshots).
  const app::Scene s = scene(
      "name = \"issue\"\n[gas]\nN = 3000\ne = 0.9\n[drive]\nlaw = \"sawtooth\"\n[run]\ncollisions_per_ball = 5000\n");
  const app::CellScene& cell = s.cells[0];
  sim::Kernel k = app::make_kernel(cell);
  ASSERT_FALSE(app::warm_up_kernel(k, cell, [] { return false; }, [](uint64_t) {}).capped);
  sim::StatsAccumulator stats(app::stats_config(cell));
  k.subscribe(sim::SamplingRule::collisions(cell.run.snapshot_every), [&](const sim::Frame& f) { stats.add(f); });
  k.run({cell.run.collisions});
  const sim::ConvergenceCriteria& cr = stats.config().convergence;
  const sim::SteadyVerdict v = stats.verdict(cr);
  // The same series, each window's tau by Geyer's sequence: the 10% quantile of the effective
  // samples over the series, in the smallest window.
  std::vector<std::vector<double>> per_window(4);
  int terms = 0;
  stats.for_each_term(static_cast<int64_t>(stats.samples()), cr,
                      [&](int, int, std::span<const double>, std::span<const double> residual,
                          const std::vector<int>& starts) {
                        ++terms;
                        for (int j = 0; j < 4; ++j) {
                          const auto w = residual.subspan(starts[j], starts[j + 1] - starts[j]);
                          per_window[j].push_back(std::min<double>(w.size(), w.size() / (2 * geyer_tau(w))));
                        }
                      });
  ASSERT_GT(terms, 100);
  const double independent = sim::effective_samples(per_window, cr.effective_quantile);
  std::printf("effective samples per window: verdict %.1f, Geyer's full sequence %.1f (%d series)\n",
              v.whole.effective_samples, independent, terms);
  EXPECT_GT(v.whole.effective_samples, 0.0);
  EXPECT_NEAR(v.whole.effective_samples / independent, 1.0, 0.3)
      << "verdict " << v.whole.effective_samples << ", Geyer " << independent << "; "
      << sim::describe(v, cr);
}

}  // namespace
