#include "sim/sine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/safe_steps.h"

namespace sim {

Sine::Sine(WallContact contact, double amplitude, double period, double e_wall, double tolerance)
    : WallLaw(contact), b_(amplitude), period_(period), omega_(2.0 * std::numbers::pi / period),
      e_wall_(e_wall), tolerance_(tolerance) {
  if (!(period > 0.0)) throw std::invalid_argument("drive period must be positive");
  if (!(tolerance > 0.0)) throw std::invalid_argument("sine root tolerance must be positive");
}

double Sine::offset(double t) const { return -b_ * std::cos(omega_ * t); }
double Sine::speed(double t) const { return b_ * omega_ * std::sin(omega_ * t); }

double Sine::phase(double t) const {
  const double x = t / period_;
  const double f = x - std::floor(x);
  return f < 1.0 ? f : 0.0;
}

double Sine::search(double z, double vz, double gz, double t, double horizon, Side side) const {
  const Envelope band = envelope(z, vz, gz, t, side);
  if (band.search == kInf) return kInf;
  // Past reach_end the ball's line is out of the wall's reach (the slack beyond is for rounding).
  const double reach_end = std::min(horizon, band.reach_end);
  horizon = std::min(horizon, band.search);
  const bool lower = side == Side::Lower;
  const double a = b_ * omega_ * omega_ + std::abs(gz);  // bound on |g''|
  // The gap and its rate at time t + u (the ball's flight a parabola under gravity).
  auto gap = [&](double u, double* rate) {
    const double s = offset(t + u), w = speed(t + u);
    const double zb = gz == 0.0 ? z + vz * u : z + (vz + 0.5 * gz * u) * u;
    const double vb = gz == 0.0 ? vz : vz + gz * u;
    *rate = lower ? vb - w : w - vb;
    return lower ? zb - (s + contact_.lo) : (s + contact_.hi) - zb;
  };
  double u = 0.0, rate = 0.0;
  double g = gap(0.0, &rate);
  if (g <= 0.0 && rate < 0.0) return t;  // overlapping and closing: now
  if (g < 0.0) g = 0.0;                  // leaving a contact: rounding below zero
  // Nothing can touch the ball before it reaches the band the wall sweeps: start there. Stepping
  // the bound instead costs a few steps per period, for as many periods as a slow ball takes to
  // come near (millions: the search ran out of steps).
  const double entry = band_entry(z, vz, gz, t, side);
  if (entry > horizon) return kInf;
  // The wall sweeps the whole band once a period: a ball in it is touched within a period, or
  // gets out of the band first (then the envelope's horizon comes sooner). None found by then
  // with the horizon later: the clock could not resolve the wall's motion there.
  const double last = entry + period_ * (1.0 + 1e-6);
  const double span = std::min(horizon, last) - t;
  if (entry > t) {
    u = entry - t;
    g = std::max(0.0, gap(u, &rate));
  }
  // The gap cannot be resolved below a few ulps of the heights it is computed from.
  const double tol = std::max(tolerance_, resolution(z));
  const auto no_break = [](double) { return kInf; };  // the sine's speed is smooth
  const SafeStepEnd end = safe_steps(gap, no_break, u, g, rate, span, a, tol, period_);
  switch (end.kind) {
    case SafeStepEnd::Kind::Root: return t + end.u;
    case SafeStepEnd::Kind::Beyond:
      if (reach_end > last) unresolvable(t + end.u, end.u);
      return kInf;
    case SafeStepEnd::Kind::Unresolvable: unresolvable(t + end.u, end.u);
    case SafeStepEnd::Kind::Diverged: break;
  }
  throw std::logic_error("sine wall: root search did not converge");
}

void Sine::apply(Vec3& v, double t, Side, Rng&) const {
  const double w = speed(t);
  v.z() = w - e_wall_ * (v.z() - w);
}

}  // namespace sim
