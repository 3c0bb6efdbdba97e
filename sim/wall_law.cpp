#include "sim/wall_law.h"

namespace sim {

double WallLaw::envelope_horizon(double z, double vz, double t, Side side) const {
  const double r = reach();
  // Work along the outward normal of the wall: positive d means into the cell.
  const bool lower = side == Side::Lower;
  const double plane = lower ? contact_.lo : contact_.hi;
  const double d = lower ? z - plane : plane - z;  // distance to the rest plane
  const double u = lower ? vz : -vz;               // speed away from the wall
  const double margin = 1e-9 * period();
  if (u > 0.0) {
    if (d > r) return kInf;  // moving away and already beyond the wall's reach
    return t + (r - d) / u + margin;
  }
  if (u < 0.0) return t + (d + r) / -u + margin;
  return d > r ? kInf : t + period() + margin;
}

}  // namespace sim
