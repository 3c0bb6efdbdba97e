#include "app/products/figures.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/data_file.h"
#include "app/scene/text.h"
#include "io/hdf5.h"

namespace app {
namespace {

using render::Rgb;

// The paper's curve colours, in order: red, blue, blue-green, black, grey, green, purple, yellow.
const Rgb kColours[] = {{0.85f, 0.10f, 0.10f}, {0.10f, 0.25f, 0.85f}, {0.00f, 0.60f, 0.60f},
                        {0.00f, 0.00f, 0.00f}, {0.55f, 0.55f, 0.55f}, {0.10f, 0.60f, 0.10f},
                        {0.55f, 0.10f, 0.65f}, {0.85f, 0.70f, 0.00f}};
// Line styles of the 4 windows: solid, dashed, dotted, dash-dot.
const std::vector<double> kDashes[] = {{}, {5, 3}, {1, 2.5}, {6, 2.5, 1, 2.5}};


std::string law_short(const sim::DriveParams& d) {
  const bool sym = std::abs(d.asymmetry - 0.5) < 1e-9;
  if (d.law == sim::Law::Sawtooth) return sym ? "ST Sym" : "ST Nsym";
  if (d.law == sim::Law::Biparabolic) return sym ? "BP Sym" : "BP Nsym";
  return sim::law_name(d.law);
}

// The pdf position of a run nearest to z; -1 if none within half a bin.
int position_near(const sim::PdfTable& p, double z, double bin) {
  int best = -1;
  double d = bin / 2 + 1e-9;
  for (size_t k = 0; k < p.z.size(); ++k)
    if (std::abs(p.z[k] - z) <= d) d = std::abs(p.z[k] - z), best = static_cast<int>(k);
  return best;
}

// A pdf panel: p(v | z) at the given positions (fractions of L), whole run.
render::Panel pdf_panel(const RunData& r, int component, const std::vector<double>& fractions,
                        const std::vector<std::string>& names, bool log) {
  const sim::PdfTable& p = r.stats.pdf[component];
  const char* comp = component == 0 ? "z" : (component == 1 ? "x" : "y");
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = std::string("V_") + comp + " / V_e";
  panel.y.label = std::string("p(V_") + comp + " | z)";
  panel.y.log = log;
  const double bin = r.stats.z.size() > 1 ? r.stats.z[1] - r.stats.z[0] : 1.0;
  const double ve = r.meta.v_e > 0 ? r.meta.v_e : 1.0;
  std::string missing;
  for (size_t i = 0; i < fractions.size(); ++i) {
    const int k = position_near(p, fractions[i] * r.height, bin);
    if (k < 0) {
      missing += (missing.empty() ? "" : ", ") + names[i];
      continue;
    }
    render::Series s;
    s.color = kColours[i % 8];
    s.label = "z = " + names[i];
    // Balls beyond the speed range are in the density's normalisation but not drawn: say so.
    const double outside = p.overflow_fraction(p.rows - 1, k);
    if (outside > 0) {
      const double vmax = p.v.back() + (p.v[1] - p.v[0]) / 2;
      s.label +=
          " (" + fmt("%.2g", 100 * outside) + "% beyond ±" + fmt("%.3g", vmax / ve) + " V_e)";
    }
    for (int b = 0; b < p.bins; ++b) {
      s.x.push_back(p.v[b] / ve);
      s.y.push_back(p.at(p.rows - 1, k, b) * ve);
    }
    panel.series.push_back(std::move(s));
  }
  if (!missing.empty()) panel.note = panel.series.empty() ? "no pdf at these z in this file" : "";
  if (log) panel.y.lo = 1e-4;
  return panel;
}

// Profiles along z (pair averages) of the 4 windows: name_plus and name_minus.
render::Panel window_panel(const RunData& r, const std::string& name, const std::string& symbol) {
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = "z";
  panel.y.label = symbol + "_{+}, " + symbol + "_{−}";
  for (int sign = 0; sign < 2; ++sign) {
    const sim::Table& t = r.stats.pairs.at(name + (sign == 0 ? "_plus" : "_minus"));
    for (int w = 0; w < std::min(4, t.rows - 1); ++w) {
      render::Series s;
      s.color = kColours[sign];
      s.dash = kDashes[w];
      s.width = 1.3;
      s.label = symbol + (sign == 0 ? "_{+}" : "_{−}") + " window " + std::to_string(w + 1);
      for (int c = 0; c < t.cols; ++c) {
        s.x.push_back(r.stats.z_pair[c]);
        s.y.push_back(t.at(w, c));
      }
      panel.series.push_back(std::move(s));
    }
  }
  return panel;
}

// Whole-run profiles along z with error bands: each name with its label and colour index.
render::Panel profile_panel(const RunData& r, const std::vector<std::pair<std::string, std::string>>& names,
                            const std::string& ylabel) {
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = "z";
  panel.y.label = ylabel;
  int colour = 0;
  for (const auto& [name, label] : names) {
    const sim::Table& t = r.stats.pairs.at(name);
    render::Series s;
    s.color = kColours[colour++ % 8];
    s.label = label;
    s.band = true;
    for (int c = 0; c < t.cols; ++c) {
      s.x.push_back(r.stats.z_pair[c]);
      s.y.push_back(t.at(t.rows - 1, c));
      s.err.push_back(t.err(t.rows - 1, c));
    }
    panel.series.push_back(std::move(s));
  }
  return panel;
}

render::Panel drive_panel(const RunData& r) {
  render::Panel panel;
  panel.title = "drive laws (b = " + fmt("%g", r.drive.amplitude) + ", T = " + fmt("%g", r.drive.period) + ")";
  panel.x.label = "t / T";
  panel.y.label = "s(t) / b";
  panel.y.lo = -1.15, panel.y.hi = 1.15;
  const double alpha = std::abs(r.drive.asymmetry - 0.5) > 1e-9 ? r.drive.asymmetry : 0.25;
  struct Law {
    sim::Law law;
    double a;
    const char* label;
  };
  const Law laws[] = {{sim::Law::Sawtooth, 0.5, "ST Sym"},
                      {sim::Law::Sawtooth, alpha, "ST Nsym"},
                      {sim::Law::Biparabolic, 0.5, "BP Sym"},
                      {sim::Law::Biparabolic, alpha, "BP Nsym"},
                      {sim::Law::Static, 0.5, "thermal (static walls)"}};
  int colour = 0;
  for (const Law& l : laws) {
    sim::DriveParams d = r.drive;
    d.law = l.law, d.asymmetry = l.a;
    const auto w = sim::make_wall_law(d, r.height);
    render::Series s;
    s.color = kColours[colour++];
    s.label = std::string(l.label) + (l.a != 0.5 ? " (α = " + fmt("%g", l.a) + ")" : "");
    for (int k = 0; k <= 400; ++k) {
      const double t = k / 400.0;
      s.x.push_back(t);
      s.y.push_back(w->offset(t * d.period) / (d.amplitude > 0 ? d.amplitude : 1.0));
    }
    panel.series.push_back(std::move(s));
  }
  return panel;
}

const std::vector<double> kFig3 = {1.0 / 10, 3.0 / 10, 1.0 / 2, 7.0 / 10, 9.0 / 10};
const std::vector<std::string> kFig3Names = {"L/10", "3L/10", "L/2", "7L/10", "9L/10"};
const std::vector<double> kFig4 = {1.0 / 30, 1.0 / 10, 1.0 / 6, 7.0 / 30, 3.0 / 10, 11.0 / 30, 13.0 / 30, 1.0 / 2};
const std::vector<std::string> kFig4Names = {"L/30", "L/10", "L/6", "7L/30", "3L/10", "11L/30", "13L/30", "L/2"};

}  // namespace

render::Figure make_figure(const std::string& name, const std::vector<RunData>& runs) {
  const int need = figure_inputs(name);
  if (static_cast<int>(runs.size()) != need)
    throw std::runtime_error("figure " + name + " takes " + std::to_string(need) + " data file" +
                             (need > 1 ? "s" : "") + ", got " + std::to_string(runs.size()));
  render::Figure f;
  const RunData& r = runs[0];
  if (name == "fig3a") f.panels.push_back(drive_panel(r));
  else if (name == "fig3b") f.panels.push_back(pdf_panel(r, 1, kFig3, kFig3Names, false));
  else if (name == "fig3c") f.panels.push_back(pdf_panel(r, 0, kFig3, kFig3Names, false));
  else if (name == "fig4a") f.panels.push_back(pdf_panel(r, 0, kFig4, kFig4Names, true));
  else if (name == "fig4b") f.panels.push_back(window_panel(r, "P", "P"));
  else if (name == "fig4c") f.panels.push_back(window_panel(r, "T", "T"));
  else if (name == "fig5") {
    f.cols = 2, f.width = 1500;
    for (const RunData& run : runs) f.panels.push_back(pdf_panel(run, 0, kFig4, kFig4Names, true));
  } else if (name == "fig6") {
    f.cols = 2, f.rows = 3, f.width = 1400, f.height = 1500;
    for (int row = 0; row < 3; ++row)
      for (const RunData& run : runs) {
        if (row == 0)
          f.panels.push_back(profile_panel(run, {{"n", "N"}, {"N_plus", "N_{+}"}, {"N_minus", "N_{−}"}}, "N, N_{+}, N_{−}"));
        else if (row == 1)
          f.panels.push_back(profile_panel(run, {{"T_plus", "T_{+}"}, {"T_minus", "T_{−}"}}, "T_{+}, T_{−}"));
        else
          f.panels.push_back(profile_panel(run, {{"P_plus", "P_{+}"}, {"P_minus", "P_{−}"}}, "P_{+}, P_{−}"));
      }
  } else if (name == "profiles") {
    // One run's N, N+-, T+-, P+- along z, stacked.
    f.rows = 3, f.height = 1500;
    f.panels.push_back(profile_panel(r, {{"n", "N"}, {"N_plus", "N_{+}"}, {"N_minus", "N_{−}"}}, "N, N_{+}, N_{−}"));
    f.panels.push_back(profile_panel(r, {{"T_plus", "T_{+}"}, {"T_minus", "T_{−}"}}, "T_{+}, T_{−}"));
    f.panels.push_back(profile_panel(r, {{"P_plus", "P_{+}"}, {"P_minus", "P_{−}"}}, "P_{+}, P_{−}"));
  } else {
    throw std::runtime_error("unknown figure '" + name + "'");
  }
  return f;
}

void warn_if_empty(const render::Figure& figure, const std::string& name) {
  for (const auto& p : figure.panels)
    if (!render::has_data(p))
      std::fprintf(stderr, "vibrobox: %s: panel \"%s\" has no data to draw\n", name.c_str(), p.title.c_str());
}

std::vector<render::Figure> make_animation(const std::string& name, const RunData& r) {
  const int k = static_cast<int>(r.stats.phase.size());
  if (k == 0)
    throw std::runtime_error(r.path + ": no phase-resolved statistics (run the scene with stats.phase_bins > 0)");
  std::vector<render::Figure> frames;
  for (int j = 0; j < k; ++j) {
    RunData at = r;  // this phase bin as a run of its own (row "whole run" = the bin)
    render::Figure f;
    if (name == "phase_pdf_vz") {
      sim::PdfTable one = r.stats.phase_pdf_vz;
      const size_t per = static_cast<size_t>(one.positions) * one.bins;
      one.value.assign(r.stats.phase_pdf_vz.value.begin() + j * per, r.stats.phase_pdf_vz.value.begin() + (j + 1) * per);
      one.count.assign(r.stats.phase_pdf_vz.count.begin() + j * per, r.stats.phase_pdf_vz.count.begin() + (j + 1) * per);
      const size_t out = static_cast<size_t>(one.positions) * 2;  // overflow of this phase bin
      one.overflow.assign(r.stats.phase_pdf_vz.overflow.begin() + j * out,
                          r.stats.phase_pdf_vz.overflow.begin() + (j + 1) * out);
      one.rows = 1;
      at.stats.pdf[0] = one;
      render::Panel p = pdf_panel(at, 0, kFig4, kFig4Names, true);
      p.y.lo = 1e-4, p.y.hi = 10.0;
      p.x.lo = -r.stats.phase_pdf_vz.v.back() / (r.meta.v_e > 0 ? r.meta.v_e : 1.0);
      p.x.hi = -*p.x.lo;
      p.title = r.title + ", phase " + fmt("%.3f", r.stats.phase[j]);
      f.panels.push_back(p);
    } else if (name == "phase_profiles") {
      for (const auto& [key, table] : r.stats.phase_profiles) {
        sim::Table one{1, table.cols, std::vector<double>(table.value.begin() + j * table.cols, table.value.begin() + (j + 1) * table.cols),
                       std::vector<double>(table.cols, NAN)};
        at.stats.pairs[key] = one;  // plotted against the raw bins below
      }
      at.stats.z_pair = r.stats.z;
      render::Panel p = profile_panel(at, {{"n", "N"}, {"T_plus", "T_{+} x 10"}, {"T_minus", "T_{−} x 10"}}, "N, 10 T_{+}, 10 T_{−}");
      for (size_t s = 1; s < p.series.size(); ++s)
        for (double& y : p.series[s].y) y *= 10;
      p.y.lo = 0.0;
      double top = 1.0;
      for (const auto& [key, table] : r.stats.phase_profiles)
        if (key == "n" || key == "T_plus" || key == "T_minus")
          for (double v : table.value)
            if (std::isfinite(v)) top = std::max(top, key == "n" ? v : 10 * v);
      p.y.hi = top * 1.05;
      p.title = r.title + ", phase " + fmt("%.3f", r.stats.phase[j]);
      f.panels.push_back(p);
    } else {
      throw std::runtime_error("unknown animated figure '" + name + "'");
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

RunData read_run_data(const std::string& path) {
  RunData r;
  r.path = path;
  h5::Handle file = io::open_data_file(path);
  try {
    r.stats = io::read_stats(file.id(), &r.meta);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!h5::exists(file.id(), "parameters")) throw std::runtime_error(path + ": no /parameters");
  h5::Handle params = h5::open_group(file.id(), "parameters");
  r.drive.law = sim::law_from_name(h5::read_string_attribute(params.id(), "drive.law"));
  r.drive.amplitude = h5::read_double_attribute(params.id(), "drive.amplitude");
  r.drive.period = h5::read_double_attribute(params.id(), "drive.period");
  // The saw-tooth's and the bi-parabola's only (files of other laws have none).
  if (h5::has_attribute(params.id(), "drive.asymmetry"))
    r.drive.asymmetry = h5::read_double_attribute(params.id(), "drive.asymmetry");
  const int n = static_cast<int>(h5::read_double_attribute(params.id(), "gas.N"));
  const double e = h5::read_double_attribute(params.id(), "gas.e");
  r.height = r.stats.z.empty() ? 60.0 : r.stats.z.back() + r.stats.z.front();  // bins are symmetric
  r.title = law_short(r.drive) + ", N = " + std::to_string(n) + ", e = " + fmt("%g", e);
  return r;
}

}  // namespace app
