// Fixed z walls (s = 0). StaticWalls reflects with e_wall (elastic by default); ThermalWalls
// (thermal_wall.h) re-emits. Both share the fixed-wall collision time.
#pragma once

#include "sim/wall_law.h"

namespace sim {

class FixedWalls : public WallLaw {
 public:
  double offset(double) const override { return 0.0; }
  double speed(double) const override { return 0.0; }
  double phase(double t) const override;
  double reach() const override { return 0.0; }
  double speed_range() const override { return 0.0; }
  double period() const override { return period_; }
  double acceleration_bound() const override { return 0.0; }

 protected:
  double search(double z, double vz, double gz, double t, double horizon, Side side) const override;
  FixedWalls(WallContact contact, double period) : WallLaw(contact), period_(period) {}

 private:
  double period_;
};

class StaticWalls final : public FixedWalls {
 public:
  StaticWalls(WallContact contact, double period, double e_wall)
      : FixedWalls(contact, period), e_wall_(e_wall) {}
  std::string_view name() const override { return "static"; }
  void apply(Vec3& v, double, Side, Rng&) const override { v.z() = -e_wall_ * v.z(); }

 private:
  double e_wall_;
};

}  // namespace sim
