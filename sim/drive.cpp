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
namespace {

struct LawEntry {
  Law law;
  const char* name;
  bool moving;
};

const LawEntry kLaws[] = {{Law::Static, "static", false},
                          {Law::Sawtooth, "sawtooth", true},
                          {Law::Biparabolic, "biparabolic", true},
                          {Law::Sine, "sine", true},
                          {Law::Thermal, "thermal", false}};

const LawEntry& entry(Law law) {
  for (const LawEntry& e : kLaws)
    if (e.law == law) return e;
  throw std::invalid_argument("unknown drive law " + std::to_string(static_cast<int>(law)));
}

}  // namespace

const std::vector<std::string>& law_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const LawEntry& e : kLaws) out.push_back(e.name);
    return out;
  }();
  return names;
}

const std::string& law_name(Law law) { return law_names()[&entry(law) - kLaws]; }

Law law_from_name(std::string_view name) {
  for (const LawEntry& e : kLaws)
    if (name == e.name) return e.law;
  std::string allowed;
  for (const LawEntry& e : kLaws) allowed += std::string(allowed.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown drive law '" + std::string(name) + "' (allowed: " + allowed + ")");
}

bool moves(Law law) { return entry(law).moving; }

double max_wall_speed(const DriveParams& d) {
  const double b = d.amplitude, t = d.period;
  switch (d.law) {
    case Law::Sawtooth: return 2.0 * b / (t * std::min(d.asymmetry, 1.0 - d.asymmetry));
    case Law::Biparabolic: return 8.0 * b / t;
    case Law::Sine: return 2.0 * std::numbers::pi * b / t;
    case Law::Static:
    case Law::Thermal: return 0.0;
  }
  throw std::invalid_argument("unknown drive law");
}

std::unique_ptr<WallLaw> make_wall_law(const DriveParams& d, double box_height) {
  const WallContact contact{0.5, box_height - 0.5};
  switch (d.law) {
    case Law::Sawtooth: return std::make_unique<Sawtooth>(contact, d.amplitude, d.period, d.asymmetry, d.e_wall);
    case Law::Biparabolic:
      return std::make_unique<Biparabolic>(contact, d.amplitude, d.period, d.asymmetry, d.e_wall);
    case Law::Sine: return std::make_unique<Sine>(contact, d.amplitude, d.period, d.e_wall, d.sine_tolerance);
    case Law::Static: return std::make_unique<StaticWalls>(contact, d.period, d.e_wall);
    case Law::Thermal: return std::make_unique<ThermalWalls>(contact, d.period, d.t_lower, d.t_upper);
  }
  throw std::invalid_argument("unknown drive law");
}

}  // namespace sim
