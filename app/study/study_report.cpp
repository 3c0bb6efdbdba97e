#include "app/study/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "app/products/figures.h"
#include "app/scene/text.h"
#include "io/output_file.h"
#include "app/study/sweep.h"

namespace app {
namespace {

namespace fs = std::filesystem;

std::string json(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string html(const std::string& s) { return html_escaped(s); }

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

struct CaseResult {
  bool ok = false;
  double convergence = NAN, v_e = NAN, t_ratio = NAN, n_ratio = NAN;
  double r_centre = NAN;  // rough gases: R = T_rot / T_tr at the centre pair of bins, whole run
  double z_peak = NAN;    // under gravity: the densest bin's height over the cell's, whole run
  // The data file's steady verdict (sim/convergence.h): "true", "false", or "null" when unknown
  // (no data, or a file of an older vibrobox); what it was judged on.
  std::string steady = "null";
  double effective_samples = NAN, collisions_per_ball = NAN;
  double tau_int = NAN;    // collisions per ball
  double suggested = NAN;  // not steady: the collisions per ball its verdict asks for
  std::string verdict;     // sim::describe's line
  std::vector<std::string> files;  // relative to the study folder
};

// The height of the densest bin of the whole run over the cell's height: 1/2 for a cluster in the
// middle of a cell shaken at both ends, near 0 for a bed on the floor, between for a floating one.
double densest_height(const RunData& run) {
  const sim::Table& n = run.stats.profiles.at("n");
  int best = 0;
  for (int c = 1; c < n.cols; ++c)
    if (n.at(n.rows - 1, c) > n.at(n.rows - 1, best)) best = c;
  return run.stats.z[best] / run.height;
}

// Whether the cases' values of the first varied key are all positive and span two decades or
// more (Γ from the ground to a rocket's): the summaries' x axis is then logarithmic.
bool spans_decades(const Sweep& sw) {
  double lo = INFINITY, hi = 0.0;
  for (const SweepCase& c : sw.cases) lo = std::min(lo, c.order_value), hi = std::max(hi, c.order_value);
  return lo > 0.0 && hi >= 100.0 * lo;
}

// Whether any case is under gravity (only those have a z_peak to draw).
bool any_gravity(const std::vector<CaseResult>& res) {
  return std::any_of(res.begin(), res.end(), [](const CaseResult& r) { return std::isfinite(r.z_peak); });
}

// Whether any case is a rough gas's (only those have an R).
bool any_rough(const std::vector<CaseResult>& res) {
  return std::any_of(res.begin(), res.end(), [](const CaseResult& r) { return std::isfinite(r.r_centre); });
}

CaseResult read_case(const SweepCase& c, const CaseStatus& st, const fs::path& out) {
  CaseResult r;
  if (st.state != "done" && st.state != "cached") return r;
  const fs::path data = st.dir / (c.name + ".h5");
  try {
    const RunData run = read_run_data(data.string());
    r.convergence = run.stats.convergence;
    if (run.stats.verdict_known) {
      r.steady = run.stats.verdict.steady ? "true" : "false";
      r.effective_samples = run.stats.verdict.whole.effective_samples;
      r.collisions_per_ball = run.stats.verdict.whole.collisions_per_ball;
      r.tau_int = sim::tau_in_collisions_per_ball(run.stats.verdict.whole);
      r.suggested = run.stats.verdict.suggested_collisions_per_ball;
      r.verdict = sim::describe(run.stats.verdict, run.stats.criteria);
    }
    r.v_e = run.meta.v_e;
    // Next to the lower wall: the first pair of bins, whole run.
    const auto& tp = run.stats.pairs.at("T_plus");
    const auto& tm = run.stats.pairs.at("T_minus");
    const auto& np = run.stats.pairs.at("N_plus");
    const auto& nm = run.stats.pairs.at("N_minus");
    r.t_ratio = tp.at(tp.rows - 1, 0) / tm.at(tm.rows - 1, 0);
    r.n_ratio = np.at(np.rows - 1, 0) / nm.at(nm.rows - 1, 0);
    if (const auto R = run.stats.pairs.find("R"); R != run.stats.pairs.end())
      r.r_centre = R->second.at(R->second.rows - 1, R->second.cols / 2);
    if (run.gravity != 0.0) r.z_peak = densest_height(run);
    r.ok = true;
  } catch (const std::exception&) {
    r.ok = false;
  }
  for (const auto& e : fs::directory_iterator(st.dir))
    if (e.is_regular_file()) r.files.push_back(fs::relative(e.path(), out).string());
  std::sort(r.files.begin(), r.files.end());
  return r;
}

void summary_figures(const Sweep& sw, const std::vector<CaseResult>& res, const fs::path& out, bool quiet) {
  std::map<std::string, std::vector<size_t>> groups;
  for (size_t i = 0; i < sw.cases.size(); ++i)
    if (res[i].ok) groups[sw.cases[i].group].push_back(i);
  if (groups.empty()) return;
  const render::Rgb colours[] = {{0.85f, 0.1f, 0.1f}, {0.1f, 0.25f, 0.85f}, {0.0f, 0.6f, 0.6f}, {0, 0, 0},
                                 {0.55f, 0.55f, 0.55f}, {0.1f, 0.6f, 0.1f}, {0.55f, 0.1f, 0.65f}, {0.85f, 0.7f, 0.0f}};
  const std::vector<double> dashes[] = {{}, {5, 3}, {1, 2.5}};
  // R at the centre where any case is rough (a smooth case has no spin to draw).
  const bool rough = any_rough(res);
  std::vector<std::pair<std::string, std::string>> summaries = {{"T", "T_{+} / T_{−}"}, {"N", "N_{+} / N_{−}"}};
  if (rough) summaries.push_back({"R", "R = T_{rot} / T_{tr}"});
  const bool gravity = any_gravity(res);
  if (gravity) summaries.push_back({"Z", "z_{max} / L"});
  for (const auto& [what, label] : summaries) {
    render::Figure f;
    apply_style(style_of(FigurePreset::Page), f);
    render::Panel p;
    p.title = what == "Z"   ? "the densest bin's height z_{max} / L (1/2: a cluster in the middle; 0: a bed on the floor)"
              : label + (what == "R" ? " at the centre (z = L/2)" : " next to the lower wall (z = 1.5)");
    p.x.label = sw.first_key.empty() ? "case" : sw.first_key;
    p.x.log = spans_decades(sw);
    p.y.label = label;
    p.legend_place = render::LegendPlace::Outside;  // one line per group: many
    for (const auto& [group, idx] : groups) {
      std::vector<size_t> sorted = idx;
      std::sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) { return sw.cases[a].order_value < sw.cases[b].order_value; });
      render::Series s;
      s.label = group;
      // Colour by [[case]] (the drive), line style by the other varied keys (e).
      const SweepCase& first = sw.cases[sorted.front()];
      s.color = colours[first.table % 8];
      s.dash = dashes[first.variant % 3];
      for (size_t i : sorted) {
        const double y = what == "T" ? res[i].t_ratio : what == "N" ? res[i].n_ratio : what == "R" ? res[i].r_centre : res[i].z_peak;
        if ((what == "R" || what == "Z") && !std::isfinite(y)) continue;  // a smooth case, one without gravity
        s.x.push_back(sw.cases[i].order_value);
        s.y.push_back(y);
      }
      if (s.x.empty()) continue;
      p.series.push_back(std::move(s));
    }
    f.panels.push_back(std::move(p));
    for (const char* format : {"png", "pdf"}) {
      io::OutputFile file(out / ("summary-" + what + "." + format), true);
      render::save_figure(f, file.temp_path().string(), format);
      file.commit();
    }
  }
  if (!quiet)
    std::fprintf(stderr, "vibrobox sweep: wrote %s and %s%s%s\n", (out / "summary-T.png").c_str(),
                 (out / "summary-N.png").c_str(), rough ? " and summary-R.png" : "", gravity ? " and summary-Z.png" : "");
}

int steady_count(const std::vector<CaseResult>& res) {
  return static_cast<int>(std::count_if(res.begin(), res.end(), [](const CaseResult& r) { return r.steady == "true"; }));
}

// A case's length and tau_int; not steady, the length its verdict asks for.
std::string length_line(const CaseResult& r) {
  if (r.steady == "null") return "";
  char b[160];
  std::snprintf(b, sizeof b, "%.4g collisions per ball, tau_int %.2g", r.collisions_per_ball, r.tau_int);
  std::string out = b;
  if (r.steady == "false" && std::isfinite(r.suggested)) {
    std::snprintf(b, sizeof b, "; needs about %.2g", r.suggested);
    out += b;
  }
  return out;
}

void manifest(const Sweep& sw, const std::vector<CaseStatus>& st, const std::vector<CaseResult>& res, const fs::path& out) {
  io::OutputFile file(out / "manifest.json", true);
  {
    std::ofstream m(file.temp_path());
    m << "{\n  \"sweep\": " << json(sw.file.string()) << ",\n  \"base\": " << json(sw.base.string())
      << ",\n  \"cases\": [\n";
    for (size_t i = 0; i < sw.cases.size(); ++i) {
      const SweepCase& c = sw.cases[i];
      m << "    {\"name\": " << json(c.name) << ", \"group\": " << json(c.group) << ", \"state\": "
        << json(st[i].state) << ", \"message\": " << json(st[i].message) << ", \"hash\": " << json(c.hash)
        << ", \"overrides\": [";
      for (size_t k = 0; k < c.overrides.size(); ++k) m << (k ? ", " : "") << json(c.overrides[k]);
      m << "], \"convergence\": " << number(res[i].convergence) << ", \"steady\": " << res[i].steady
        << ", \"effective_samples\": " << number(res[i].effective_samples)
        << ", \"collisions_per_ball\": " << number(res[i].collisions_per_ball)
        << ", \"tau_int_collisions_per_ball\": " << number(res[i].tau_int)
        << ", \"suggested_collisions_per_ball\": " << number(res[i].suggested)
        << ", \"verdict\": " << json(res[i].verdict)
        << ", \"V_e\": " << number(res[i].v_e) << ", \"R_centre\": " << number(res[i].r_centre)
        << ", \"z_max_over_L\": " << number(res[i].z_peak) << ", \"files\": [";
      for (size_t k = 0; k < res[i].files.size(); ++k) m << (k ? ", " : "") << json(res[i].files[k]);
      m << "]}" << (i + 1 < sw.cases.size() ? "," : "") << "\n";
    }
    m << "  ]\n}\n";
  }
  file.commit();
}

void index_html(const Sweep& sw, const std::vector<CaseStatus>& st, const std::vector<CaseResult>& res, const fs::path& out) {
  std::map<std::string, std::vector<size_t>> groups;
  std::vector<std::string> order;
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    if (!groups.count(sw.cases[i].group)) order.push_back(sw.cases[i].group);
    groups[sw.cases[i].group].push_back(i);
  }
  io::OutputFile file(out / "index.html", true);
  {
    std::ofstream h(file.temp_path());
    h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html(sw.file.stem().string())
      << "</title>\n<style>body{font-family:sans-serif;margin:1em}figure{display:inline-block;margin:4px;"
         "text-align:center;font-size:12px}img{border:1px solid #ccc}.failed{width:320px;height:180px;"
         "background:#fdd;display:flex;align-items:center;justify-content:center}</style></head>\n<body>\n<h1>"
      << html(sw.file.filename().string()) << "</h1>\n<p>" << sw.cases.size() << " cases, "
      << steady_count(res) << " of " << sw.cases.size() << " steady. Summary: "
      << "<a href=\"summary-T.png\"><img src=\"summary-T.png\" height=\"120\"></a> "
      << "<a href=\"summary-N.png\"><img src=\"summary-N.png\" height=\"120\"></a> "
      << (any_rough(res) ? "<a href=\"summary-R.png\"><img src=\"summary-R.png\" height=\"120\"></a> " : "")
      << (any_gravity(res) ? "<a href=\"summary-Z.png\"><img src=\"summary-Z.png\" height=\"120\"></a> " : "")
      << "<a href=\"manifest.json\">manifest</a></p>\n";
    for (const auto& g : order) {
      std::vector<size_t> idx = groups[g];
      std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return sw.cases[a].order_value < sw.cases[b].order_value; });
      h << "<h2>" << html(g) << "</h2>\n<div>\n";
      for (size_t i : idx) {
        const SweepCase& c = sw.cases[i];
        const std::string base = "cases/" + c.name + "/";
        const bool has_thumb = std::find(res[i].files.begin(), res[i].files.end(), "cases/" + c.name + "/thumb-perigee.png") != res[i].files.end();
        h << "<figure>";
        if (has_thumb)
          h << "<a href=\"" << base << "fig4a.png\"><img src=\"" << base << "thumb-perigee.png\" width=\"320\" height=\"180\" alt=\""
            << html(c.name) << "\"></a>";
        else
          h << "<div class=\"failed\">" << html(st[i].state) << " " << html(st[i].message) << "</div>";
        h << "<figcaption>"
          << html(sw.first_key.empty() ? c.name : sw.first_key + " = " + c.order_key)
          << (res[i].steady == "false" ? " (not steady)" : "") << "<br>" << html(length_line(res[i])) << "<br>";
        std::vector<std::string> figures = study_figures();
        for (const auto* more : {&study_rough_figures(), &study_gravity_figures()})
          figures.insert(figures.end(), more->begin(), more->end());
        for (const std::string& f : figures) {
          const std::string rel = base + f + ".png";
          if (std::find(res[i].files.begin(), res[i].files.end(), rel) != res[i].files.end())
            h << "<a href=\"" << rel << "\">" << f << "</a> ";
        }
        const std::string data = base + c.name + ".h5";
        if (std::find(res[i].files.begin(), res[i].files.end(), data) != res[i].files.end())
          h << "<a href=\"" << data << "\">data</a> ";
        h << "<a href=\"" << base << "case.log\">log</a></figcaption></figure>\n";
      }
      h << "</div>\n";
    }
    // For checks in a browser: how many images loaded, how many did not.
    h << "<script>window.addEventListener('load',function(){var ok=0,bad=0;for(const i of document.images)"
         "{if(i.complete&&i.naturalWidth>0)ok++;else bad++;}document.title='images: '+ok+' loaded, '+bad+' broken';});"
         "</script>\n</body></html>\n";
  }
  file.commit();
}

}  // namespace

const std::vector<std::string>& study_figures() {
  static const std::vector<std::string> names = {"fig3b", "fig3c", "fig4a", "fig4b", "fig4c", "profiles"};
  return names;
}

const std::vector<std::string>& study_rough_figures() {
  static const std::vector<std::string> names = {"rotation", "pdf_wx"};
  return names;
}

const std::vector<std::string>& study_gravity_figures() {
  static const std::vector<std::string> names = {"density"};
  return names;
}

void write_study_report(const Sweep& sw, const std::vector<CaseStatus>& st, const fs::path& out, bool quiet) {
  std::vector<CaseResult> res;
  for (size_t i = 0; i < sw.cases.size(); ++i) res.push_back(read_case(sw.cases[i], st[i], out));
  summary_figures(sw, res, out, quiet);
  manifest(sw, st, res, out);
  index_html(sw, st, res, out);
  if (quiet) return;
  std::fprintf(stderr, "vibrobox sweep: %d of %zu cases steady\n", steady_count(res), sw.cases.size());
  for (size_t i = 0; i < sw.cases.size(); ++i)
    if (res[i].steady == "false")
      std::fprintf(stderr, "vibrobox sweep: not steady: %s: %s\n", sw.cases[i].name.c_str(), length_line(res[i]).c_str());
  std::fprintf(stderr, "vibrobox sweep: wrote %s\n", (out / "index.html").c_str());
}

}  // namespace app
