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
  Ticks t;
  t.lo = std::floor(lo / step + 1e-9) * step;
  t.hi = std::ceil(hi / step - 1e-9) * step;
  const int n = static_cast<int>(std::llround((t.hi - t.lo) / step));
  for (int k = 0; k <= n; ++k) {
    const double x = t.lo + k * step;
    t.major.push_back(x);
    t.labels.push_back(label(x, step));
  }
  // Minor ticks: 5 per major step for steps 1 and 5 (x10^k), 4 for 2.
  const double f = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const int sub = std::abs(f - 2.0) < 1e-6 ? 4 : 5;
  for (int k = 0; k < n; ++k)
    for (int j = 1; j < sub; ++j) t.minor.push_back(t.lo + (k + double(j) / sub) * step);
  return t;
}

Ticks log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !std::isfinite(lo)) lo = hi > 0 ? hi / 10.0 : 1.0;
  if (!(hi > 0.0) || !std::isfinite(hi)) hi = lo * 10.0;
  if (lo > hi) std::swap(lo, hi);
  int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (k1 <= k0) k1 = k0 + 1;
  // Many decades: label every few.
  const int every = std::max(1, (k1 - k0 + 7) / 8);
  Ticks t;
  t.lo = std::pow(10.0, k0);
  t.hi = std::pow(10.0, k1);
  for (int k = k0; k <= k1; ++k) {
    if ((k - k0) % every) {
      t.minor.push_back(std::pow(10.0, k));
      continue;
    }
    t.major.push_back(std::pow(10.0, k));
    t.labels.push_back("10^{" + std::string(k < 0 ? "\u2212" : "") + std::to_string(std::abs(k)) + "}");
  }
  if (every == 1)
    for (int k = k0; k < k1; ++k)
      for (int m = 2; m <= 9; ++m) t.minor.push_back(m * std::pow(10.0, k));
  return t;
}

}  // namespace render
