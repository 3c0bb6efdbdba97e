#include "sim/autocorrelation.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

using Series = std::vector<double>;

// Each window less its own mean.
void centre(std::vector<Series>& windows) {
  for (Series& w : windows) {
    double mean = 0.0;
    for (double v : w) mean += v;
    mean /= static_cast<double>(std::max<size_t>(w.size(), 1));
    for (double& v : w) v -= mean;
  }
}

// Means of consecutive pairs (an odd last value dropped), centred again.
void coarsen(std::vector<Series>& windows) {
  for (Series& w : windows) {
    for (size_t j = 0; 2 * j + 1 < w.size(); ++j) w[j] = 0.5 * (w[2 * j] + w[2 * j + 1]);
    w.resize(w.size() / 2);
  }
  centre(windows);
}

// The pooled autocovariance at lag t, over the samples of all windows (Sokal's 1/n form).
double autocovariance(const std::vector<Series>& windows, size_t t, double samples) {
  double sum = 0.0;
  for (const Series& w : windows)
    for (size_t k = 0; k + t < w.size(); ++k) sum += w[k] * w[k + t];
  return sum / samples;
}

size_t shortest(const std::vector<Series>& windows) {
  size_t n = SIZE_MAX;
  for (const Series& w : windows) n = std::min(n, w.size());
  return windows.empty() ? 0 : n;
}

size_t total(const std::vector<Series>& windows) {
  size_t n = 0;
  for (const Series& w : windows) n += w.size();
  return n;
}

}  // namespace

double IntegratedTime::effective(int64_t n) const {
  const auto len = static_cast<double>(n);
  return tau > 0.0 ? std::min(len, len / (2.0 * tau)) : len;
}

IntegratedTime integrated_time(std::span<const std::span<const double>> in, double max_relative_error) {
  IntegratedTime out;
  std::vector<Series> windows;
  for (const auto& w : in) windows.emplace_back(w.begin(), w.end());
  centre(windows);
  const double n1 = static_cast<double>(total(windows));
  if (shortest(windows) < 2) return out;
  const double gamma1 = autocovariance(windows, 0, n1);
  if (!(gamma1 > 0.0)) {  // a constant series: every sample independent of the others
    out.tau = 0.5, out.tau_error = 0.0, out.window = 0, out.uncertain = false;
    return out;
  }
  for (int64_t b = 1;; b *= 2) {
    const double n = static_cast<double>(total(windows));
    const double gamma0 = autocovariance(windows, 0, n);
    // Lags up to kMaxLag, and a quarter of the shortest window at most, in pairs.
    const size_t lags = std::min<size_t>(kMaxLag, shortest(windows) / 4);
    // Geyer's initial monotone sequence: Gamma_k = gamma(2k) + gamma(2k + 1), summed while
    // positive, each at most the one before; tau_b = -1/2 + sum Gamma_k / gamma(0).
    double sum = 0.0, previous = INFINITY;
    size_t pairs = 0;
    bool closed = false;
    for (size_t k = 0; 2 * k + 1 <= lags; ++k) {
      const double big = (k == 0 ? gamma0 : autocovariance(windows, 2 * k, n)) + autocovariance(windows, 2 * k + 1, n);
      if (!(big > 0.0)) {
        closed = true;
        break;
      }
      sum += std::min(big, previous);
      previous = std::min(big, previous);
      ++pairs;
    }
    const double tau_b = gamma0 > 0.0 ? -0.5 + sum / gamma0 : 0.5;
    // The error of the mean is the same at every level: tau in samples from this level's.
    out.tau = std::max(0.5, tau_b * (n1 / n) * gamma0 / gamma1);
    out.window = pairs > 0 ? static_cast<int64_t>(2 * pairs - 1) : 0;
    out.coarsening = b;
    out.tau_error = out.tau * std::sqrt(2.0 * (2.0 * static_cast<double>(out.window) + 1.0) / n);
    if (closed) {
      out.uncertain = !(out.tau_error <= max_relative_error * out.tau);
      return out;
    }
    // Still positive at the last lag: a coarser level, while its windows can hold 4 lags.
    if (shortest(windows) / 2 < 16) {
      out.uncertain = true;  // tau is a lower bound
      return out;
    }
    coarsen(windows);
  }
}

IntegratedTime integrated_time(std::span<const double> series, double max_relative_error) {
  const std::span<const double> one[1] = {series};
  return integrated_time(std::span<const std::span<const double>>(one), max_relative_error);
}

void remove_phase_mean(std::span<double> x, std::span<const double> phase, int bins) {
  if (bins < 2 || x.empty() || phase.size() != x.size()) return;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  auto bin_of = [&](double p) {
    return std::clamp(static_cast<int>(std::floor(p * bins)), 0, bins - 1);
  };
  double mean = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const int j = bin_of(phase[k]);
    sum[j] += x[k], count[j] += 1.0, mean += x[k];
  }
  mean /= static_cast<double>(x.size());
  // Each sample less its phase bin's mean, plus the series' mean.
  for (size_t k = 0; k < x.size(); ++k) {
    const int j = bin_of(phase[k]);
    x[k] += mean - sum[j] / count[j];
  }
}

}  // namespace sim
