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

// The study's additions to every case: its figure set and a thumbnail.
const char* kCaseOutputs = R"(
[[plot]]
figure = "fig3b"
[[plot]]
figure = "fig3c"
[[plot]]
figure = "fig4a"
[[plot]]
figure = "fig4b"
[[plot]]
figure = "fig4c"
[[plot]]
figure = "profiles"
[[plot]]
figure = "fig3b"
format = "pdf"
[[plot]]
figure = "fig3c"
format = "pdf"
[[plot]]
figure = "fig4a"
format = "pdf"
[[plot]]
figure = "fig4b"
format = "pdf"
[[plot]]
figure = "fig4c"
format = "pdf"
[[plot]]
figure = "profiles"
format = "pdf"
[[image]]
name = "thumb"
phases = ["perigee"]
size = [320, 180]
camera = "side"
labels = false
legend = false
overlay = false
)";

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

Sweep load_sweep(const std::string& path) {
  Sweep sw;
  sw.file = path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw SceneError(e.source(), std::string(e.description()));
  }
  Section top(&root, "", path);
  const std::string base = top.string("base", "");
  if (base.empty()) top.fail("base", "the sweep needs a base scene: base = \"scene.toml\"");
  sw.base = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base)
                                                       : std::filesystem::path(path).parent_path() / base;
  std::ifstream in(sw.base);
  if (!in) top.fail("base", "cannot read " + sw.base.string());
  std::ostringstream text;
  text << in.rdbuf();
  // [vary]: lists; [set]: values; [[case]]: tables of overrides (and an optional name).
  std::vector<std::pair<std::string, std::vector<const toml::node*>>> vary;
  if (const toml::table* v = root.get_as<toml::table>("vary")) {
    for (auto&& [k, node] : *v) {
      const toml::array* a = node.as_array();
      if (!a || a->empty()) throw SceneError(node.source(), "vary." + std::string(k.str()) + ": expected a non-empty list");
      std::vector<const toml::node*> values;
      for (const auto& e : *a) values.push_back(&e);
      vary.emplace_back(std::string(k.str()), values);
    }
    // In the order of the file (toml++ keeps tables sorted by key): the first is the x axis.
    std::sort(vary.begin(), vary.end(), [&](const auto& a, const auto& b) {
      const auto& sa = v->get(a.first)->source().begin;
      const auto& sb = v->get(b.first)->source().begin;
      return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
    });
  }
  top.mark("vary");
  std::vector<Entry> fixed;
  if (const toml::table* s = root.get_as<toml::table>("set"))
    for (auto&& [k, node] : *s) fixed.push_back({std::string(k.str()), &node});
  top.mark("set");
  std::vector<std::pair<std::string, std::vector<Entry>>> tables;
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
      tables.emplace_back(name, entries);
    }
  }
  top.mark("case");
  top.report_unused();
  if (tables.empty()) tables.emplace_back("", std::vector<Entry>{});
  if (!vary.empty()) sw.first_key = vary[0].first;
  // The cartesian product: case tables x each varied list.
  size_t combos = 1;
  for (const auto& [k, values] : vary) combos *= values.size();
  for (size_t ti = 0; ti < tables.size(); ++ti) {
    const auto& [case_name, entries] = tables[ti];
    for (size_t c = 0; c < combos; ++c) {
      SweepCase sc;
      sc.table = static_cast<int>(ti);
      sc.variant = static_cast<int>(vary.empty() ? 0 : c / vary[0].second.size());
      std::vector<std::string> parts;
      if (!case_name.empty()) parts.push_back(case_name);
      for (const Entry& e : fixed) sc.overrides.push_back(e.key + "=" + toml_value(*e.value));
      for (const Entry& e : entries) sc.overrides.push_back(e.key + "=" + toml_value(*e.value));
      std::string group = case_name;
      size_t rest = c;
      for (size_t k = 0; k < vary.size(); ++k) {
        const auto& [key, values] = vary[k];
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
      std::vector<std::string> all = sc.overrides;
      all.push_back("name=\"" + sc.name + "\"");
      // Validated now: a bad key or value stops the sweep before any work.
      const Scene scene = parse_scene(text.str(), sw.base.string(), all);
      sc.scene_toml = scene.resolved_toml() + kCaseOutputs;
      sc.hash = fnv1a(sc.scene_toml + kVersion);
      sw.cases.push_back(std::move(sc));
    }
  }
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

int run_sweep(const Sweep& sw, const SweepOptions& options, const std::string& self) {
  const std::filesystem::path out = sweep_out_dir(sw, options.out_dir);
  std::filesystem::create_directories(out / "cases");
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<CaseStatus> status(sw.cases.size());
  std::vector<size_t> pending;
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    const auto dir = case_dir(out, sw.cases[i]);
    status[i].dir = dir;
    if (is_done(dir, sw.cases[i].hash)) {
      status[i].state = "cached";
    } else {
      pending.push_back(i);
    }
  }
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
      const SweepCase& c = sw.cases[i];
      prepare_case(status[i].dir, c);  // a stale case starts afresh, an interrupted one resumes
      const pid_t pid = spawn_case(self, status[i].dir);
      if (pid < 0) {
        status[i].state = "failed";
        status[i].message = "cannot start " + self;
        record_end(status[i].dir, c, status[i].message);
        failed = true;
        continue;
      }
      running[pid] = i;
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
    const bool ok = status[i].message.empty();
    record_end(status[i].dir, sw.cases[i], status[i].message);
    status[i].state = ok ? "done" : "failed";
    failed |= !ok;
    if (!options.quiet) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = elapsed / finished * (pending.size() - finished);
      std::fprintf(stderr, "vibrobox sweep: [%zu/%zu] %s %s%s (%s elapsed, ETA %s)\n", finished, pending.size(),
                   sw.cases[i].name.c_str(), status[i].state.c_str(),
                   ok ? "" : (": " + status[i].message + ", see " + (status[i].dir / "case.log").string()).c_str(),
                   seconds(elapsed).c_str(), seconds(eta).c_str());
    }
  }
  write_study_report(sw, status, out, options.quiet);
  return failed ? 1 : 0;
}

}  // namespace app
