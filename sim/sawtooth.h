// The saw-tooth drive (paper: ST): wall speed +V1 for alpha T, then -V2 for (1 - alpha) T, with
// V1 tau1 = V2 tau2 = 2b. Phase 0 is perigee (s = -b).
#pragma once

#include "sim/piecewise_law.h"

namespace sim {

class Sawtooth final : public PiecewiseLaw {
 public:
  Sawtooth(WallContact contact, double amplitude, double period, double asymmetry, double e_wall);
  std::string_view name() const override { return "sawtooth"; }
  double apogee_phase() const override { return alpha_; }

 private:
  double alpha_;
};

}  // namespace sim
