// Drive parameters as a scene gives them, and the factory that makes the wall law.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/wall_law.h"

namespace sim {

// The wall laws (PHYSICS.md): fixed walls, the paper's three moving laws, and thermal walls.
enum class Law { Static, Sawtooth, Biparabolic, Sine, Thermal };

// Each law's name in scenes and data files ("static", "sawtooth", "biparabolic", "sine",
// "thermal"), said once, in that order.
const std::vector<std::string>& law_names();
const std::string& law_name(Law law);
// Throws std::invalid_argument naming the law and the names allowed.
Law law_from_name(std::string_view name);
// The z walls move (saw-tooth, bi-parabola, sine); fixed and thermal walls do not.
bool moves(Law law);

struct DriveParams {
  Law law = Law::Sawtooth;
  double amplitude = 1.0;        // b
  double period = 4.0;           // T
  double asymmetry = 0.5;        // alpha; 0.5 is symmetric
  double t_lower = 1.0;          // T0, thermal only
  double t_upper = 2.0;          // T1, thermal only
  double e_wall = 1.0;
  double sine_tolerance = 1e-12;  // sine law: gap at which a closing ball counts as touching

  // The drive's speed scale V_e = 4b/T: the wall's mean speed over a period.
  double v_scale() const { return 4.0 * amplitude / period; }

  bool operator==(const DriveParams&) const = default;
};

// The fastest the z walls move, max |ds/dt|: the saw-tooth's faster leg 2b / (T min(α, 1 − α)),
// the bi-parabola's peak 8b/T, the sine's 2πb/T; 0 for fixed walls.
double max_wall_speed(const DriveParams& drive);

// Throws std::invalid_argument for an unknown law.
std::unique_ptr<WallLaw> make_wall_law(const DriveParams& drive, double box_height);

}  // namespace sim
