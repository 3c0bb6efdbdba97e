#include "app/scene/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "app/scene/drive_reader.h"
#include "app/scene/file_hint.h"
#include "app/scene/figure_names.h"
#include "app/scene/param_reader.h"
#include "app/scene/text.h"
#include "sim/initial_state.h"
#include "sim/pdf_range.h"
#include "sim/snapshot_times.h"

namespace app {
namespace {

constexpr double kInf = sim::kInf;

// Whether a key component is a 1-based index (digits only): image.1.size.
bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Puts value at the dotted path under t, creating tables on the way; an array of tables takes a
// 1-based index as the next component (cell.2.gas.N), and the index one past its end adds a
// table to it (image.1.size in a scene without [[image]] makes its first).
void assign(toml::table& t, const std::vector<std::string>& path, size_t from, const toml::node& value,
            const std::string& where) {
  const std::string& head = path[from];
  if (head.empty()) throw SceneError(where + ": empty key component");
  if (from + 1 == path.size()) {
    t.insert_or_assign(head, value);
    return;
  }
  toml::node* n = t.get(head);
  if (!n && is_index(path[from + 1])) n = t.insert(head, toml::array{}).first->second.as_array();
  if (!n) n = t.insert(head, toml::table{}).first->second.as_table();
  if (toml::array* a = n->as_array()) {
    size_t k = 0;
    try {
      k = std::stoul(path[from + 1]);
    } catch (const std::exception&) {
      throw SceneError(where + ": " + head + " is a list of tables: give an index, " + head + ".1...");
    }
    const bool tables = std::all_of(a->begin(), a->end(), [](const toml::node& x) { return x.is_table(); });
    if (k == 0)
      throw SceneError(where + ": " + head + " counts from 1: " + head + ".1 is the first" +
                       (a->empty() ? " (and adds one: the scene has none)" : ""));
    if (k == a->size() + 1 && tables) a->push_back(toml::table{});
    if (k < 1 || k > a->size() || !a->get(k - 1)->is_table())
      throw SceneError(where + ": " + head + " has " + std::to_string(a->size()) + (a->size() == 1 ? " table" : " tables") + ", not " + path[from + 1] +
                       (tables ? " (" + head + "." + std::to_string(a->size() + 1) + " adds one)" : ""));
    if (from + 2 == path.size()) throw SceneError(where + ": cannot replace a whole table");
    assign(*a->get(k - 1)->as_table(), path, from + 2, value, where);
    return;
  }
  if (!n->is_table()) throw SceneError(where + ": " + head + " is not a table");
  assign(*n->as_table(), path, from + 1, value, where);
}

// Removes the value at the dotted path, where it is set (KEY=none): its default applies again.
void erase(toml::table& t, const std::vector<std::string>& path, size_t from) {
  toml::node* n = t.get(path[from]);
  if (!n) return;
  if (from + 1 == path.size()) {
    t.erase(path[from]);
    return;
  }
  if (toml::array* a = n->as_array()) {
    size_t k = 0;
    try {
      k = std::stoul(path[from + 1]);
    } catch (const std::exception&) {
      return;
    }
    if (k >= 1 && k <= a->size() && a->get(k - 1)->is_table() && from + 2 < path.size())
      erase(*a->get(k - 1)->as_table(), path, from + 2);
  } else if (n->is_table()) {
    erase(*n->as_table(), path, from + 1);
  }
}

// Without the spaces and tabs around it: "--set 'gas.N = 300'" is gas.N=300.
std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

void apply_override(toml::table& root, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(where + ": expected KEY=VALUE, e.g. gas.N=1200");
  const std::string key = trimmed(assignment.substr(0, eq)), text = trimmed(assignment.substr(eq + 1));
  if (key.empty()) throw SceneError(where + ": expected KEY=VALUE, e.g. gas.N=1200");
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text, std::string_view(where));
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};  // a bare word: a string
  }
  std::vector<std::string> path;
  std::string part;
  std::istringstream parts(key);
  while (std::getline(parts, part, '.')) path.push_back(part);
  if (path.empty() || key.back() == '.') throw SceneError(where + ": empty key component in " + key);
  // The bare word none unsets the key, in the scene's tables and in every cell's: its default
  // applies (for an optional key such as run.until_converged: off). "none", quoted, is a string.
  if (text == "none") {
    erase(root, path, 0);
    if (toml::array* cells = root.get("cell") ? root.get("cell")->as_array() : nullptr)
      for (auto& c : *cells)
        if (c.is_table()) erase(*c.as_table(), path, 0);
    return;
  }
  const toml::node& value = *parsed.get("v");
  // In a scene of several cells, gas.N (stats.bins) sets every cell: those that set it
  // themselves, and the scene's table for those that fall back on it.
  toml::array* cells = root.get("cell") ? root.get("cell")->as_array() : nullptr;
  const bool per_cell = path.size() >= 2 && (path[0] == "gas" || path[0] == "drive" ||
                                             path[0] == "run" || path[0] == "stats" ||
                                             path[0] == "gravity");
  auto sets_it = [&](toml::node& c) {
    const toml::table* t = c.as_table();
    const toml::node* sub = t ? t->get(path[0]) : nullptr;
    return sub && sub->is_table() && sub->as_table()->get(path[1]);
  };
  const bool every_cell_sets_it = cells && per_cell && !cells->empty() &&
                                  std::all_of(cells->begin(), cells->end(), sets_it);
  if (!every_cell_sets_it) assign(root, path, 0, value, where);
  if (cells && per_cell)
    for (auto& c : *cells)
      if (sets_it(c)) assign(*c.as_table(), path, 0, value, where);
}

std::string default_name(const std::string& file) {
  std::string stem = std::filesystem::path(file).stem().string();
  return stem.empty() ? "scene" : stem;
}

void read_gas(Section& gas, Section& drive, sim::GasParams& g, sim::DriveParams& d) {
  const int64_t cap = sim::max_balls(g.box);
  const std::string fits = "the most balls that fit in cell.size = [" + fmt("%g", g.box.x()) + ", " +
                           fmt("%g", g.box.y()) + ", " + fmt("%g", g.box.z()) + "]: a larger cell takes more";
  g.n = static_cast<int>(gas.integer("N", 1200 < cap ? 1200 : cap, 1, cap, fits));
  g.e = gas.number("e", 0.8, {0.0, 1.0, true, false});
  g.seed = static_cast<uint64_t>(gas.integer("seed", 1, 0, INT64_MAX));
  const double ve = d.v_scale();
  g.t_init = gas.number("T_init", ve > 0 ? ve * ve : 1.0, {0.0, kInf, true});
  g.tc = gas.number("tc", 1e-6, {0.0, kInf});
  read_wall_keys(gas, drive, g, d);
}

// A user's snapshot_dt that is a simple fraction p/q of a moving wall's period: the snapshots see
// only q phases of the drive. Allowed (a stroboscopic study may want it), but said.
void warn_if_locked(Section& r, const sim::DriveParams& drive, const RunSettings& run,
                    std::vector<std::string>& warnings) {
  if (run.sampling != Sampling::Time || !r.has("snapshot_dt") || !sim::moves(drive.law))
    return;
  const auto f = sim::locked_fraction(*run.snapshot_dt, drive.period);
  if (!f) return;
  const std::string fraction = std::to_string(f->p) + "/" + std::to_string(f->q);
  const std::string phases = f->q == 1 ? "only one phase of the drive (stroboscopic)"
                                       : "only " + std::to_string(f->q) + " phases of the drive";
  const std::string warning = r.located(
      "snapshot_dt", fraction + " of the drive period T = " + fmt("%g", drive.period) +
                         ": the snapshots see " + phases +
                         ", which biases time averages next to the walls (the cell-frame "
                         "flux does not vanish); leave it out for the default T/(9 + φ′) = " +
                         fmt("%.10g", sim::default_snapshot_dt(drive.period)) +
                         ", or use a spacing that is no simple fraction of T");
  if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end())
    warnings.push_back(warning);
}

// [render]: the backend, and the EGL device by index (an integer) or DRM node (a string).
void read_render(Section& r, RenderSettings& render) {
  render.backend = backend_names().value(r.choice("backend", "auto", backend_names().names()));
  const toml::node* device = r.get("device");
  if (!device) return;
  const std::string text = device->is_string() ? r.string("device", "")
                                               : std::to_string(r.integer("device", 0, 0, 1 << 20));
  const auto request = render::parse_device_request(text);
  if (!request) r.fail("device", "must be an EGL device's index (0, 1, ...) or its DRM node (\"/dev/dri/renderD128\")");
  if (render.backend == render::Backend::Osmesa || render.backend == render::Backend::Llvmpipe)
    r.fail("device", "chooses a GPU, and render.backend = \"" + backend_names().name(render.backend) + "\" draws in software");
  render.device = *request;
}

// run.warmup: "auto" by default where the walls give energy (moving or thermal) and balls
// collide; an integer counts collisions. run.warmup_cap goes with "auto".
void read_warmup(Section& r, int64_t n, const sim::DriveParams& drive, RunSettings& run) {
  const toml::node* warmup = r.get("warmup");
  if (warmup && warmup->is_string()) {
    if (r.string("warmup", "auto") != "auto") r.fail("warmup", "must be \"auto\" or an integer >= 0");
    run.warmup_auto = true;
  } else if (warmup) {
    run.warmup = r.integer("warmup", 0, 0, INT64_MAX / 2);
  } else {
    run.warmup_auto = drive.law != sim::Law::Static && n > 1;
  }
  if (n == 1 && (run.warmup > 0 || run.warmup_auto))
    r.fail("warmup", "counts ball-ball collisions, and a single ball has none: use run.warmup = 0");
  if (run.warmup_auto)
    run.warmup_cap = r.integer("warmup_cap", 1000, 1, INT64_MAX / 2 / std::max<int64_t>(n, 1));
  else
    r.applies_not("warmup_cap", "applies to run.warmup = \"auto\" only");
}

void read_run(Section& r, int64_t n, const sim::DriveParams& drive, const std::string& quality,
              RunSettings& run, std::vector<std::string>& warnings) {
  const double period = drive.period;
  run.time = r.optional_number("time", {0.0, kInf, true});
  // N = 1 has no ball-ball collisions: such a run stops on time (default 1000 periods). The
  // paper's length is 100 N collisions; a draft is 20 N.
  const int64_t per_ball = quality == "draft" ? 20 : 100;
  const int64_t default_collisions = run.time ? 0 : (n > 1 ? per_ball * n : 0);
  if (n == 1 && !run.time) run.time = 1000.0 * period;
  run.collisions = r.integer("collisions", default_collisions, 0, INT64_MAX / 2);
  // The same length per ball (a sweep over N at one length per ball): N times it, resolved.
  if (const auto per = r.optional_integer("collisions_per_ball", 1, INT64_MAX / 2 / std::max<int64_t>(n, 1))) {
    // Both in one place is a contradiction; a --set of it over a file's run.collisions wins (the
    // verdict suggests it so).
    if (r.has("collisions") && !(r.from_set("collisions_per_ball") && !r.from_set("collisions")))
      r.fail("collisions_per_ball", "give run.collisions or run.collisions_per_ball, not both");
    if (n == 1) r.fail("collisions_per_ball", "a single ball has no ball-ball collisions: use run.time");
    run.collisions = *per * n;
  }
  if (n == 1 && run.collisions > 0) r.fail("collisions", "a single ball has no ball-ball collisions: use run.time");
  if (run.collisions == 0 && !run.time) r.fail("collisions", "must be > 0 unless run.time is given");
  read_warmup(r, n, drive, run);
  run.sampling = sampling_names().value(r.choice("sampling", "collisions", sampling_names().names()));
  // Default N/10, but never longer than a short run.
  const int64_t every = std::max<int64_t>(1, n / 10);
  run.snapshot_every = run.collisions > 0 ? std::min<int64_t>(every, run.collisions) : every;
  if (run.sampling == Sampling::Collisions) {
    run.snapshot_every = r.integer("snapshot_every", run.snapshot_every, 1, INT64_MAX / 2);
    r.applies_not("snapshot_dt", "applies to sampling = \"time\" only, not to sampling = \"collisions\"");
  } else {
    run.snapshot_dt = r.optional_number("snapshot_dt", {0.0, kInf, true});
    r.applies_not("snapshot_every", "applies to sampling = \"collisions\" only, not to sampling = \"time\"");
  }
  // Default: T/(9 + φ′), which no fraction of T approximates well (sim/snapshot_times.h).
  if (run.sampling == Sampling::Time && !run.snapshot_dt)
    run.snapshot_dt = sim::default_snapshot_dt(period);
  warn_if_locked(r, drive, run, warnings);
  if (run.sampling == Sampling::Collisions && n == 1)
    r.fail("sampling", "a single ball has no collisions to count: use sampling = \"time\"");
  if (run.sampling == Sampling::Collisions && run.collisions > 0 && run.snapshot_every > run.collisions)
    r.fail("snapshot_every", "longer than the run (run.collisions = " +
                                 std::to_string(run.collisions) + ")");
  if (run.sampling == Sampling::Time && run.time && *run.snapshot_dt > *run.time)
    r.fail("snapshot_dt", "longer than the run (run.time)");
  run.until_converged = r.optional_number("until_converged", {0.0, kInf, true});
  if (n == 1 && run.until_converged)
    r.fail("until_converged", "needs ball-ball collisions, and a single ball has none: stop on run.time");
}

// One cell from its sections (each may fall back on the scene's).
CellScene read_cell(Section& where, Section& gas, Section& drive, Section& gravity, Section& run,
                    const sim::Vec3& box, const std::string& quality, std::string& mode,
                    std::vector<std::string>& warnings) {
  CellScene c;
  c.gas.box = box;
  read_drive(drive, box.z(), c.drive, mode);  // first: T_init defaults to V_e^2
  read_gravity(gravity, c.drive, c.gas);
  c.jitter = read_jitter(gravity);
  // Whether there is jitter decides which wall keys apply; a band's tones need the gas's seed.
  c.gas.jitter = jitter_tones(c.jitter, 0);
  read_gas(gas, drive, c.gas, c.drive);
  resolve_band_seeds(c.jitter, c.gas.seed);
  c.gas.jitter = jitter_tones(c.jitter, c.gas.seed);
  read_run(run, c.gas.n, c.drive, quality, c.run, warnings);
  c.label = where.string("label", "N = " + std::to_string(c.gas.n));
  return c;
}

sim::Vec3 read_size(Section& s) {
  const auto size = s.vec3("size", {20.0, 20.0, 60.0}, {2.0, 1e4});
  return sim::Vec3(size[0], size[1], size[2]);
}

// The paper's pdf positions: Fig. 3 (L/10, 3L/10, L/2, 7L/10, 9L/10) and Fig. 4a (L/30, L/10,
// L/6, 7L/30, 3L/10, 11L/30, 13L/30, L/2), merged and sorted.
std::vector<double> paper_pdf_positions(double lz) {
  return {lz / 30,      lz / 10,      lz / 6, 7 * lz / 30, 3 * lz / 10,
          11 * lz / 30, 13 * lz / 30, lz / 2, 7 * lz / 10, 9 * lz / 10};
}

// The scene's own [stats] keys, shared by every cell.
void read_shared_stats(Section& st, StatsSettings& out) {
  out.phase_bins = static_cast<int>(st.integer("phase_bins", 0, 0, 1000));
  out.blocks = static_cast<int>(st.integer("blocks", 10, 2, 1000));
  out.frame = frame_names().value(st.choice("frame", "lab", frame_names().names()));
}

// One cell's binning: bins and pdf positions from its own height, the speed range from its drive
// (sim/pdf_range.h), unless st (the scene's [stats], or a [[cell]]'s stats table falling back on
// it) gives them. `cell` names the cell in errors ("" for a scene of one).
void read_cell_stats(Section& st, const CellScene& c, const std::string& cell, StatsSettings& out) {
  const double lz = c.gas.box.z();
  const int default_bins = std::max(2, static_cast<int>(std::lround(lz - 1.0)));
  out.bins = static_cast<int>(st.integer("bins", default_bins, 2, 10000));
  out.pdf_z = paper_pdf_positions(lz);
  if (const toml::node* n = st.get("pdf_z")) {
    out.pdf_z.clear();
    const auto* a = n->as_array();
    if (!a) st.fail("pdf_z", "expected an array of cell-frame positions");
    for (const auto& e : *a) {
      if (!e.is_number()) st.fail("pdf_z", "expected an array of numbers");
      const double z = e.value<double>().value();
      if (!(z >= 0.5 && z <= lz - 0.5))
        st.fail("pdf_z", "position " + std::to_string(z) + " is outside " +
                             (cell.empty() ? "the cell" : cell) + ": each must be in [0.5, " +
                             std::to_string(lz - 0.5) + "]" +
                             (cell.empty() ? "" : " (its height is " + fmt("%g", lz) + ")"));
      out.pdf_z.push_back(z);
    }
    if (out.pdf_z.size() > 4095) st.fail("pdf_z", "at most 4095 positions");
  }
  // The speed range: what the drive gives a ball, in bins of 0.1 V_e.
  out.pdf_vmax =
      st.number("pdf_vmax", sim::default_pdf_vmax(c.drive, c.gas.t_init), {0.0, kInf, true});
  out.pdf_bins = static_cast<int>(
      st.integer("pdf_bins", sim::default_pdf_bins(out.pdf_vmax, c.drive.v_scale()), 2, 65535));
}

void read_cells(Section& top, const toml::table& root, Scene& s) {
  Section& gas = top.table("gas");
  Section& drive = top.table("drive");
  Section& run = top.table("run");
  Section& stats = top.table("stats");
  Section& gravity = top.table("gravity");
  StatsSettings shared;
  read_shared_stats(stats, shared);
  const toml::node* cell = root.get("cell");
  if (cell && cell->is_array()) {
    s.multi_cell = true;
    for (Section* c : top.tables("cell")) {
      Section& cg = c->table("gas");
      Section& cd = c->table("drive");
      Section& cr = c->table("run");
      Section& cs = c->table("stats");
      Section& cgr = c->table("gravity");
      cgr.set_fallback(&gravity);
      cg.set_fallback(&gas);
      cd.set_fallback(&drive);
      cr.set_fallback(&run);
      cs.set_fallback(&stats);
      s.cells.push_back(read_cell(*c, cg, cd, cgr, cr, read_size(*c), s.quality, s.mode, s.warnings));
      s.cells.back().stats = shared;
      read_cell_stats(cs, s.cells.back(), "cell " + std::to_string(s.cells.size()),
                      s.cells.back().stats);
    }
    if (s.cells.empty()) top.fail("cell", "a scene needs at least one cell");
    if (s.cells.size() > 16) top.fail("cell", "at most 16 cells side by side");
  } else {
    Section& c = top.table("cell");
    s.cells.push_back(read_cell(c, gas, drive, gravity, run, read_size(c), s.quality, s.mode, s.warnings));
    s.cells.back().stats = shared;
    read_cell_stats(stats, s.cells.back(), "", s.cells.back().stats);
  }
  s.gas = s.cells[0].gas;
  s.drive = s.cells[0].drive;
  s.run = s.cells[0].run;
  s.stats = s.cells[0].stats;
}

void read_look(Section& im, const Scene& s, ImageSpec& out, int width, int height);

void read_image(Section& im, const Scene& s, int index, ImageSpec& out) {
  out.name = im.string("name", index == 0 ? s.name : s.name + "-" + std::to_string(index + 1));
  if (!std::regex_match(out.name, std::regex("[A-Za-z0-9._-]+")))
    im.fail("name", "use letters, digits, '.', '_' and '-' only");
  out.times.clear();
  if (im.has("times")) {
    const auto* a = im.raw()["times"].as_array();
    if (!a || a->empty()) im.fail("times", "expected a non-empty array of times");
    for (const auto& e : *a) {
      if (!e.is_number() || !(e.value<double>().value() >= 0.0)) im.fail("times", "expected times >= 0");
      out.times.push_back(e.value<double>().value());
    }
  }
  im.mark("times");
  out.phases = out.times.empty() ? std::vector<Moment>{Moment::Perigee, Moment::Apogee} : std::vector<Moment>{};
  if (im.has("phases")) {
    out.phases.clear();
    const auto* a = im.raw()["phases"].as_array();
    if (!a) im.fail("phases", "expected an array of \"perigee\" and \"apogee\"");
    for (const auto& e : *a) {
      const auto v = e.value<std::string>();
      if (!v || (*v != "perigee" && *v != "apogee")) im.fail("phases", "each must be \"perigee\" or \"apogee\"");
      out.phases.push_back(moment_names().value(*v));
    }
  }
  im.mark("phases");
  if (out.phases.empty() && out.times.empty()) im.fail("phases", "the image needs a phase or a time");
  // The phases counted from the end of the warm-ups (the default) or of the runs (the settled gas).
  if (!out.phases.empty()) out.after_run = im.choice("after", "warmup", {"warmup", "run"}) == "run";
  else im.applies_not("after", "applies to phases, not to times (they are absolute)");
  read_look(im, s, out, 1280, 720);
}

// Size, camera, colours and overlays: shared by [[image]] and [[movie]].
void read_look(Section& im, const Scene& s, ImageSpec& out, int width, int height) {
  out.width = width, out.height = height;
  if (im.has("size")) {
    const auto* a = im.raw()["size"].as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer())
      im.fail("size", "expected [width, height] in pixels");
    out.width = static_cast<int>((*a)[0].as_integer()->get());
    out.height = static_cast<int>((*a)[1].as_integer()->get());
    if (out.width < 16 || out.height < 16 || out.width > 16384 || out.height > 16384)
      im.fail("size", "width and height must be in [16, 16384]");
  }
  im.mark("size");
  // Auto: upright in a tall frame, lying in a wide one (render/framing.h), whichever is larger.
  out.camera.preset = camera_names().value(im.choice("camera", "auto", camera_names().names()));
  const bool flat = out.camera.preset == render::CameraPreset::Auto || out.camera.preset == render::CameraPreset::Front ||
                    out.camera.preset == render::CameraPreset::Side;
  const std::string projection = im.choice("projection", flat ? "orthographic" : "perspective",
                                           {"orthographic", "perspective"});
  out.camera.perspective = projection == "perspective";
  if (out.camera.preset == render::CameraPreset::Explicit) {
    const auto eye = im.vec3("eye", {-80, 10, 30}, {-1e6, 1e6});
    const auto target = im.vec3("target", {10, 10, 30}, {-1e6, 1e6});
    const auto up = im.vec3("up", {0, 0, 1}, {-1, 1});
    out.camera.eye = {eye[0], eye[1], eye[2]};
    out.camera.target = {target[0], target[1], target[2]};
    out.camera.up = {up[0], up[1], up[2]};
    if ((out.camera.eye - out.camera.target).norm() < 1e-6) im.fail("eye", "must differ from target");
    if (out.camera.up.norm() < 1e-6) im.fail("up", "must not be zero");
    out.camera.ortho_height = im.number("view_height", 0.0, {0.0, 1e6});
  } else {
    for (const char* key : {"eye", "target", "up", "view_height"})
      im.applies_not(key, "applies to camera = \"explicit\" only, not to camera = \"" + camera_names().name(out.camera.preset) + "\"");
  }
  if (out.camera.perspective) out.camera.fov_deg = im.number("fov", 30.0, {1.0, 170.0});
  else im.applies_not("fov", "applies to projection = \"perspective\" only, not to an orthographic view");
  out.color = color_names().value(im.choice("color", "vz", color_names().names()));
  // The spins: every cell's for the spin colours, any cell's for the marking.
  const auto rough = [](const CellScene& c) { return c.gas.rough.any(); };
  const bool all_rough = std::all_of(s.cells.begin(), s.cells.end(), rough);
  const bool any_rough = std::any_of(s.cells.begin(), s.cells.end(), rough);
  const bool spin = out.color == render::ColorBy::Spin || out.color == render::ColorBy::SpinX;
  if (spin && !all_rough)
    im.fail("color", "colours balls by their spin, which only rough gases have: every cell needs "
                     "gas.beta (or beta_wall, beta_side) above -1");
  // Speeds in V_e, spins in V_e / D (D = 1).
  out.color_range = 2.0 * s.drive.v_scale();
  if (out.color != render::ColorBy::Uniform) out.color_range = im.number("color_range", out.color_range, {0.0, kInf, true});
  else im.applies_not("color_range", "applies to color = \"vz\", \"speed\", \"spin\" or \"spin_x\", not to color = \"uniform\"");
  if (any_rough) out.marking = im.boolean("marking", true);
  else im.applies_not("marking", "applies to rough gases only (gas.beta above -1): smooth balls do not turn");
  out.samples = static_cast<int>(im.integer("samples", 1, 1, 16));
  out.lighting = im.boolean("lighting", true);
  out.labels = im.boolean("labels", true);
  out.legend = im.boolean("legend", true);
  out.overlay = im.boolean("overlay", true);
  out.scale_bar = im.boolean("scale_bar", false);
}

// H.264's largest level (6.2, ITU-T H.264 Table A-1): at most 139 264 macroblocks (16 x 16 pixels)
// a frame and 16 711 680 a second; a movie beyond it is one most players refuse.
void check_h264_level(Section& m, const MovieSpec& out) {
  constexpr int64_t kFrame = 139264, kSecond = 16711680;
  const int64_t blocks = int64_t{(out.look.width + 15) / 16} * ((out.look.height + 15) / 16);
  if (blocks > kFrame)
    m.fail("size", std::to_string(out.look.width) + " x " + std::to_string(out.look.height) + " is " +
                       std::to_string(blocks) + " macroblocks a frame, over the " + std::to_string(kFrame) +
                       " of H.264's largest level (6.2), which players open: at most 8192 x 4352 or 7680 x 4640, "
                       "e.g. [7680, 4320]");
  if (blocks * out.fps > kSecond)
    m.fail("fps", std::to_string(out.fps) + " frames a second of " + std::to_string(out.look.width) + " x " +
                      std::to_string(out.look.height) + " is " + std::to_string(blocks * out.fps) +
                      " macroblocks a second, over the " + std::to_string(kSecond) + " of H.264's largest level (6.2): "
                      "at most " + std::to_string(kSecond / blocks) + " fps at this size");
}

// A movie's from or to: a simulated time (a number >= 0) or drive periods ("12.5T").
std::optional<double> read_instant(Section& m, const std::string& key, double period) {
  if (!m.has(key)) return std::nullopt;
  const toml::node* n = m.get(key);
  const char* form = "expected a simulated time >= 0 (a number) or drive periods (a string: \"12.5T\")";
  if (n->is_number()) {
    const double t = m.number(key, 0.0, {0.0, kInf});
    return t;
  }
  // A string is periods: "12.5T".
  const std::string text = m.string(key, "");
  const auto t = text.ends_with('T') ? parse_instant(text, period) : std::nullopt;
  if (!t) m.fail(key, form);
  return t;
}

void read_movie(Section& m, const Scene& s, int index, MovieSpec& out) {
  const bool paper = s.quality == "paper";
  out.name = m.string("name", index == 0 ? s.name : s.name + "-" + std::to_string(index + 1));
  if (!std::regex_match(out.name, std::regex("[A-Za-z0-9._-]+")))
    m.fail("name", "use letters, digits, '.', '_' and '-' only");
  out.duration = m.number("duration", 10.0, {0.0, 3600.0, true, false});
  out.fps = static_cast<int>(m.integer("fps", 30, 1, 240));
  out.from = read_instant(m, "from", s.drive.period);
  out.to = read_instant(m, "to", s.drive.period);
  if (out.to && m.has("duration")) m.fail("to", "ends the movie, as duration does: give one of them, not both");
  if (out.to && out.from && !(*out.to > *out.from)) m.fail("to", "must be after from = " + fmt("%g", *out.from));
  out.frames = movie_frames_names().value(m.choice("frames", "time", movie_frames_names().names()));
  out.time_per_second = s.drive.period;
  if (out.frames == MovieFrames::Time) {
    out.time_per_second = m.number("time_per_second", out.time_per_second, {0.0, kInf, true});
    m.applies_not("phase", "applies to frames = \"stroboscopic\" only, not to frames = \"time\"");
  } else {
    out.phase = m.number("phase", 0.0, {0.0, 1.0, false, true});
    m.applies_not("time_per_second", "applies to frames = \"time\" only, not to frames = \"stroboscopic\"");
  }
  read_look(m, s, out.look, paper ? 1920 : 1280, paper ? 1080 : 720);
  if (out.look.width % 2 || out.look.height % 2)
    m.fail("size", "H.264 (yuv420p) needs an even width and height");
  check_h264_level(m, out);
  out.crf = static_cast<int>(m.integer("crf", paper ? 18 : 23, 0, 51));
  out.preset = m.choice("preset", paper ? "slow" : "veryfast",
                        {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"});
  if (!out.to && out.frame_count() < 1) m.fail("duration", "the movie has no frame at this fps");
}

// A length key ("3.4in"): absent, or a positive number with its unit.
std::optional<double> read_length(Section& p, const std::string& key) {
  if (!p.has(key)) return std::nullopt;
  const std::string text = p.string(key, "");
  const auto v = parse_length(text);
  if (!v || *v > 100 * 72) p.fail(key, std::string("expected ") + length_units() + ", at most 100in");
  return v;
}

void read_figure_style(Section& p, const std::string& format, FigureStyle& out) {
  out.preset = figure_preset_names().value(p.choice("style", "page", figure_preset_names().names()));
  out.width = read_length(p, "width");
  out.height = read_length(p, "height");
  out.font = p.optional_number("font_size", {4.0, 72.0});
  if (format == "png") out.dpi = p.optional_number("dpi", {30.0, 1200.0});
  else p.applies_not("dpi", "applies to format = \"png\" only");
  out.title = p.boolean("title", true);
  out.letters = p.boolean("letters", true);
}

// xlim or ylim of a [[plot]]: "A:B", for a figure that can take it.
AxisLimits read_limits(Section& p, const std::string& key, const std::string& figure) {
  if (!p.has(key)) return {};
  const auto l = parse_limits(p.string(key, ""));
  if (!l) p.fail(key, std::string("expected ") + limits_form());
  const std::string refused = limits_refused(figure, key == "ylim", *l);
  if (!refused.empty()) p.fail(key, refused);
  return *l;
}

void read_plot(Section& p, PlotSpec& out, size_t cells, bool rough) {
  out.figure = p.choice("figure", "fig4a", figure_names());
  out.format = p.choice("format", "png", {"png", "pdf", "svg", "csv"});
  out.name = p.string("name", out.figure);
  if (!std::regex_match(out.name, std::regex("[A-Za-z0-9._-]+")))
    p.fail("name", "use letters, digits, '.', '_' and '-' only");
  if (figure_inputs(out.figure) == 2 && cells != 2)
    p.fail("figure", "compares two runs: the scene needs two [[cell]]s");
  if (figure_needs_rough(out.figure) && !rough)
    p.fail("figure", "draws the spins of a rough gas: every cell needs gas.beta (or beta_wall, "
                     "beta_side) above -1");
  read_figure_style(p, out.format, out.style);
  out.style.xlim = read_limits(p, "xlim", out.figure);
  out.style.ylim = read_limits(p, "ylim", out.figure);
}
Scene read_scene(const toml::table& root, const std::string& file,
                 const std::vector<std::string>& overrides) {
  Scene s;
  s.file = file;
  Section top(&root, "", file);
  auto origins = std::make_shared<std::map<std::string, std::string>>();
  for (const auto& o : overrides) (*origins)[trimmed(o.substr(0, o.find('=')))] = "--set " + o;
  top.set_origins(origins);
  s.name = top.string("name", default_name(file));
  if (!std::regex_match(s.name, std::regex("[A-Za-z0-9._-]+")))
    top.fail("name", "use letters, digits, '.', '_' and '-' only (it names the output files)");
  // Quality first: it changes the defaults of the run length and of movies.
  // Absent: neither preset (the paper's run length, the default look).
  if (top.table("run").has("quality")) s.quality = top.table("run").choice("quality", "draft", {"draft", "paper"});
  else s.quality.clear();
  read_cells(top, root, s);  // and each cell's statistics
  const auto images = top.tables("image");
  for (size_t i = 0; i < images.size(); ++i) {
    s.images.emplace_back();
    read_image(*images[i], s, static_cast<int>(i), s.images.back());
  }
  const auto movies = top.tables("movie");
  for (size_t i = 0; i < movies.size(); ++i) {
    s.movies.emplace_back();
    read_movie(*movies[i], s, static_cast<int>(i), s.movies.back());
  }
  for (Section* p : top.tables("plot")) {
    s.plots.emplace_back();
    read_plot(*p, s.plots.back(), s.cells.size(),
              std::all_of(s.cells.begin(), s.cells.end(), [](const CellScene& c) { return c.gas.rough.any(); }));
  }
  Section& data = top.table("data");
  // A scene that makes pictures keeps no trajectory unless it asks: movies and images are what
  // it is for, and its snapshots would be the bulk of its files.
  s.data.trajectory = data.boolean("trajectory", s.images.empty() && s.movies.empty());
  s.data.stats = data.boolean("stats", true);
  Section& checkpoint = top.table("checkpoint");
  s.checkpoint.every = static_cast<uint64_t>(checkpoint.integer("every", 0, 0, int64_t{1} << 53));
  s.checkpoint.minutes = checkpoint.number("minutes", 10.0, {0.0, 1e6});
  read_render(top.table("render"), s.render);
  if (s.run.until_converged && !s.data.stats)
    top.table("run").fail("until_converged", "needs the statistics (data.stats = true)");
  if (!s.plots.empty() && !s.data.stats) top.table("data").fail("stats", "the scene's [[plot]]s need the statistics");
  top.report_unused();
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file,
                  const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw SceneError(e.source(), std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(root, o);
  return read_scene(root, file, overrides);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw SceneError(no_such_file(path));
  if (std::filesystem::is_directory(path, ec)) throw SceneError(path + ": a folder, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot read the scene file (permissions?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, overrides);
}

namespace {

toml::table gas_table(const CellScene& c) {
  toml::table t{{"N", c.gas.n},
                {"e", c.gas.e},
                {"seed", static_cast<int64_t>(c.gas.seed)},
                {"T_init", c.gas.t_init},
                {"tc", c.gas.tc}};
  add_wall_keys(t, c.gas, c.drive);
  return t;
}

toml::table run_table(const RunSettings& run, const std::string& quality) {
  toml::table r{{"collisions", static_cast<int64_t>(run.collisions)},
                {"sampling", sampling_names().name(run.sampling)}};
  if (run.warmup_auto) {
    r.insert("warmup", "auto");
    r.insert("warmup_cap", static_cast<int64_t>(run.warmup_cap));
  } else {
    r.insert("warmup", static_cast<int64_t>(run.warmup));
  }
  if (run.sampling == Sampling::Collisions) r.insert("snapshot_every", static_cast<int64_t>(run.snapshot_every));
  if (run.time) r.insert("time", *run.time);
  if (run.snapshot_dt) r.insert("snapshot_dt", *run.snapshot_dt);
  if (run.until_converged) r.insert("until_converged", *run.until_converged);
  if (!quality.empty()) r.insert("quality", quality);
  return r;
}

toml::array numbers(const std::vector<double>& x) {
  toml::array a;
  for (double v : x) a.push_back(v);
  return a;
}

toml::table image_table(const ImageSpec& im) {
  toml::array phases;
  for (const Moment p : im.phases) phases.push_back(moment_names().name(p));
  toml::table t{{"name", im.name},         {"phases", phases},
                {"size", toml::array{im.width, im.height}},
                {"camera", camera_names().name(im.camera.preset)},
                {"projection", im.camera.perspective ? "perspective" : "orthographic"},
                {"color", color_names().name(im.color)}, {"samples", im.samples},
                {"lighting", im.lighting},  {"labels", im.labels},
                {"legend", im.legend},      {"overlay", im.overlay}, {"scale_bar", im.scale_bar}};
  if (!im.phases.empty()) t.insert("after", im.after_run ? "run" : "warmup");
  if (!im.times.empty()) t.insert("times", numbers(im.times));
  if (im.camera.perspective) t.insert("fov", im.camera.fov_deg);
  if (im.color != render::ColorBy::Uniform) t.insert("color_range", im.color_range);
  if (im.marking) t.insert("marking", *im.marking);
  if (im.camera.preset == render::CameraPreset::Explicit) {
    const auto& c = im.camera;
    t.insert("eye", toml::array{c.eye.x(), c.eye.y(), c.eye.z()});
    t.insert("target", toml::array{c.target.x(), c.target.y(), c.target.z()});
    t.insert("up", toml::array{c.up.x(), c.up.y(), c.up.z()});
    t.insert("view_height", c.ortho_height);
  }
  return t;
}

toml::array size_array(const sim::Vec3& b) { return toml::array{b.x(), b.y(), b.z()}; }

// A cell's binning, as a [[cell]]'s stats table or in the [stats] of a scene of one cell.
// A [[plot]]: what it draws and, of its style, the preset and what the scene changed of it.
toml::table plot_table(const PlotSpec& p) {
  toml::table t{{"figure", p.figure}, {"format", p.format}, {"name", p.name},
                {"style", figure_preset_names().name(p.style.preset)}, {"title", p.style.title},
                {"letters", p.style.letters}};
  if (p.style.xlim.lo || p.style.xlim.hi) t.insert("xlim", limits_text(p.style.xlim));
  if (p.style.ylim.lo || p.style.ylim.hi) t.insert("ylim", limits_text(p.style.ylim));
  if (p.style.width) t.insert("width", length_text(*p.style.width));
  if (p.style.height) t.insert("height", length_text(*p.style.height));
  if (p.style.font) t.insert("font_size", *p.style.font);
  if (p.style.dpi) t.insert("dpi", *p.style.dpi);
  return t;
}

// A [[movie]]: its look as an image's (without the image's moments), its frames and encoding.
toml::table movie_table(const MovieSpec& m) {
  toml::table mt = image_table(m.look);
  mt.erase("phases");
  mt.erase("after");
  mt.insert_or_assign("name", m.name);
  if (m.to) mt.insert("to", *m.to);
  else mt.insert("duration", m.duration);
  if (m.from) mt.insert("from", *m.from);
  mt.insert("fps", m.fps);
  mt.insert("frames", movie_frames_names().name(m.frames));
  if (m.frames == MovieFrames::Time) mt.insert("time_per_second", m.time_per_second);
  else mt.insert("phase", m.phase);
  mt.insert("crf", m.crf);
  mt.insert("preset", m.preset);
  return mt;
}

toml::table binning_table(const StatsSettings& st) {
  return toml::table{{"bins", st.bins},
                     {"pdf_z", numbers(st.pdf_z)},
                     {"pdf_bins", st.pdf_bins},
                     {"pdf_vmax", st.pdf_vmax}};
}

}  // namespace

std::string Scene::resolved_toml() const {
  toml::table t;
  t.insert("name", name);
  if (!multi_cell) {
    const CellScene& c = cells[0];
    t.insert("cell", toml::table{{"size", size_array(c.gas.box)}, {"label", c.label}});
    t.insert("gas", gas_table(c));
    t.insert("drive", drive_table(c.drive, mode));
    add_gravity(t, c.gas);
    add_jitter(t, c.jitter, c.gas.seed);
    t.insert("run", run_table(c.run, quality));
  } else {
    toml::array a;
    for (const CellScene& c : cells) {
      toml::table ct{{"size", size_array(c.gas.box)},
                     {"label", c.label},
                     {"gas", gas_table(c)},
                     {"drive", drive_table(c.drive, mode)},
                     {"run", run_table(c.run, quality)},
                     {"stats", binning_table(c.stats)}};
      add_gravity(ct, c.gas);
      add_jitter(ct, c.jitter, c.gas.seed);
      a.push_back(ct);
    }
    t.insert("cell", a);
  }
  // The binning is each cell's: in [stats] for a scene of one cell, in each [[cell]] otherwise.
  toml::table st = multi_cell ? toml::table{} : binning_table(cells[0].stats);
  st.insert("phase_bins", stats.phase_bins);
  st.insert("blocks", stats.blocks);
  st.insert("frame", frame_names().name(stats.frame));
  t.insert("stats", st);
  t.insert("data", toml::table{{"trajectory", data.trajectory}, {"stats", data.stats}});
  if (!images.empty()) {
    toml::array a;
    for (const auto& im : images) a.push_back(image_table(im));
    t.insert("image", a);
  }
  if (!movies.empty()) {
    toml::array a;
    for (const auto& m : movies) a.push_back(movie_table(m));
    t.insert("movie", a);
  }
  if (!plots.empty()) {
    toml::array a;
    for (const auto& p : plots) a.push_back(plot_table(p));
    t.insert("plot", a);
  }
  std::ostringstream out;
  out << toml::toml_formatter(t) << "\n";
  return out.str();
}

std::vector<std::pair<std::string, io::ParamValue>> Scene::flattened() const {
  std::vector<std::pair<std::string, io::ParamValue>> out;
  const toml::table t = toml::parse(resolved_toml());
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& tbl, const std::string& prefix) {
        for (auto&& [k, node] : tbl) {
          const std::string key = prefix + std::string(k.str());
          if (auto sub = node.as_table()) walk(*sub, key + ".");
          else if (auto v = node.as_integer()) out.emplace_back(key, v->get());
          else if (auto v = node.as_floating_point()) out.emplace_back(key, v->get());
          else if (auto v = node.as_boolean()) out.emplace_back(key, v->get());
          else if (auto v = node.as_string()) out.emplace_back(key, v->get());
          else if (auto a = node.as_array()) {
            std::ostringstream s;
            s << *a;
            out.emplace_back(key, s.str());
          }
        }
      };
  walk(t, "");
  out.emplace_back("V_e", drive.v_scale());  // derived: the drive's speed scale 4b/T
  return out;
}

}  // namespace app
