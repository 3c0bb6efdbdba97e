#include "app/products/picture.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/scene/text.h"

namespace app {

CellState state_of(const sim::Frame& f, const sim::WallLaw& law) {
  CellState c;
  c.r = f.positions, c.v = f.velocities;
  c.time = f.time, c.phase = f.phase, c.offset = f.wall_offset;
  c.w = f.angular_velocities, c.q = f.orientations;
  // The drive's phase is that of the absolute time: look a little ahead along it.
  const double T = law.period();
  const double local = f.time - std::floor(f.time / T) * T;
  c.direction = law.offset(local + 0.01 * T) - f.wall_offset;
  return c;
}

namespace {

// A law's offset over one period, 65 points, in units of its reach ([-1, 1]).
std::vector<double> drive_curve(const sim::WallLaw& law) {
  const double reach = law.reach() > 0 ? law.reach() : 1.0;
  std::vector<double> out;
  for (int k = 0; k <= 64; ++k) out.push_back(law.offset(k / 64.0 * law.period()) / reach);
  return out;
}

// The text (bottom left) and the phase inset. The time in drive periods, the simulated time
// beside it; a phase, a perigee or apogee, and the inset only where the walls move (not static or
// thermal ones); in a picture of several cells each has its own inset by its caption instead.
void add_text(const Scene& scene, const std::vector<const sim::WallLaw*>& laws, const std::vector<CellState>& cells,
              const std::string& moment, render::Picture& p) {
  const CellScene& c0 = scene.cells[0];
  const CellState& k0 = cells[0];
  const sim::WallLaw& law = *laws[0];
  const bool moving = sim::moves(c0.drive.law);
  const std::string when = !moving || moment.empty() || moment[0] == 't' ? "" : " (" + moment + ")";
  const std::string time = moving ? "t / T = " + fmt("%.2f", k0.time / law.period()) + ", t = " + fmt("%.2f", k0.time)
                                  : "t = " + fmt("%.2f", k0.time);
  if (cells.size() > 1) {
    p.text.push_back(time + when);
  } else {
    p.text.push_back(time + (moving ? "   phase " + fmt("%.2f", k0.phase) : "") + when);
    p.text.push_back("e = " + fmt("%g", c0.gas.e) + "   " + sim::law_name(c0.drive.law) + "   V_e = " +
                     fmt("%g", c0.drive.v_scale()));
  }
  if (!moving || cells.size() > 1) return;
  // The phase indicator: the drive over one period, a dot at the present.
  p.drive_curve = drive_curve(law);
  p.phase = k0.phase;
}

}  // namespace

Eigen::Quaterniond stored_orientation(const double* q, const std::string& what) {
  const Eigen::Quaterniond o(q[0], q[1], q[2], q[3]);
  if (!(std::abs(o.norm() - 1.0) < 1e-6)) throw std::runtime_error(what + " is not a unit quaternion");
  return o;
}

render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<const sim::WallLaw*>& laws,
                           const std::vector<CellState>& cells, const std::string& moment) {
  render::Picture p;
  p.width = look.width, p.height = look.height, p.samples = look.samples;
  p.camera = look.camera;
  p.style.color_by = look.color;
  p.style.color_range = look.color_range;
  p.style.lighting = look.lighting;
  p.style.labels = look.labels;
  p.style.legend = look.legend;
  p.style.scale_bar = look.scale_bar;
  const render::ColorBy by = look.color;
  // Speeds in V_e, spins in V_e / D (D = 1): the first cell's V_e.
  p.style.legend_title = by == render::ColorBy::Vz      ? "V_z / V_e"
                         : by == render::ColorBy::Spin  ? "|ω| D / V_e"
                         : by == render::ColorBy::SpinX ? "ω_x D / V_e"
                                                        : "|V| / V_e";
  p.style.color_unit = scene.cells.empty() ? 1.0 : scene.cells[0].drive.v_scale();
  p.style.marking = look.marking.value_or(false);
  for (size_t i = 0; i < cells.size(); ++i) {
    const CellState& c = cells[i];
    render::CellView v;
    v.box = scene.cells[i].gas.box;
    v.wall_offset = c.offset;
    v.wall_speed = c.direction;
    v.reach = laws[i]->reach();
    v.gravity = scene.cells[i].gas.gravity;
    v.positions = c.r;
    v.velocities = c.v;
    v.angular_velocities = c.w;
    v.orientations = c.q;
    v.label = scene.cells[i].label;
    // Several cells: each says its own drive and, where its walls move, its phase above it.
    if (look.overlay && cells.size() > 1)
      v.caption = sim::law_name(scene.cells[i].drive.law) + "   e = " + fmt("%g", scene.cells[i].gas.e) +
                  "   N = " + std::to_string(scene.cells[i].gas.n) +
                  (sim::moves(scene.cells[i].drive.law) ? "   phase " + fmt("%.2f", c.phase < 0.995 ? c.phase : 0.0) : "");
    if (look.overlay && cells.size() > 1 && sim::moves(scene.cells[i].drive.law)) {
      v.drive_curve = drive_curve(*laws[i]);
      v.phase = c.phase;
    }
    p.cells.push_back(v);
  }
  if (look.overlay && !cells.empty()) add_text(scene, laws, cells, moment, p);
  return p;
}

render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<sim::Kernel*>& kernels,
                           const std::vector<CellState>& cells, const std::string& moment) {
  std::vector<const sim::WallLaw*> laws;
  for (const sim::Kernel* k : kernels) laws.push_back(&k->law());
  return picture_of(scene, look, laws, cells, moment);
}

render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<sim::Kernel*>& kernels,
                           const std::vector<sim::Frame>& frames, const std::string& moment) {
  std::vector<CellState> cells;
  for (size_t i = 0; i < frames.size(); ++i) cells.push_back(state_of(frames[i], kernels[i]->law()));
  return picture_of(scene, look, kernels, cells, moment);
}

}  // namespace app
