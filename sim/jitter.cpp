#include "sim/jitter.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/rng.h"

namespace sim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

std::vector<Tone> band_limited(double rms, double f_lo, double f_hi, int count, uint64_t seed) {
  if (!(rms >= 0.0 && std::isfinite(rms))) throw std::invalid_argument("jitter rms must be finite and not negative");
  if (!(f_lo > 0.0 && f_hi > f_lo && std::isfinite(f_hi))) throw std::invalid_argument("jitter band must be 0 < f_lo < f_hi");
  if (count < 1) throw std::invalid_argument("jitter needs at least one tone");
  Rng rng(seed);
  const double width = (f_hi - f_lo) / count;
  // Equal amplitudes: the mean square of a sum of tones is the sum of a^2 / 2.
  const double a = rms * std::sqrt(2.0 / count);
  std::vector<Tone> tones(count);
  for (int k = 0; k < count; ++k) {
    const double f = f_lo + (k + rng.uniform()) * width;  // one tone per part of the band
    const double p = kTwoPi * rng.uniform();
    tones[k] = {a, f, p};
  }
  return tones;
}

void check_tones(const std::vector<Tone>& tones) {
  for (const Tone& t : tones) {
    if (!(t.amplitude >= 0.0 && std::isfinite(t.amplitude))) throw std::invalid_argument("jitter amplitude must be finite and not negative");
    if (!(t.frequency > 0.0 && std::isfinite(t.frequency))) throw std::invalid_argument("jitter frequency must be positive and finite");
    if (!std::isfinite(t.phase)) throw std::invalid_argument("jitter phase must be finite");
  }
}

Jitter::Jitter(std::vector<Tone> tones) : tones_(std::move(tones)) {
  check_tones(tones_);
  for (const Tone& t : tones_) {
    const double w = kTwoPi * t.frequency;
    omega_.push_back(w);
    bound_ += t.amplitude;
    reach_ += t.amplitude / (w * w);
    rate_range_ += 2.0 * t.amplitude / w;
  }
  set_epoch(0.0);
}

void Jitter::set_epoch(double epoch) {
  start_.resize(tones_.size());
  for (size_t k = 0; k < tones_.size(); ++k) start_[k] = std::remainder(omega_[k] * epoch + tones_[k].phase, kTwoPi);
}

double Jitter::acceleration(double t) const {
  double j = 0.0;
  for (size_t k = 0; k < tones_.size(); ++k) j += tones_[k].amplitude * std::sin(omega_[k] * t + start_[k]);
  return j;
}

double Jitter::shift(double t) const {
  double d = 0.0;  // d = -sum a / w^2 sin(w t + p)
  for (size_t k = 0; k < tones_.size(); ++k)
    d -= tones_[k].amplitude / (omega_[k] * omega_[k]) * std::sin(omega_[k] * t + start_[k]);
  return d;
}

double Jitter::shift_rate(double t) const {
  double v = 0.0;  // d' = -sum a / w cos(w t + p)
  for (size_t k = 0; k < tones_.size(); ++k) v -= tones_[k].amplitude / omega_[k] * std::cos(omega_[k] * t + start_[k]);
  return v;
}

void Jitter::shift_and_rate(double t, double& d, double& v) const {
  d = 0.0, v = 0.0;
  for (size_t k = 0; k < tones_.size(); ++k) {
    const double x = omega_[k] * t + start_[k], a = tones_[k].amplitude / omega_[k];
    d -= a / omega_[k] * std::sin(x);
    v -= a * std::cos(x);
  }
}

}  // namespace sim
