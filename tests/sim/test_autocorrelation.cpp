// The integrated autocorrelation time (sim/autocorrelation.h): exact values on hand-built series
// against Geyer's sequence written out here, AR(1) series of known tau from 1/2 to 200, pooled
// windows, coarse levels and the drive-phase part.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sim/autocorrelation.h"

namespace {

// AR(1) of unit stationary variance with tau_int = (1 + rho) / (2 (1 - rho)).
std::vector<double> ar1_of_tau(size_t n, double tau, uint64_t seed) {
  const double rho = (2 * tau - 1) / (2 * tau + 1);
  std::mt19937_64 g(seed);
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  double v = normal(g);
  const double kick = std::sqrt(1 - rho * rho);
  for (auto& s : x) s = v = rho * v + kick * normal(g);
  return x;
}

// Geyer's initial monotone sequence written out on one series: C(t) = sum_k d_k d_(k+t) / n,
// Gamma_k = C(2k) + C(2k + 1) while positive (and at most the one before), up to max_lag;
// tau = -1/2 + sum Gamma_k / C(0). window: the last lag summed, -1 when still positive there.
struct Reference {
  double tau;
  int window;
};
Reference geyer(const std::vector<double>& x, int max_lag) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= x.size();
  auto cov = [&](int t) {
    double s = 0;
    for (size_t k = 0; k + t < x.size(); ++k) s += (x[k] - mean) * (x[k + t] - mean);
    return s / x.size();
  };
  double sum = 0, previous = INFINITY;
  int pairs = 0;
  for (int k = 0; 2 * k + 1 <= max_lag; ++k) {
    const double big = cov(2 * k) + cov(2 * k + 1);
    if (big <= 0) return {-0.5 + sum / cov(0), 2 * pairs - 1};
    previous = std::min(previous, big);
    sum += previous;
    ++pairs;
  }
  return {-0.5 + sum / cov(0), -1};
}

TEST(IntegratedTime, EqualsTheWrittenOutSequenceOnShortCorrelations) {
  for (const double tau : {0.5, 1.0, 3.0}) {
    const std::vector<double> x = ar1_of_tau(4000, tau, 11);
    const Reference r = geyer(x, sim::kMaxLag);
    ASSERT_GT(r.window, 0) << tau;
    const sim::IntegratedTime t = sim::integrated_time(x);
    EXPECT_EQ(t.coarsening, 1);
    EXPECT_EQ(t.window, r.window);
    EXPECT_NEAR(t.tau, std::max(0.5, r.tau), 1e-12 * r.tau) << tau;
    EXPECT_NEAR(t.effective(4000), 4000 / (2 * t.tau), 1e-9);
  }
}

TEST(IntegratedTime, CoarseLevelsKeepTheErrorOfTheMean) {
  // tau = 40 is still positive at lag 63: pairs are averaged until it is not, and tau in samples
  // is tau_b b C_b(0) / C(0), the sequence written out on the test's own coarse series.
  const std::vector<double> x = ar1_of_tau(1 << 16, 40.0, 5);
  const sim::IntegratedTime t = sim::integrated_time(x);
  ASSERT_GT(t.coarsening, 1);
  std::vector<double> y = x;
  for (int64_t b = 1; b < t.coarsening; b *= 2) {
    for (size_t j = 0; 2 * j + 1 < y.size(); ++j) y[j] = 0.5 * (y[2 * j] + y[2 * j + 1]);
    y.resize(y.size() / 2);
  }
  auto variance = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double a : v) m += a;
    m /= v.size();
    for (double a : v) s += (a - m) * (a - m);
    return s / v.size();
  };
  const Reference r = geyer(y, sim::kMaxLag);
  ASSERT_EQ(r.window, t.window);
  const double expected = r.tau * (double(x.size()) / y.size()) * variance(y) / variance(x);
  EXPECT_NEAR(t.tau, expected, 1e-9 * expected);
  EXPECT_NEAR(t.tau / 40.0, 1.0, 0.2);
}

// The calibration the verdict rests on: over AR(1) series of tau from 1/2 to 200 and lengths
// from 10^3 to 10^5, an estimate that calls itself certain is within 20% of the truth in at least
// 85% of seeds (its own error is at most 20%: one sigma), and where the series holds 4000 tau
// samples or more (an error of about sqrt(24 tau / n) = 8%), at least 90% of estimates are certain and within 20%. Never 0, never NaN.
TEST(IntegratedTime, AR1EstimatesWithinTwentyPercentOfTheTruth) {
  constexpr int kSeeds = 40;
  for (const double tau : {0.5, 1.0, 5.0, 20.0, 50.0, 200.0})
    for (const size_t n : {size_t{1000}, size_t{10000}, size_t{100000}}) {
      int certain = 0, certain_within = 0, within = 0;
      for (int s = 0; s < kSeeds; ++s) {
        const sim::IntegratedTime t = sim::integrated_time(ar1_of_tau(n, tau, 1000 * s + 17));
        ASSERT_TRUE(std::isfinite(t.tau) && t.tau >= 0.5) << tau << " " << n;
        const bool ok = std::abs(t.tau / tau - 1.0) < 0.2;
        within += ok;
        if (!t.uncertain) ++certain, certain_within += ok;
      }
      if (certain >= 10) EXPECT_GE(certain_within, 0.85 * certain) << "tau " << tau << ", n " << n;
      if (n >= 4000 * tau) {
        EXPECT_GE(certain, 0.9 * kSeeds) << "tau " << tau << ", n " << n;
        EXPECT_GE(within, 0.9 * kSeeds) << "tau " << tau << ", n " << n;
      }
    }
}

TEST(IntegratedTime, PooledWindowsAreEachCentredOnTheirOwnMean) {
  // Four windows of one AR(1) series, each shifted by its own offset: the same tau as unshifted
  // (to rounding), while the shifted series taken whole reads the offsets as a slow correlation.
  const std::vector<double> x = ar1_of_tau(8000, 2.0, 3);
  std::vector<double> shifted = x;
  for (size_t k = 0; k < x.size(); ++k) shifted[k] += 5.0 * static_cast<double>(k / 2000);
  auto windows_of = [](const std::vector<double>& v) {
    std::vector<std::span<const double>> w;
    for (int j = 0; j < 4; ++j) w.emplace_back(v.data() + 2000 * j, 2000);
    return w;
  };
  const auto a = windows_of(x), b = windows_of(shifted);
  const sim::IntegratedTime plain = sim::integrated_time(a), offset = sim::integrated_time(b);
  EXPECT_NEAR(offset.tau, plain.tau, 1e-9 * plain.tau);
  EXPECT_NEAR(plain.tau / 2.0, 1.0, 0.2);
  EXPECT_GT(sim::integrated_time(shifted).tau, 20 * plain.tau);
}

TEST(RemovePhaseMean, TakesOutEachPhaseBinsMeanAndKeepsTheMean) {
  // Phases k / (9 + phi') mod 1; x = 3 cos(2 pi phase) + k-th noise. After removal every phase
  // bin's mean is the series' mean, which is unchanged.
  const double step = 1.0 / (9.0 + (std::sqrt(5.0) - 1.0) / 2.0);
  const std::vector<double> noise = ar1_of_tau(40000, 5.0, 9);
  std::vector<double> x(40000), phase(40000);
  double mean = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    phase[k] = std::fmod(k * step, 1.0);
    x[k] = 3.0 * std::cos(2 * std::numbers::pi * phase[k]) + noise[k];
    mean += x[k] / x.size();
  }
  std::vector<double> y = x;
  sim::remove_phase_mean(y, phase, 16);
  std::vector<double> sum(16, 0.0), count(16, 0.0);
  double after = 0;
  for (size_t k = 0; k < y.size(); ++k) {
    const int j = std::min(15, static_cast<int>(phase[k] * 16));
    sum[j] += y[k], count[j] += 1, after += y[k] / y.size();
  }
  EXPECT_NEAR(after, mean, 1e-12);
  for (int j = 0; j < 16; ++j) EXPECT_NEAR(sum[j] / count[j], mean, 1e-12) << j;
  // The oscillation swept by the snapshots hides the noise's correlation (tau 5); taken out,
  // the noise's tau is found (40000 samples: an error of about 6%).
  EXPECT_GT(std::abs(sim::integrated_time(x).tau / 5.0 - 1.0), 0.3);
  EXPECT_NEAR(sim::integrated_time(y).tau / 5.0, 1.0, 0.2);
  // One bin, or a phase series of another length: nothing changes.
  std::vector<double> z = x;
  sim::remove_phase_mean(z, phase, 1);
  EXPECT_EQ(z, x);
}

}  // namespace
