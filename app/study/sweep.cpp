#include "app/study/sweep.h"

#include <sys/wait.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "app/scene/file_hint.h"
#include "app/scene/param_reader.h"
#include "app/study/process.h"
#include "app/scene/scene.h"
#include "app/study/study_report.h"
#include "app/study/sweep_case.h"
#include "vibrobox/version.h"

namespace app {
namespace {

const std::string kVersion = std::string(vibrobox::kSoftware) + " study 1";  // in every case's hash

std::string fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A value as TOML text; floating-point numbers in their shortest exact form (0.8, not 0.8000...04).
std::string toml_value(const toml::node& n) {
  if (auto d = n.as_floating_point()) {
    char buf[64];
    const auto end = std::to_chars(buf, buf + sizeof buf, d->get()).ptr;
    std::string s(buf, end);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a float in TOML
    return s;
  }
  std::ostringstream out;
  if (auto s = n.as_string()) out << '"' << s->get() << '"';
  else n.visit([&](auto&& v) { out << v; });
  return out.str();
}

std::string slug_part(const std::string& key, const toml::node& v) {
  std::string last = key.substr(key.rfind('.') + 1);
  std::string val = v.is_string() ? v.as_string()->get() : toml_value(v);
  std::string out = last + val;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '-';
  return out;
}

// The study's additions to every case: its figure set (PNG, then PDF), a rough gas's spin figures
// and a gas under gravity's density too, and a thumbnail: the first perigee after the run, the
// gas its figures describe (at most a period more of simulation).
std::string case_outputs(bool rough, bool gravity) {
  std::string out = "\n";
  std::vector<std::string> figures = study_figures();
  if (rough) figures.insert(figures.end(), study_rough_figures().begin(), study_rough_figures().end());
  if (gravity) figures.insert(figures.end(), study_gravity_figures().begin(), study_gravity_figures().end());
  for (const char* format : {"", "pdf"})
    for (const std::string& f : figures)
      out += "[[plot]]\nfigure = \"" + f + "\"\n" + (*format ? "format = \"" + std::string(format) + "\"\n" : "");
  return out + R"([[image]]
name = "thumb"
phases = ["perigee"]
after = "run"
size = [320, 180]
camera = "side"
labels = false
legend = false
overlay = false
)";
}

struct Entry {
  std::string key;
  const toml::node* value;
};

}  // namespace

bool is_sweep_file(const std::string& path) {
  try {
    return toml::parse_file(path).contains("base");
  } catch (const toml::parse_error&) {
    return false;  // the scene reader reports the syntax error with its place
  }
}

namespace {

// A sweep file as read: its base scene's text, [vary]'s lists in the file's order, [set]'s values,
// the [[case]] tables (one unnamed table when there are none).
struct SweepFile {
  std::string path;
  std::filesystem::path base;
  std::string base_text;
  std::vector<std::pair<std::string, std::vector<const toml::node*>>> vary;
  std::vector<Entry> fixed;
  std::vector<std::pair<std::string, std::vector<Entry>>> tables;
  toml::table root;  // the nodes above point into it
};

void read_base(Section& top, SweepFile& f) {
  const std::string base = top.string("base", "");
  if (base.empty()) top.fail("base", "the sweep needs a base scene: base = \"scene.toml\"");
  f.base = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base)
                                                      : std::filesystem::path(f.path).parent_path() / base;
  std::ifstream in(f.base);
  if (!in) top.fail("base", "cannot read " + f.base.string());
  std::ostringstream text;
  text << in.rdbuf();
  f.base_text = text.str();
}

// [vary]: lists, in the order of the file (toml++ keeps tables sorted by key): the first is the x axis.
void read_vary(const toml::table& root, SweepFile& f) {
  const toml::table* v = root.get_as<toml::table>("vary");
  if (!v) return;
  for (auto&& [k, node] : *v) {
    const toml::array* a = node.as_array();
    if (!a || a->empty()) throw SceneError(node.source(), "vary." + std::string(k.str()) + ": expected a non-empty list");
    std::vector<const toml::node*> values;
    for (const auto& e : *a) values.push_back(&e);
    f.vary.emplace_back(std::string(k.str()), values);
  }
  std::sort(f.vary.begin(), f.vary.end(), [&](const auto& a, const auto& b) {
    const auto& sa = v->get(a.first)->source().begin;
    const auto& sb = v->get(b.first)->source().begin;
    return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
  });
}

// [[case]]: tables of overrides, each with an optional name.
void read_cases(const toml::table& root, SweepFile& f) {
  if (const toml::array* cs = root.get_as<toml::array>("case")) {
    for (size_t i = 0; i < cs->size(); ++i) {
      const toml::table* t = cs->get(i)->as_table();
      if (!t) throw SceneError(cs->get(i)->source(), "case: expected [[case]] tables");
      std::string name = "case" + std::to_string(i + 1);
      std::vector<Entry> entries;
      for (auto&& [k, node] : *t) {
        if (k.str() == "name" && node.is_string()) name = node.as_string()->get();
        else entries.push_back({std::string(k.str()), &node});
      }
      f.tables.emplace_back(name, entries);
    }
  }
  if (f.tables.empty()) f.tables.emplace_back("", std::vector<Entry>{});
}

// Parse: the file's keys, each checked, none unknown.
void parse_sweep(SweepFile& f) {
  std::error_code ec;
  if (!std::filesystem::exists(f.path, ec)) throw SceneError(no_such_file(f.path));
  try {
    f.root = toml::parse_file(f.path);
  } catch (const toml::parse_error& e) {
    throw SceneError(e.source(), std::string(e.description()));
  }
  Section top(&f.root, "", f.path);
  read_base(top, f);
  read_vary(f.root, f);
  top.mark("vary");
  if (const toml::table* s = f.root.get_as<toml::table>("set"))
    for (auto&& [k, node] : *s) f.fixed.push_back({std::string(k.str()), &node});
  top.mark("set");
  read_cases(f.root, f);
  top.mark("case");
  top.report_unused();
}

// Case c of table ti: its overrides ([set], the table, then one value of each varied list), its
// name from the table's name and the varied values, its group from all but the first.
SweepCase make_case(const SweepFile& f, size_t ti, size_t c) {
  const auto& [case_name, entries] = f.tables[ti];
  SweepCase sc;
  sc.table = static_cast<int>(ti);
  sc.variant = static_cast<int>(f.vary.empty() ? 0 : c / f.vary[0].second.size());
  std::vector<std::string> parts;
  if (!case_name.empty()) parts.push_back(case_name);
  for (const Entry& e : f.fixed) sc.overrides.push_back(e.key + "=" + toml_value(*e.value));
  for (const Entry& e : entries) sc.overrides.push_back(e.key + "=" + toml_value(*e.value));
  std::string group = case_name;
  size_t rest = c;
  for (size_t k = 0; k < f.vary.size(); ++k) {
    const auto& [key, values] = f.vary[k];
    const toml::node* v = values[rest % values.size()];
    rest /= values.size();
    sc.overrides.push_back(key + "=" + toml_value(*v));
    parts.push_back(slug_part(key, *v));
    if (k == 0) {
      sc.order_key = toml_value(*v);
      sc.order_value = v->value<double>().value_or(0.0);
    } else {
      group += (group.empty() ? "" : ", ") + key + " = " + toml_value(*v);
    }
  }
  for (const auto& p : parts) sc.name += (sc.name.empty() ? "" : "_") + p;
  if (sc.name.empty()) sc.name = "case";
  sc.group = group.empty() ? "all cases" : group;
  return sc;
}

// Expand: the cartesian product, the case tables x each varied list.
std::vector<SweepCase> expand_sweep(const SweepFile& f) {
  size_t combos = 1;
  for (const auto& [k, values] : f.vary) combos *= values.size();
  std::vector<SweepCase> cases;
  for (size_t ti = 0; ti < f.tables.size(); ++ti)
    for (size_t c = 0; c < combos; ++c) cases.push_back(make_case(f, ti, c));
  return cases;
}

// Validate: every case's scene read now, so that a bad key or value stops the sweep before any
// work; its resolved text and hash kept.
void validate_cases(const SweepFile& f, std::vector<SweepCase>& cases) {
  for (SweepCase& sc : cases) {
    std::vector<std::string> all = sc.overrides;
    all.push_back("name=\"" + sc.name + "\"");
    const Scene scene = parse_scene(f.base_text, f.base.string(), all);
    sc.scene_toml = scene.resolved_toml() + case_outputs(scene.cells[0].gas.rough.any(), scene.cells[0].gas.gravity != 0.0);
    sc.hash = fnv1a(sc.scene_toml + kVersion);
  }
}

}  // namespace

Sweep load_sweep(const std::string& path) {
  SweepFile f;
  f.path = path;
  parse_sweep(f);
  Sweep sw;
  sw.file = path;
  sw.base = f.base;
  if (!f.vary.empty()) sw.first_key = f.vary[0].first;
  sw.cases = expand_sweep(f);
  validate_cases(f, sw.cases);
  return sw;
}

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 60 ? "%.0fs" : "%.1fmin", s < 60 ? s : s / 60);
  return buf;
}

}  // namespace

std::filesystem::path sweep_out_dir(const Sweep& sw, const std::filesystem::path& out_dir) {
  return out_dir.empty() ? std::filesystem::path("out") / sw.file.stem() : out_dir;
}

namespace {

// Each case's folder; the cases whose done marker holds their hash are cached, the rest pending.
std::vector<size_t> pending_cases(const Sweep& sw, const std::filesystem::path& out, std::vector<CaseStatus>& status) {
  std::vector<size_t> pending;
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    status[i].dir = case_dir(out, sw.cases[i]);
    if (is_done(status[i].dir, sw.cases[i].hash)) status[i].state = "cached";
    else pending.push_back(i);
  }
  return pending;
}

// Starts case i (a stale case starts afresh, an interrupted one resumes); -1 when it could not.
pid_t start_case(const Sweep& sw, size_t i, const std::string& self, CaseStatus& status) {
  prepare_case(status.dir, sw.cases[i]);
  const pid_t pid = spawn_case(self, status.dir);
  if (pid < 0) {
    status.state = "failed";
    status.message = "cannot start " + self;
    record_end(status.dir, sw.cases[i], status.message);
  }
  return pid;
}

void report_case(const SweepCase& c, const CaseStatus& st, size_t finished, size_t total,
                 std::chrono::steady_clock::time_point start) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double eta = elapsed / finished * (total - finished);
  const bool ok = st.message.empty();
  std::fprintf(stderr, "vibrobox sweep: [%zu/%zu] %s %s%s (%s elapsed, ETA %s)\n", finished, total, c.name.c_str(),
               st.state.c_str(), ok ? "" : (": " + st.message + ", see " + (st.dir / "case.log").string()).c_str(),
               seconds(elapsed).c_str(), seconds(eta).c_str());
}

}  // namespace

int run_sweep(const Sweep& sw, const SweepOptions& options, const std::string& self) {
  const std::filesystem::path out = sweep_out_dir(sw, options.out_dir);
  std::filesystem::create_directories(out / "cases");
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<CaseStatus> status(sw.cases.size());
  const std::vector<size_t> pending = pending_cases(sw, out, status);
  if (!options.quiet)
    std::fprintf(stderr, "vibrobox sweep: %zu cases, %zu done already, %zu to run on %d jobs\n",
                 sw.cases.size(), sw.cases.size() - pending.size(), pending.size(), jobs);
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, size_t> running;
  size_t next = 0, finished = 0;
  bool failed = false;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const size_t i = pending[next++];
      const pid_t pid = start_case(sw, i, self, status[i]);
      if (pid < 0) failed = true;
      else running[pid] = i;
    }
    if (running.empty()) break;
    int ws = 0;
    const pid_t pid = waitpid(-1, &ws, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t i = it->second;
    running.erase(it);
    ++finished;
    status[i].message = exit_message(ws);
    record_end(status[i].dir, sw.cases[i], status[i].message);
    status[i].state = status[i].message.empty() ? "done" : "failed";
    failed |= !status[i].message.empty();
    if (!options.quiet) report_case(sw.cases[i], status[i], finished, pending.size(), start);
  }
  write_study_report(sw, status, out, options.quiet);
  return failed ? 1 : 0;
}

}  // namespace app
