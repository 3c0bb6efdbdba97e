#include "sim/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sim/stats.h"

namespace sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(std::span<const double> x) {
  double m = 0.0;
  for (double v : x) m += v;
  return m / static_cast<double>(x.size());
}

// Variance over n (Sokal's normalisation, as the autocovariances').
double variance_of(std::span<const double> x) {
  const double m = mean_of(x);
  double v = 0.0;
  for (double y : x) v += (y - m) * (y - m);
  return v / static_cast<double>(x.size());
}

// Rounded up to two significant digits: 3312 -> 3400.
double round_up_2(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return x;
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
  return std::ceil(x / unit - 1e-9) * unit;
}

// An integer as a person writes it: 3400.
std::string fmt_integer(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", x);
  return b;
}

// A number as a person writes it: 0.8, 1.35, 3400, 1.2e+06.
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

}  // namespace

TermWindows term_windows(std::span<const double> raw, std::span<const double> residual,
                         std::span<const int> starts, const ConvergenceCriteria& cr) {
  TermWindows out;
  const size_t w = starts.size() - 1;
  std::vector<std::span<const double>> windows;
  for (size_t j = 0; j < w; ++j)
    windows.push_back(residual.subspan(starts[j], starts[j + 1] - starts[j]));
  const IntegratedTime tau = integrated_time(windows, cr.max_relative_error);
  out.tau = tau.tau, out.uncertain = tau.uncertain;
  std::vector<double> phase_part;
  for (size_t j = 0; j < w; ++j) {
    const auto a = static_cast<size_t>(starts[j]), len = windows[j].size();
    // The phase part of the window: raw less residual.
    phase_part.assign(len, 0.0);
    for (size_t k = 0; k < len; ++k) phase_part[k] = raw[a + k] - residual[a + k];
    const double n = static_cast<double>(len);
    out.mean.push_back(mean_of(raw.subspan(a, len)));
    out.error.push_back(
        std::sqrt((variance_of(windows[j]) * 2.0 * tau.tau + variance_of(phase_part)) / n));
    out.effective.push_back(tau.effective(static_cast<int64_t>(len)));
  }
  return out;
}

static int finite_count(const std::vector<double>& x) {
  return static_cast<int>(std::count_if(x.begin(), x.end(), [](double v) { return std::isfinite(v); }));
}

void judge(const std::vector<std::vector<TermWindows>>& terms, const std::vector<std::string>& names,
           const ConvergenceCriteria& cr, ConvergenceCheck& out) {
  std::vector<std::vector<double>> per_window;
  std::vector<double> taus;
  int uncertain = 0, all = 0;
  for (size_t q = 0; q < terms.size(); ++q) {
    std::vector<double> scatter, trend;
    for (const TermWindows& t : terms[q]) {
      const size_t w = t.mean.size();
      per_window.resize(std::max(per_window.size(), w));
      for (size_t j = 0; j < w; ++j) per_window[j].push_back(t.effective[j]);
      scatter.push_back(window_chi2(t.mean, t.error));
      trend.push_back(window_trend(t.mean, t.error));
      if (std::isfinite(scatter.back())) ++out.terms;
      taus.push_back(t.tau);
      uncertain += t.uncertain, ++all;
    }
    // The number: the largest of the quantities' RMS scatter and trend (scaled to its limit).
    const int dof = terms[q].empty() ? 0 : static_cast<int>(terms[q].front().mean.size()) - 1;
    for (const bool is_trend : {false, true}) {
      const double r = is_trend ? rms_per_dof(trend, 1) * cr.threshold / trend_limit(finite_count(trend), cr.threshold, cr.trend_share)
                                : rms_per_dof(scatter, dof);
      if (std::isfinite(r) && !(r <= out.number)) {
        out.number = r;
        out.worst = std::string(is_trend ? "trend of " : "scatter of ") + names[q];
      }
    }
  }
  out.effective_samples = effective_samples(per_window, cr.effective_quantile);
  out.unresolved = all ? static_cast<double>(uncertain) / all : 0.0;
  // The tau the effective samples come from: the (1 - p) quantile of the taus (samples / 2 tau).
  out.tau_int = quantile(taus, 1.0 - cr.effective_quantile);
}

double chi2_upper(int k, double z) {
  // Wilson-Hilferty: (chi^2_k / k)^(1/3) is nearly normal, of mean 1 - 2/(9k), variance 2/(9k).
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}

double chi2_upper_1pc(int k) { return chi2_upper(k, 2.3263478740408408); }  // the normal's upper 1% point

double trend_limit(int terms, double threshold, double trend_share) {
  if (terms < 1) return threshold;
  // The RMS a steady run's trend passes in 0.1% of runs: chi^2 of `terms` degrees, per degree.
  constexpr double z = 3.0902323061678132;  // the normal's upper 0.1% point
  const double steady = std::sqrt(chi2_upper(terms, z) / terms);
  return std::clamp(steady, trend_share * threshold, threshold);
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

double tau_in_collisions_per_ball(const ConvergenceCheck& w) {
  return w.samples > 1 ? w.tau_int * w.collisions_per_ball / static_cast<double>(w.samples - 1) : kNaN;
}

SteadyVerdict judge_lengths(int64_t samples, const ConvergenceCriteria& cr,
                            const std::function<ConvergenceCheck(int64_t)>& check) {
  SteadyVerdict v;
  const std::vector<int64_t> lengths = check_lengths(samples, cr);
  for (size_t j = 0; j < lengths.size(); ++j) {
    const ConvergenceCheck c = check(lengths[j]);
    if (j == 0) v.whole = c;
    if (!c.passes(cr)) {
      if (!(std::isfinite(c.number) && c.number < cr.threshold)) v.failed_number = c.number;
      break;
    }
    ++v.held;
  }
  if (lengths.empty()) v.whole = check(samples);
  v.steady = v.held >= cr.checks;
  v.suggested_collisions_per_ball = suggested_length(v, cr);
  return v;
}

double suggested_length(const SteadyVerdict& v, const ConvergenceCriteria& c) {
  const ConvergenceCheck& w = v.whole;
  if (v.steady || !(w.effective_samples > 0.0) || !(w.collisions_per_ball > 0.0)) return kNaN;
  // The shortest check holds this fraction of the run; effective samples and collisions per
  // ball grow as the run.
  const double f = std::max(1.0 - (c.checks - 1) * c.check_spacing, 0.1);
  const double for_samples = w.collisions_per_ball * c.min_effective_samples / (w.effective_samples * f);
  const double for_collisions = c.min_collisions_per_ball / f;
  // A margin of 25%, and more where series are uncertain: their tau is a lower bound (a slow mode
  // shows as the run grows), so their effective samples an upper one.
  const double unresolved = std::isfinite(w.unresolved) ? w.unresolved : 1.0;
  const double margin = 1.25 * (1.0 + 2.0 * unresolved);
  const double x = v.failed_number / (0.8 * c.threshold);
  const double for_number = std::isfinite(x) ? w.collisions_per_ball * x * x : 0.0;
  return round_up_2(std::max(margin * std::max({for_samples, for_collisions, w.collisions_per_ball}), for_number));
}

std::string describe(const SteadyVerdict& v, const ConvergenceCriteria& c) {
  const ConvergenceCheck& w = v.whole;
  const std::string worst = w.worst.empty() ? "" : " (" + w.worst + ")";
  const bool number_ok = std::isfinite(w.number) && w.number < c.threshold;
  const bool samples_ok = w.effective_samples >= c.min_effective_samples;
  const bool collisions_ok = w.collisions_per_ball >= c.min_collisions_per_ball;
  const std::string tau = std::isfinite(w.tau_int) ? "tau_int " + num(tau_in_collisions_per_ball(w)) +
                                                         " collisions per ball, " + num(100.0 * w.unresolved) +
                                                         "% of series uncertain"
                                                   : "no series to measure";
  const std::string number = std::isfinite(w.number) ? "convergence " + num(w.number) + worst
                                                     : "no convergence number (no bin saw " + num(c.min_count) +
                                                           " balls in every window)";
  const std::string items[3] = {
      std::isfinite(w.number) ? number + (number_ok ? " < " : " >= ") + num(c.threshold) : number,
      num(w.effective_samples) + " effective samples per window " + (samples_ok ? ">= " : "< ") +
          num(c.min_effective_samples) + " (" + tau + ")",
      num(w.collisions_per_ball) + " collisions per ball " + (collisions_ok ? ">= " : "< ") +
          num(c.min_collisions_per_ball)};
  const bool ok[3] = {number_ok, samples_ok, collisions_ok};
  const std::string held = "held at " + std::to_string(v.held) + " of " + std::to_string(c.checks) + " checks";
  if (v.steady) return "steady: " + items[0] + ", " + items[1] + ", " + items[2] + ", " + held;
  std::string failed, passed;
  for (int k = 0; k < 3; ++k) {
    std::string& to = ok[k] ? passed : failed;
    to += (to.empty() ? "" : "; ") + items[k];
  }
  if (failed.empty()) failed = held + " (a shorter length of the run failed)";
  std::string out = "not steady: failed: " + failed + (passed.empty() ? "" : "; passed: " + passed);
  // What to do.
  std::vector<std::string> next;
  const double length = suggested_length(v, c);
  if (std::isfinite(length) && length > w.collisions_per_ball)
    next.push_back("about " + num(length) + " collisions per ball for " + num(c.min_effective_samples) +
                   " effective samples per window: --set run.collisions_per_ball=" +
                   fmt_integer(length) + ", or run.until_converged");
  if (!number_ok && std::isfinite(w.number))
    next.push_back("the windows disagree (" + w.worst + "): the gas was still changing, so warm it up longer "
                   "(run.warmup) or run longer");
  for (size_t k = 0; k < next.size(); ++k) out += (k ? "; " : ". Next: ") + next[k];
  return out;
}

ConvergenceWatch::ConvergenceWatch(const StatsAccumulator& stats, ConvergenceCriteria criteria,
                                   double growth, int64_t skip_until)
    : stats_(stats),
      criteria_(criteria),
      growth_(growth),
      previous_(static_cast<int64_t>(stats.samples())),
      skip_until_(skip_until) {}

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
  if (m < skip_until_) return false;
  last_ = stats_.verdict(criteria_);
  // Too short by the estimate of its effective samples: the next verdict at 90% of the length
  // they ask for, in snapshots (a number over the threshold may be chance: judged again at the
  // grid's next point).
  SteadyVerdict samples_only = last_;
  samples_only.failed_number = kNaN;
  const double cpb = last_.whole.collisions_per_ball, suggested = suggested_length(samples_only, criteria_);
  if (!last_.steady && std::isfinite(suggested) && cpb > 0.0 && suggested > cpb)
    skip_until_ = static_cast<int64_t>(
        std::min(std::floor(0.9 * static_cast<double>(m) * suggested / cpb), 0x1p62));  // no overflow
  return last_.steady;
}

}  // namespace sim
