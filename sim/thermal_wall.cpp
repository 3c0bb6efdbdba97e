#include "sim/thermal_wall.h"

#include <cmath>

namespace sim {

void ThermalWalls::apply(Vec3& v, double, Side side, Rng& rng) const {
  const double tw = temperature(side);
  const double sigma = std::sqrt(tw);
  v.x() = sigma * rng.normal();
  v.y() = sigma * rng.normal();
  // Flux-weighted normal speed, pointing into the cell.
  const double speed = std::sqrt(-2.0 * tw * std::log(1.0 - rng.uniform()));
  v.z() = side == Side::Lower ? speed : -speed;
}

}  // namespace sim
