// Thermal walls: static, the lower at temperature T0 and the upper at T1. A ball that meets one is
// re-emitted with tangential components drawn from N(0, T_w) and a normal speed from the flux
// (Rayleigh) law |vz| = sqrt(-2 T_w ln(1 - u)).
#pragma once

#include "sim/static_wall.h"

namespace sim {

class ThermalWalls final : public FixedWalls {
 public:
  ThermalWalls(WallContact contact, double period, double t_lower, double t_upper)
      : FixedWalls(contact, period), t_lower_(t_lower), t_upper_(t_upper) {}
  std::string_view name() const override { return "thermal"; }
  void apply(Vec3& v, double t, Side side, Rng& rng) const override;

  double temperature(Side side) const { return side == Side::Lower ? t_lower_ : t_upper_; }

 private:
  double t_lower_, t_upper_;
};

}  // namespace sim
