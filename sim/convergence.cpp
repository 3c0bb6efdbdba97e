#include "sim/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sim/stats.h"

namespace sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One level of the blocking: mean, variance (over n) and lag-1 autocovariance (over n).
struct Level {
  int64_t n = 0;
  double variance = 0.0, lag1 = 0.0;
};

Level measure(const std::vector<double>& x) {
  Level l;
  l.n = static_cast<int64_t>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(l.n);
  for (size_t j = 0; j < x.size(); ++j) {
    const double d = x[j] - mean;
    l.variance += d * d;
    if (j + 1 < x.size()) l.lag1 += d * (x[j + 1] - mean);
  }
  l.variance /= static_cast<double>(l.n);
  l.lag1 /= static_cast<double>(l.n);
  return l;
}

// Squared standard error of the mean from a level's block means (the unbiased variance over n).
double error2(const Level& l) {
  return l.variance / static_cast<double>(l.n - 1);
}

}  // namespace

BlockedEstimate blocked_estimate(std::span<const double> series, int min_blocks) {
  BlockedEstimate out;
  const size_t n = series.size();
  if (n == 0) return out;
  out.mean = 0.0;
  for (double v : series) out.mean += v;
  out.mean /= static_cast<double>(n);
  if (n < 2) return out;
  // The levels: the series, then means of consecutive pairs (an odd last value dropped), down
  // to two block means.
  std::vector<Level> levels;
  std::vector<double> x(series.begin(), series.end());
  while (x.size() >= 2) {
    levels.push_back(measure(x));
    for (size_t j = 0; 2 * j + 1 < x.size(); ++j) x[j] = 0.5 * (x[2 * j] + x[2 * j + 1]);
    x.resize(x.size() / 2);
  }
  const int d = static_cast<int>(levels.size());
  // Independent block means make n rho^2 of each level a chi^2 of one degree of freedom:
  // tail[k] = sum over the levels k..d-1, a chi^2 of d - k degrees.
  std::vector<double> tail(d + 1, 0.0);
  for (int k = d - 1; k >= 0; --k) {
    const Level& l = levels[k];
    const double rho = l.variance > 0.0 ? l.lag1 / l.variance : 0.0;
    tail[k] = tail[k + 1] + static_cast<double>(l.n) * rho * rho;
  }
  // The error from the longest blocks that still number min_blocks (or the whole series, if
  // shorter): long against any correlation time shorter than about 1/min_blocks of the series.
  const int64_t enough = std::min<int64_t>(min_blocks, static_cast<int64_t>(n));
  int chosen = 0;
  while (chosen + 1 < d && levels[chosen + 1].n >= enough) ++chosen;
  // Resolved: the block means look uncorrelated at 1% from blocks at least 4 times shorter than
  // those on (the test has little power with few blocks: it must pass where they are many).
  for (int k = 0; k + 2 <= chosen && !out.resolved; ++k)
    out.resolved = tail[k] < chi2_upper_1pc(d - k);
  out.resolved = out.resolved && static_cast<int64_t>(n) >= min_blocks;
  const Level& l = levels[chosen];
  out.error = std::sqrt(error2(l));
  out.block = int64_t{1} << chosen;
  out.blocks = l.n;
  // Effective samples: the variance of one sample over the squared error of the mean.
  const double one = error2(levels[0]) * static_cast<double>(n);
  const double e2 = error2(l);
  out.effective = e2 > 0.0 ? std::min(one / e2, static_cast<double>(n)) : static_cast<double>(n);
  return out;
}

double chi2_upper_1pc(int k) {
  // Wilson-Hilferty: (chi^2_k / k)^(1/3) is nearly normal, of mean 1 - 2/(9k), variance 2/(9k).
  constexpr double z = 2.3263478740408408;  // the normal's upper 1% point
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}

double window_chi2(std::span<const double> means, std::span<const double> errors) {
  if (means.size() < 2 || errors.size() != means.size()) return kNaN;
  // The weighted mean, weights 1 / s^2.
  double sw = 0.0, swx = 0.0;
  for (size_t w = 0; w < means.size(); ++w) {
    if (!std::isfinite(means[w]) || !std::isfinite(errors[w]) || !(errors[w] > 0.0)) return kNaN;
    const double weight = 1.0 / (errors[w] * errors[w]);
    sw += weight, swx += weight * means[w];
  }
  const double mean = swx / sw;
  // Squared distances to it in units of each window's error.
  double chi2 = 0.0;
  for (size_t w = 0; w < means.size(); ++w) {
    const double z = (means[w] - mean) / errors[w];
    chi2 += z * z;
  }
  return chi2;
}

double window_trend(std::span<const double> means, std::span<const double> errors) {
  if (means.size() < 2 || errors.size() != means.size()) return kNaN;
  // Weighted means of the window index and of the values, weights 1 / s^2.
  double sw = 0.0, swt = 0.0, swx = 0.0;
  for (size_t w = 0; w < means.size(); ++w) {
    if (!std::isfinite(means[w]) || !std::isfinite(errors[w]) || !(errors[w] > 0.0)) return kNaN;
    const double weight = 1.0 / (errors[w] * errors[w]);
    sw += weight, swt += weight * w, swx += weight * means[w];
  }
  const double tbar = swt / sw, xbar = swx / sw;
  // The slope b = sum w (t - tbar)(x - xbar) / S, S = sum w (t - tbar)^2, of variance 1 / S.
  double sxt = 0.0, stt = 0.0;
  for (size_t w = 0; w < means.size(); ++w) {
    const double weight = 1.0 / (errors[w] * errors[w]), dt = static_cast<double>(w) - tbar;
    sxt += weight * dt * (means[w] - xbar), stt += weight * dt * dt;
  }
  return sxt * sxt / stt;  // (b / sigma_b)^2 = (sxt / S)^2 * S
}

double rms_per_dof(std::span<const double> chi2, int dof) {
  double sum = 0.0;
  int terms = 0;
  for (double c : chi2)
    if (std::isfinite(c)) sum += c, ++terms;
  return terms && dof > 0 ? std::sqrt(sum / terms / dof) : kNaN;
}

double quantile(std::vector<double> x, double p) {
  if (x.empty()) return kNaN;
  // Rank ceil(p n), counted from 1 (at least 1).
  const auto rank =
      static_cast<size_t>(std::max(1.0, std::ceil(p * static_cast<double>(x.size()))));
  const size_t k = std::min(rank, x.size()) - 1;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

double effective_samples(const std::vector<std::vector<double>>& per_window, double p) {
  if (per_window.empty()) return 0.0;
  double out = kInf;
  for (const auto& w : per_window) out = std::min(out, w.empty() ? 0.0 : quantile(w, p));
  return out;
}

bool ConvergenceCheck::passes(const ConvergenceCriteria& c) const {
  return std::isfinite(number) && number < c.threshold &&
         effective_samples >= c.min_effective_samples &&
         collisions_per_ball >= c.min_collisions_per_ball;
}

std::vector<int64_t> check_lengths(int64_t samples, const ConvergenceCriteria& c) {
  std::vector<int64_t> out;
  for (int j = 0; j < c.checks; ++j) {
    const auto m = static_cast<int64_t>(
        std::llround(static_cast<double>(samples) * (1.0 - j * c.check_spacing)));
    if (m < 2 || (!out.empty() && m >= out.back())) break;
    out.push_back(m);
  }
  return out;
}

std::string describe(const SteadyVerdict& v, const ConvergenceCriteria& c) {
  const ConvergenceCheck& w = v.whole;
  const std::string worst = w.worst.empty() ? "" : " (" + w.worst + ")";
  char line[400];
  std::snprintf(line, sizeof line,
                "%s: convergence %.3g%s %s %.3g, %.0f effective samples per window (%s %.0f), %.1f "
                "collisions per "
                "ball (%s %.0f), held at %d of %d checks",
                v.steady ? "steady" : "not steady", w.number, worst.c_str(),
                std::isfinite(w.number) && w.number < c.threshold ? "<" : ">=", c.threshold,
                w.effective_samples, w.effective_samples >= c.min_effective_samples ? ">=" : "<",
                c.min_effective_samples, w.collisions_per_ball,
                w.collisions_per_ball >= c.min_collisions_per_ball ? ">=" : "<",
                c.min_collisions_per_ball, v.held, c.checks);
  return line;
}

ConvergenceWatch::ConvergenceWatch(const StatsAccumulator& stats, ConvergenceCriteria criteria,
                                   double growth)
    : stats_(stats),
      criteria_(criteria),
      growth_(growth),
      previous_(static_cast<int64_t>(stats.samples())) {}

bool ConvergenceWatch::steady() {
  const auto m = static_cast<int64_t>(stats_.samples());
  const int64_t before = std::exchange(previous_, m);
  // Judged when the snapshots pass a point of the grid (1 + growth)^j, j = 0, 1, ...
  auto grid = [&](int64_t n) {
    return n > 0 ? std::floor(std::log(static_cast<double>(n)) / std::log1p(growth_)) : -1.0;
  };
  if (!(grid(m) > grid(before))) return false;
  // What cannot pass is not computed: the shortest check with too few collisions per ball, or
  // fewer snapshots per window than effective samples asked (a window's effective samples are
  // at most its snapshots, and the smallest window has at most its share).
  const std::vector<int64_t> lengths = check_lengths(m, criteria_);
  if (static_cast<int>(lengths.size()) < criteria_.checks) return false;
  const int64_t shortest = lengths.back();
  if (stats_.collisions_per_ball(shortest) < criteria_.min_collisions_per_ball) return false;
  if (static_cast<double>(shortest) / stats_.config().windows < criteria_.min_effective_samples)
    return false;
  last_ = stats_.verdict(criteria_);
  return last_.steady;
}

}  // namespace sim
