#include "render/ticks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace render {
namespace {

// The nice step (1, 2 or 5 times a power of ten) nearest above raw.
double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * p;
}

std::string label(double x, double step) {
  // As many decimals as the step needs, no "-0".
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(x) < step * 1e-9) x = 0.0;
  char buf[64];
  if (std::abs(x) >= 1e6 || (std::abs(x) < 1e-4 && x != 0.0))
    std::snprintf(buf, sizeof buf, "%.3g", x);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  // A typeset minus sign (U+2212), not a hyphen.
  std::string out = buf;
  for (size_t at = out.find('-'); at != std::string::npos; at = out.find('-', at + 3)) out.replace(at, 1, "\u2212");
  return out;
}

}  // namespace

Ticks linear_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= std::abs(hi) * 1e-12 || hi == lo) {
    // A single value: a range around it.
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad, hi += pad;
  }
  const double step = nice_step((hi - lo) / std::max(1, target));
  // Minor ticks: 5 per major step for steps 1 and 5 (x10^k), 4 for 2.
  const double f = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const int sub = std::abs(f - 2.0) < 1e-6 ? 4 : 5;
  const double minor = step / sub;
  // The range snaps outward to the nearest minor ticks (not majors: no empty margin of a step).
  const long long m0 = static_cast<long long>(std::floor(lo / minor + 1e-9));
  const long long m1 = static_cast<long long>(std::ceil(hi / minor - 1e-9));
  Ticks t;
  t.lo = static_cast<double>(m0) * step / sub;
  t.hi = static_cast<double>(m1) * step / sub;
  for (long long m = m0; m <= m1; ++m) {
    const double x = static_cast<double>(m) * step / sub;
    // Every sub-th minor tick is a major one, labelled.
    if (((m % sub) + sub) % sub == 0) {
      t.major.push_back(x);
      t.labels.push_back(label(x, step));
    } else {
      t.minor.push_back(x);
    }
  }
  return t;
}

Ticks log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !std::isfinite(lo)) lo = hi > 0 ? hi / 10.0 : 1.0;
  if (!(hi > 0.0) || !std::isfinite(hi)) hi = lo * 10.0;
  if (lo > hi) std::swap(lo, hi);
  int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (k1 <= k0) k1 = k0 + 1;
  Ticks t;
  // The ends at 1, 2 or 5 times a power of ten just outside the data (not a near-empty decade
  // for a peak at 1.02), unless fewer than two decades would then be labelled.
  t.lo = std::pow(10.0, k0), t.hi = std::pow(10.0, k1);
  double nice_lo = t.lo, nice_hi = t.hi;
  for (double m : {2.0, 5.0})
    if (m * std::pow(10.0, k0) <= lo * (1 + 1e-12)) nice_lo = m * std::pow(10.0, k0);
  for (double m : {5.0, 2.0})
    if (m * std::pow(10.0, k1 - 1) >= hi * (1 - 1e-12)) nice_hi = m * std::pow(10.0, k1 - 1);
  const int d0 = nice_lo > t.lo ? k0 + 1 : k0, d1 = nice_hi < t.hi ? k1 - 1 : k1;  // decades inside
  if (d1 > d0) t.lo = nice_lo, t.hi = nice_hi, k0 = d0, k1 = d1;
  // Many decades: label every few.
  const int every = std::max(1, (k1 - k0 + 7) / 8);
  for (int k = k0; k <= k1; ++k) {
    if ((k - k0) % every) {
      t.minor.push_back(std::pow(10.0, k));
      continue;
    }
    t.major.push_back(std::pow(10.0, k));
    t.labels.push_back("10^{" + std::string(k < 0 ? "\u2212" : "") + std::to_string(std::abs(k)) + "}");
  }
  // 2..9 times each decade, inside the ends (also in the part-decades beyond the labelled ones).
  if (every == 1)
    for (int k = k0 - 1; k <= k1; ++k)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, k);
        if (v >= t.lo * (1 - 1e-12) && v <= t.hi * (1 + 1e-12)) t.minor.push_back(v);
      }
  return t;
}

}  // namespace render
