// The exact sine drive: s(t) = -b cos(2 pi t / T) (phase 0 is perigee, as for every law). No
// closed-form collision time: the earliest root of the ball-wall gap g is found by safe steps.
// With |g''| <= A = b (2 pi / T)^2 + |g_z| (the wall's largest acceleration, and gravity's), the parabola g(t) + g'(t) u - A u^2 / 2 bounds g from below,
// so no root lies before its first zero: stepping there never skips one. A contact is declared
// once the gap is below the tolerance while closing; the time error is then at most tolerance
// over the closing speed. A tolerance below the resolution of the heights (a few ulps) is raised
// to it.
#pragma once

#include "sim/wall_law.h"

namespace sim {

class Sine final : public WallLaw {
 public:
  Sine(WallContact contact, double amplitude, double period, double e_wall, double tolerance = 1e-12);
  std::string_view name() const override { return "sine"; }
  double offset(double t) const override;
  double speed(double t) const override;
  double phase(double t) const override;
  double reach() const override { return b_; }
  double speed_range() const override { return 2.0 * b_ * omega_; }  // ds/dt = b omega sin(omega t)
  double period() const override { return period_; }
  double acceleration_bound() const override { return b_ * omega_ * omega_; }

  void apply(Vec3& v, double t, Side side, Rng& rng) const override;

  double tolerance() const { return tolerance_; }

 private:
  double search(double z, double vz, double gz, double t, double horizon, Side side) const override;
  double b_, period_, omega_, e_wall_, tolerance_;
};

}  // namespace sim
