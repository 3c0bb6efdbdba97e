// The bi-parabolic drive (paper: BP): acceleration +G1 for tau1 = alpha T, -G2 for tau2, speed
// continuous between -V and +V, V = 8b/T, G1 = 2V/tau1, G2 = 2V/tau2. Phase 0 is perigee (s = -b,
// speed 0, in the middle of the +G1 stretch), phase 1/2 apogee.
#pragma once

#include "sim/piecewise_law.h"

namespace sim {

class Biparabolic final : public PiecewiseLaw {
 public:
  Biparabolic(WallContact contact, double amplitude, double period, double asymmetry,
              double e_wall);
  std::string_view name() const override { return "biparabolic"; }
};

}  // namespace sim
