#include "app/scene.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "app/param_reader.h"
#include "sim/initial_state.h"

namespace app {
namespace {

constexpr double kInf = sim::kInf;
const std::vector<std::string> kLaws = {"static", "sawtooth", "biparabolic", "thermal"};

// Puts VALUE at the dotted key of the root table, creating tables on the way.
void apply_override(toml::table& root, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(where + ": expected KEY=VALUE, e.g. gas.N=1200");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text, std::string_view(where));
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};  // a bare word: a string
  }
  toml::table* t = &root;
  std::string part;
  std::istringstream parts(key);
  std::vector<std::string> path;
  while (std::getline(parts, part, '.')) path.push_back(part);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    if (path[i].empty()) throw SceneError(where + ": empty key component in " + key);
    toml::node* n = t->get(path[i]);
    if (!n) n = t->insert(path[i], toml::table{}).first->second.as_table();
    if (!n->is_table()) throw SceneError(where + ": " + path[i] + " is not a table");
    t = n->as_table();
  }
  t->insert_or_assign(path.back(), *parsed.get("v"));
}

std::string default_name(const std::string& file) {
  std::string stem = std::filesystem::path(file).stem().string();
  return stem.empty() ? "scene" : stem;
}

void read_drive(Section& d, Scene& s) {
  sim::DriveParams& p = s.drive;
  p.law = d.choice("law", "sawtooth", kLaws);
  const double lz = s.gas.box.z();
  p.amplitude = d.number("amplitude", 1.0, {0.0, lz / 4.0, true, false});
  p.period = d.number("period", 4.0, {0.0, kInf, true});
  p.asymmetry = d.number("asymmetry", 0.5, {0.0, 1.0, true, true});
  const double ve2 = p.v_scale() * p.v_scale();
  p.t_lower = d.number("T0", ve2, {0.0, kInf, true});
  p.t_upper = d.number("T1", 2.0 * p.t_lower, {0.0, kInf, true});
  s.mode = d.choice("mode", "rigid", {"rigid"});
}

void read_run(Section& r, Scene& s) {
  RunSettings& run = s.run;
  const int64_t n = s.gas.n;
  run.time = r.optional_number("time", {0.0, kInf, true});
  // N = 1 has no ball-ball collisions: such a run stops on time (default 1000 periods).
  const int64_t default_collisions = run.time ? 0 : (n > 1 ? 100 * n : 0);
  if (n == 1 && !run.time) run.time = 1000.0 * s.drive.period;
  run.collisions = r.integer("collisions", default_collisions, 0, INT64_MAX / 2);
  if (n == 1 && run.collisions > 0) r.fail("collisions", "a single ball has no ball-ball collisions: use run.time");
  if (run.collisions == 0 && !run.time) r.fail("collisions", "must be > 0 unless run.time is given");
  run.warmup = r.integer("warmup", 0, 0, INT64_MAX / 2);
  run.sampling = r.choice("sampling", "collisions", {"collisions", "time"});
  run.snapshot_every = r.integer("snapshot_every", std::max<int64_t>(1, n / 10), 1, INT64_MAX / 2);
  run.snapshot_dt = r.optional_number("snapshot_dt", {0.0, kInf, true});
  if (run.sampling == "time" && !run.snapshot_dt) run.snapshot_dt = s.drive.period / 10.0;
  if (run.sampling == "collisions" && n == 1)
    r.fail("sampling", "a single ball has no collisions to count: use sampling = \"time\"");
  if (run.sampling == "collisions" && run.collisions > 0 && run.snapshot_every > run.collisions)
    r.fail("snapshot_every", "longer than the run (run.collisions = " +
                                 std::to_string(run.collisions) + ")");
  if (run.sampling == "time" && run.time && *run.snapshot_dt > *run.time)
    r.fail("snapshot_dt", "longer than the run (run.time)");
  run.until_converged = r.optional_number("until_converged", {0.0, kInf, true});
}

// The paper's pdf positions: Fig. 3 (L/10, 3L/10, L/2, 7L/10, 9L/10) and Fig. 4a (L/30, L/10,
// L/6, 7L/30, 3L/10, 11L/30, 13L/30, L/2), merged and sorted.
std::vector<double> paper_pdf_positions(double lz) {
  return {lz / 30, lz / 10, lz / 6, 7 * lz / 30, 3 * lz / 10, 11 * lz / 30, 13 * lz / 30,
          lz / 2, 7 * lz / 10, 9 * lz / 10};
}

void read_stats(Section& st, Scene& s) {
  StatsSettings& out = s.stats;
  const double lz = s.gas.box.z();
  const int default_bins = std::max(2, static_cast<int>(std::lround(lz - 1.0)));
  out.bins = static_cast<int>(st.integer("bins", default_bins, 2, 10000));
  out.pdf_z = paper_pdf_positions(lz);
  if (st.has("pdf_z")) {
    out.pdf_z.clear();
    const auto* a = st.raw()["pdf_z"].as_array();
    if (!a) st.fail("pdf_z", "expected an array of cell-frame positions");
    for (const auto& e : *a) {
      if (!e.is_number()) st.fail("pdf_z", "expected an array of numbers");
      const double z = e.value<double>().value();
      if (!(z >= 0.5 && z <= lz - 0.5))
        st.fail("pdf_z", "position " + std::to_string(z) + " is outside the cell: each must be in [0.5, " +
                             std::to_string(lz - 0.5) + "]");
      out.pdf_z.push_back(z);
    }
    if (out.pdf_z.size() > 4095) st.fail("pdf_z", "at most 4095 positions");
  }
  st.mark("pdf_z");
  out.pdf_bins = static_cast<int>(st.integer("pdf_bins", 100, 2, 65535));
  out.pdf_vmax = st.number("pdf_vmax", 5.0 * s.drive.v_scale(), {0.0, kInf, true});
  out.phase_bins = static_cast<int>(st.integer("phase_bins", 0, 0, 1000));
  out.blocks = static_cast<int>(st.integer("blocks", 10, 2, 1000));
  out.frame = st.choice("frame", "lab", {"lab", "cell"});
}

Scene read_scene(const toml::table& root, const std::string& file,
                 const std::vector<std::string>& overrides) {
  Scene s;
  s.file = file;
  Section top(&root, "", file);
  auto origins = std::make_shared<std::map<std::string, std::string>>();
  for (const auto& o : overrides) (*origins)[o.substr(0, o.find('='))] = "--set " + o;
  top.set_origins(origins);
  s.name = top.string("name", default_name(file));
  if (!std::regex_match(s.name, std::regex("[A-Za-z0-9._-]+")))
    top.fail("name", "use letters, digits, '.', '_' and '-' only (it names the output files)");
  Section& cell = top.table("cell");
  const auto size = cell.vec3("size", {20.0, 20.0, 60.0}, {2.0, 1e4});
  s.gas.box = sim::Vec3(size[0], size[1], size[2]);
  Section& gas = top.table("gas");
  Section& drive = top.table("drive");
  // The drive first: T_init defaults to V_e^2.
  read_drive(drive, s);
  const int64_t cap = sim::max_balls(s.gas.box);
  s.gas.n = static_cast<int>(gas.integer("N", 1200 < cap ? 1200 : cap, 1, cap));
  s.gas.e = gas.number("e", 0.8, {0.0, 1.0, true, false});
  s.drive.e_wall = gas.number("e_wall", 1.0, {0.0, 1.0, true, false});
  s.gas.seed = static_cast<uint64_t>(gas.integer("seed", 1, 0, INT64_MAX));
  const double ve = s.drive.v_scale();
  s.gas.t_init = gas.number("T_init", ve > 0 ? ve * ve : 1.0, {0.0, kInf, true});
  if (s.drive.law != "thermal" && s.drive.law != "static" && s.drive.amplitude == 0.0)
    drive.fail("amplitude", "must be > 0 for a moving wall (use law = \"static\" for fixed walls)");
  read_run(top.table("run"), s);
  read_stats(top.table("stats"), s);
  Section& data = top.table("data");
  s.data.trajectory = data.boolean("trajectory", true);
  s.data.stats = data.boolean("stats", true);
  if (s.run.until_converged && !s.data.stats)
    top.table("run").fail("until_converged", "needs the statistics (data.stats = true)");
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot read the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, overrides);
}

std::string Scene::resolved_toml() const {
  toml::table t;
  t.insert("name", name);
  t.insert("cell", toml::table{{"size", toml::array{gas.box.x(), gas.box.y(), gas.box.z()}}});
  t.insert("gas", toml::table{{"N", gas.n},
                              {"e", gas.e},
                              {"e_wall", drive.e_wall},
                              {"seed", static_cast<int64_t>(gas.seed)},
                              {"T_init", gas.t_init}});
  toml::table d{{"law", drive.law},      {"amplitude", drive.amplitude},
                {"period", drive.period}, {"asymmetry", drive.asymmetry},
                {"T0", drive.t_lower},    {"T1", drive.t_upper},
                {"mode", mode}};
  t.insert("drive", d);
  toml::table r{{"collisions", static_cast<int64_t>(run.collisions)},
                {"warmup", static_cast<int64_t>(run.warmup)},
                {"sampling", run.sampling},
                {"snapshot_every", static_cast<int64_t>(run.snapshot_every)}};
  if (run.time) r.insert("time", *run.time);
  if (run.snapshot_dt) r.insert("snapshot_dt", *run.snapshot_dt);
  if (run.until_converged) r.insert("until_converged", *run.until_converged);
  t.insert("run", r);
  toml::array pdf_z;
  for (double z : stats.pdf_z) pdf_z.push_back(z);
  t.insert("stats", toml::table{{"bins", stats.bins},
                                {"pdf_z", pdf_z},
                                {"pdf_bins", stats.pdf_bins},
                                {"pdf_vmax", stats.pdf_vmax},
                                {"phase_bins", stats.phase_bins},
                                {"blocks", stats.blocks},
                                {"frame", stats.frame}});
  t.insert("data", toml::table{{"trajectory", data.trajectory}, {"stats", data.stats}});
  std::ostringstream out;
  out << toml::toml_formatter(t) << "\n";
  return out.str();
}

std::vector<std::pair<std::string, sim::ParamValue>> Scene::flattened() const {
  std::vector<std::pair<std::string, sim::ParamValue>> out;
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
