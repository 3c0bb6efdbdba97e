#include "sim/jittered_wall.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/safe_steps.h"

namespace sim {

Jittered::Jittered(std::unique_ptr<WallLaw> drive, Jitter jitter)
    : WallLaw(drive->contact()), drive_(std::move(drive)), jitter_(std::move(jitter)) {}

void Jittered::apply(Vec3& v, double t, Side side, Rng& rng) const {
  // Into the cell's frame, the drive's rule there, and back.
  const double rate = jitter_.shift_rate(t);
  v.z() += rate;
  drive_->apply(v, t, side, rng);
  v.z() -= rate;
}

double Jittered::search(double z, double vz, double gz, double t, double horizon, Side side) const {
  // No root beyond the time the flight leaves the band the walls sweep, nor before it enters it.
  const Envelope band = envelope(z, vz, gz, t, side);
  if (band.search == kInf) return kInf;
  // A line at rest in the band stays in it: the envelope's one period is no bound here (the
  // jitter does not sweep the band each period); the kernel's horizon is.
  const bool stays = gz == 0.0 && vz == 0.0;
  horizon = stays ? horizon : std::min(horizon, band.search);
  const double entry = band_entry(z, vz, gz, t, side);
  if (entry > horizon) return kInf;
  const bool lower = side == Side::Lower;
  // The gap and its rate at time t + u.
  auto gap = [&](double u, double* rate) {
    double d = 0.0, dv = 0.0;
    jitter_.shift_and_rate(t + u, d, dv);
    const double s = drive_->offset(t + u) - d, w = drive_->speed(t + u) - dv;
    const double zb = z + (vz + 0.5 * gz * u) * u, vb = vz + gz * u;
    *rate = lower ? vb - w : w - vb;
    return lower ? zb - (s + contact_.lo) : (s + contact_.hi) - zb;
  };
  const auto next_break = [&](double u) { return drive_->next_break(t + u) - t; };
  const double u = entry - t;
  double rate = 0.0;
  double g = gap(u, &rate);
  if (g <= 0.0 && rate < 0.0) return t + u;  // overlapping and closing: now
  g = std::max(g, 0.0);                      // leaving a contact: rounding below zero
  const double a = acceleration_bound() + std::abs(gz);
  const double tol = std::max(kJitterTolerance, resolution(z));
  const SafeStepEnd end = safe_steps(gap, next_break, u, g, rate, horizon - t, a, tol, period());
  switch (end.kind) {
    case SafeStepEnd::Kind::Root: return t + end.u;
    case SafeStepEnd::Kind::Beyond: return kInf;
    case SafeStepEnd::Kind::Unresolvable: unresolvable(t + end.u, end.u);
    case SafeStepEnd::Kind::Diverged: break;
  }
  unresolvable(t + end.u, end.u);  // a million steps without a root or an end: the line at rest
}

}  // namespace sim
