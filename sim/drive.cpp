#include "sim/drive.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "sim/biparabolic.h"
#include "sim/sawtooth.h"
#include "sim/sine.h"
#include "sim/static_wall.h"
#include "sim/thermal_wall.h"

namespace sim {

double max_wall_speed(const DriveParams& d) {
  const double b = d.amplitude, t = d.period;
  if (d.law == "sawtooth") return 2.0 * b / (t * std::min(d.asymmetry, 1.0 - d.asymmetry));
  if (d.law == "biparabolic") return 8.0 * b / t;
  if (d.law == "sine") return 2.0 * std::numbers::pi * b / t;
  if (d.law == "static" || d.law == "thermal") return 0.0;
  throw std::invalid_argument("unknown drive law '" + d.law + "'");
}

std::unique_ptr<WallLaw> make_wall_law(const DriveParams& d, double box_height) {
  const WallContact contact{0.5, box_height - 0.5};
  if (d.law == "sawtooth")
    return std::make_unique<Sawtooth>(contact, d.amplitude, d.period, d.asymmetry, d.e_wall);
  if (d.law == "biparabolic")
    return std::make_unique<Biparabolic>(contact, d.amplitude, d.period, d.asymmetry, d.e_wall);
  if (d.law == "sine")
    return std::make_unique<Sine>(contact, d.amplitude, d.period, d.e_wall, d.sine_tolerance);
  if (d.law == "static") return std::make_unique<StaticWalls>(contact, d.period, d.e_wall);
  if (d.law == "thermal")
    return std::make_unique<ThermalWalls>(contact, d.period, d.t_lower, d.t_upper);
  throw std::invalid_argument("unknown drive law '" + d.law + "'");
}

}  // namespace sim
