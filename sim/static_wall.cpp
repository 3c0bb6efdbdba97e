#include "sim/static_wall.h"

#include <cmath>

#include "sim/roots.h"

namespace sim {

double FixedWalls::phase(double t) const {
  const double x = t / period_;
  const double f = x - std::floor(x);
  return f < 1.0 ? f : 0.0;
}

double FixedWalls::search(double z, double vz, double gz, double t, double horizon, Side side) const {
  const bool lower = side == Side::Lower;
  const double c = lower ? z - contact_.lo : contact_.hi - z;  // gap
  const double b = lower ? vz : -vz;                          // its rate of change
  const double a = lower ? 0.5 * gz : -0.5 * gz;              // half its second derivative
  const double u = first_contact(c, b, a, horizon - t);
  return u == kInf ? kInf : t + u;
}

}  // namespace sim
