#include "app/scene/drive_reader.h"

#include <cmath>

#include "app/scene/text.h"

namespace app {
namespace {

constexpr double kInf = sim::kInf;

// The walls the resting-contact guard acts on: moving walls (a ball leaves at least at
// wall_rest_speed), under gravity fixed walls that reflect (a ball slower stays at rest), and
// under g-jitter every wall that reflects (in the frame that falls with it, the walls move).
bool guarded(const sim::DriveParams& d, const sim::GasParams& g) {
  return sim::moves(d.law) || (d.law == sim::Law::Static && (g.gravity != 0.0 || !g.jitter.empty()));
}

bool asymmetric(sim::Law law) { return law == sim::Law::Sawtooth || law == sim::Law::Biparabolic; }

// "law = "sawtooth"", for the messages.
std::string law_is(sim::Law law) { return "law = \"" + sim::law_name(law) + "\""; }

std::string only(const std::string& laws, sim::Law law) {
  return "applies to " + laws + " only, not to " + law_is(law);
}

// Each law's own keys: the saw-tooth's and the bi-parabola's asymmetry, the thermal walls'
// temperatures, the sine's contact tolerance.
void read_law_keys(Section& d, sim::DriveParams& p) {
  if (asymmetric(p.law)) p.asymmetry = d.number("asymmetry", 0.5, {0.0, 1.0, true, true});
  else d.applies_not("asymmetry", only("the saw-tooth and the bi-parabola (law = \"sawtooth\", \"biparabolic\")", p.law));
  if (p.law == sim::Law::Thermal) {
    const double ve2 = p.v_scale() * p.v_scale();
    p.t_lower = d.number("T0", ve2, {0.0, kInf, true});
    p.t_upper = d.number("T1", 2.0 * p.t_lower, {0.0, kInf, true});
  } else {
    for (const char* key : {"T0", "T1"}) d.applies_not(key, only("thermal walls (law = \"thermal\")", p.law));
  }
  if (p.law == sim::Law::Sine) p.sine_tolerance = d.number("tolerance", 1e-12, {0.0, 1e-3, true, false});
  else d.applies_not("tolerance", only("the sine (law = \"sine\")", p.law));
}

}  // namespace

void read_drive(Section& d, double lz, sim::DriveParams& p, std::string& mode) {
  p.law = sim::law_from_name(d.choice("law", "sawtooth", sim::law_names()));
  p.amplitude = d.number("amplitude", 1.0, {0.0, lz / 4.0, true, false});
  p.period = d.number("period", 4.0, {0.0, kInf, true});
  read_law_keys(d, p);
  mode = d.choice("mode", "rigid", {"rigid"});
}

// Rough spheres (sim/rough.h): the tangential restitutions, and the moment of inertia when any
// contact turns the balls.
void read_rough_keys(Section& gas, const sim::DriveParams& d, sim::Roughness& r) {
  r.beta = gas.number("beta", -1.0, {-1.0, 1.0});
  r.beta_side = gas.number("beta_side", -1.0, {-1.0, 1.0});
  if (d.law != sim::Law::Thermal) r.beta_wall = gas.number("beta_wall", -1.0, {-1.0, 1.0});
  else gas.applies_not("beta_wall", "applies to walls that reflect, not to thermal walls (law = \"thermal\"), which re-emit the spin at their temperature");
  if (r.any()) r.q = gas.number("inertia_q", 0.4, {0.0, 1.0, true, false});
  else gas.applies_not("inertia_q", "applies to rough gases only (gas.beta, gas.beta_wall or gas.beta_side above -1)");
}

void read_wall_keys(Section& gas, Section& drive, sim::GasParams& g, sim::DriveParams& d) {
  const double ve = d.v_scale();
  if (d.law != sim::Law::Thermal) d.e_wall = gas.number("e_wall", 1.0, {0.0, 1.0, true, false});
  else gas.applies_not("e_wall", "applies to walls that reflect, not to thermal walls (law = \"thermal\"), which re-emit");
  // The default is kept where the key does not apply: the kernel's state is the same either way.
  g.wall_rest_speed = 1e-3 * (ve > 0 ? ve : 1.0);
  if (guarded(d, g)) g.wall_rest_speed = gas.number("wall_rest_speed", g.wall_rest_speed, {0.0, kInf});
  else gas.applies_not("wall_rest_speed", only("moving walls (law = \"sawtooth\", \"biparabolic\", \"sine\") and fixed walls under gravity or g-jitter", d.law));
  // Without the guard a ball that loses speed on every hit of a moving wall (or of a fixed floor
  // under gravity) settles on it in ever shorter bounces (a Zeno cascade that never ends):
  // refused rather than stopped later.
  if (guarded(d, g) && g.wall_rest_speed == 0.0 && d.e_wall < 1.0)
    gas.fail("wall_rest_speed", "must be > 0 with gas.e_wall < 1 on a " +
                                    std::string(sim::moves(d.law) ? "moving wall" : g.jitter.empty() ? "fixed floor under gravity" : "fixed wall under g-jitter") +
                                    " (e_wall = " + fmt("%g", d.e_wall) +
                                    "): a ball would settle on the wall in ever shorter bounces; the default is 1e-3 V_e");
  if (sim::moves(d.law) && d.amplitude == 0.0)
    drive.fail("amplitude", "must be > 0 for a moving wall (use law = \"static\" for fixed walls)");
  read_rough_keys(gas, d, g.rough);
}

void read_gravity(Section& gravity, const sim::DriveParams& d, sim::GasParams& g) {
  if (gravity.has("g") && gravity.has("gamma"))
    gravity.fail("gamma", "give gravity.g or gravity.gamma, not both");
  if (gravity.has("gamma")) {
    if (!sim::moves(d.law))
      gravity.fail("gamma", "Γ = b ω² / |g| needs a moving wall, not " + law_is(d.law) + ": give gravity.g");
    const double gamma = gravity.number("gamma", 1.0, {0.0, kInf, true});
    const double omega = 2.0 * std::acos(-1.0) / d.period;
    g.gravity = -d.amplitude * omega * omega / gamma;
  } else {
    const toml::node* given = gravity.get("g");
    if (given && given->is_floating_point() && !std::isfinite(given->as_floating_point()->get()))
      gravity.fail("g", "must be a finite number");
    g.gravity = gravity.number("g", 0.0, {-kInf, kInf});
  }
}

void add_gravity(toml::table& t, const sim::GasParams& g) {
  if (g.gravity != 0.0) t.insert("gravity", toml::table{{"g", g.gravity}});
}

toml::table drive_table(const sim::DriveParams& d, const std::string& mode) {
  toml::table t{{"law", sim::law_name(d.law)}, {"amplitude", d.amplitude}, {"period", d.period}, {"mode", mode}};
  if (asymmetric(d.law)) t.insert("asymmetry", d.asymmetry);
  if (d.law == sim::Law::Thermal) t.insert("T0", d.t_lower), t.insert("T1", d.t_upper);
  if (d.law == sim::Law::Sine) t.insert("tolerance", d.sine_tolerance);
  return t;
}

void add_wall_keys(toml::table& gas, const sim::GasParams& g, const sim::DriveParams& d) {
  if (d.law != sim::Law::Thermal) gas.insert("e_wall", d.e_wall);
  if (guarded(d, g)) gas.insert("wall_rest_speed", g.wall_rest_speed);
  // A smooth gas says nothing of roughness: its resolved scene (and a sweep case's hash) is as before.
  if (g.rough.any()) {
    gas.insert("beta", g.rough.beta), gas.insert("beta_side", g.rough.beta_side);
    if (d.law != sim::Law::Thermal) gas.insert("beta_wall", g.rough.beta_wall);
    gas.insert("inertia_q", g.rough.q);
  }
}

std::string paper_drive_name(const sim::DriveParams& d) {
  const bool sym = std::abs(d.asymmetry - 0.5) < 1e-9;
  if (d.law == sim::Law::Sawtooth) return sym ? "ST Sym" : "ST Nsym";
  if (d.law == sim::Law::Biparabolic) return sym ? "BP Sym" : "BP Nsym";
  return sim::law_name(d.law);
}

}  // namespace app
