#include "sim/drive.h"

#include <stdexcept>

#include "sim/biparabolic.h"
#include "sim/sawtooth.h"
#include "sim/sine.h"
#include "sim/static_wall.h"
#include "sim/thermal_wall.h"

namespace sim {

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
