#include "app/products/figures.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/products/figure_panels.h"
#include "render/plot_layout.h"
#include "app/scene/drive_reader.h"
#include "io/data_file.h"
#include "app/scene/text.h"
#include "io/hdf5.h"

namespace app {
namespace {

const std::vector<double> kFig3 = {1.0 / 10, 3.0 / 10, 1.0 / 2, 7.0 / 10, 9.0 / 10};
const std::vector<std::string> kFig3Names = {"L/10", "3L/10", "L/2", "7L/10", "9L/10"};
const std::vector<double> kFig4 = {1.0 / 30, 1.0 / 10, 1.0 / 6, 7.0 / 30, 3.0 / 10, 11.0 / 30, 13.0 / 30, 1.0 / 2};
const std::vector<std::string> kFig4Names = {"L/30", "L/10", "L/6", "7L/30", "3L/10", "11L/30", "13L/30", "L/2"};

// A figure of several panels for a caption: each tagged (a), (b), ... row by row; its columns
// headed by their runs' names (drawn even without titles); a figure of one column names its run
// once, over the first panel.
void head_and_tag(render::Figure& f) {
  if (f.panels.size() < 2) return;
  for (size_t i = 0; i < f.panels.size(); ++i) {
    render::Panel& p = f.panels[i];
    p.tag = std::string("(") + char('a' + i % 26) + ")";
    const bool top = static_cast<int>(i) < f.cols;
    if (!top) p.title.clear();
    p.heading = top && f.cols > 1;
  }
}

}  // namespace

// fig6's and profiles' three rows for one run: N, T, P along z.
render::Panel zrow_panel(const RunData& r, int row, bool windows) {
  const double v2 = speed_unit(r) * speed_unit(r);
  const std::vector<Quantity> q[] = {number_quantities(), temperature_quantities(), pressure_quantities()};
  const char* label[] = {kNumberLabel, kTemperatureLabel, kPressureLabel};
  const double scale = row == 0 ? 1.0 : v2;
  return windows ? window_panel(r, q[row], label[row], scale) : profile_panel(r, q[row], label[row], scale);
}

// The legend fig6 and profiles share under their panels: a colour per quantity and sign, and the
// windows' line styles where the panels draw windows.
std::vector<render::LegendEntry> zrow_legend(bool windows) {
  std::vector<render::LegendEntry> out = {{"N", paper_colour(3), 1.6, {}},
                                          {"N_{+}, T_{+}, P_{+}", paper_colour(0), 1.6, {}},
                                          {"N_{−}, T_{−}, P_{−}", paper_colour(1), 1.6, {}}};
  for (int w = 0; windows && w < 4; ++w)
    out.push_back(window_entry(w));
  return out;
}

// fig5's legend: the positions, each with the most either run lost beyond its speed range.
std::vector<render::LegendEntry> pdf_legend(const std::vector<render::Panel>& panels) {
  std::vector<render::LegendEntry> out;
  for (size_t i = 0; i < kFig4Names.size(); ++i) {
    std::string label = "z = " + kFig4Names[i], lost;
    double most = 0;
    for (const auto& p : panels)
      for (const auto& s : p.series)
        if (s.label.rfind(label + " (", 0) == 0) {  // "z = L/30 (8.3% beyond ±9 V_e)"
          const double pct = std::strtod(s.label.c_str() + label.size() + 2, nullptr);
          if (pct > most) most = pct, lost = s.label.substr(label.size());
        }
    out.push_back({label + lost, paper_colour(static_cast<int>(i)), 1.6, {}});
  }
  return out;
}

namespace {

// The rotation figure's three rows: T_tr and T_rot, and their ratio R, along z in each window;
// T_rot's axes and its split by the sign of vz over the whole run.
void add_rotation_panels(const RunData& r, render::Figure& f) {
  const double v2 = speed_unit(r) * speed_unit(r);
  f.rows = 3;
  f.panels.push_back(window_panel(r, {{"T_tr", "T_{tr}", 3}, {"T_rot", "T_{rot}", 0}}, "T / m V_e^{2}", v2));
  f.panels.push_back(window_panel(r, {{"R", "R", 5}}, "R = T_{rot} / T_{tr}", 1.0));
  f.panels.push_back(profile_panel(r,
                                   {{"Trot_x", "T_{rot,x}", 2},
                                    {"Trot_y", "T_{rot,y}", 7},
                                    {"Trot_z", "T_{rot,z}", 6},
                                    {"T_rot_plus", "T_{rot,+}", 0},
                                    {"T_rot_minus", "T_{rot,−}", 1}},
                                   "T_{rot} / m V_e^{2}", v2));
}

}  // namespace

render::Figure make_figure(const std::string& name, const std::vector<RunData>& runs, const FigureStyle& style) {
  const int need = figure_inputs(name);
  if (static_cast<int>(runs.size()) != need)
    throw std::runtime_error("figure " + name + " takes " + std::to_string(need) + " data file" +
                             (need > 1 ? "s" : "") + ", got " + std::to_string(runs.size()));
  render::Figure f;
  const RunData& r = runs[0];
  const double v2 = speed_unit(r) * speed_unit(r);
  if (name == "fig3a") f.panels.push_back(drive_panel(r));
  else if (name == "fig3b") f.panels.push_back(pdf_panel(r, 1, kFig3, kFig3Names, false));
  else if (name == "fig3c") f.panels.push_back(pdf_panel(r, 0, kFig3, kFig3Names, false));
  else if (name == "fig4a") f.panels.push_back(pdf_panel(r, 0, kFig4, kFig4Names, true));
  else if (name == "fig4b") f.panels.push_back(window_panel(r, pressure_quantities(), kPressureLabel, v2));
  else if (name == "fig4c") f.panels.push_back(window_panel(r, temperature_quantities(), kTemperatureLabel, v2));
  else if (name == "fig5") {
    f.cols = 2;
    for (const RunData& run : runs) f.panels.push_back(pdf_panel(run, 0, kFig4, kFig4Names, true));
    render::share_axes(f.panels);  // compared on the same axes
    f.legend = pdf_legend(f.panels);
  } else if (name == "fig6") {
    // The paper's Fig. 6: each run a column, headed by its name; the 4 windows in every panel;
    // a row's quantity on one scale in both columns.
    f.cols = 2, f.rows = 3;
    for (int row = 0; row < 3; ++row) {
      std::vector<render::Panel> pair;
      for (const RunData& run : runs) pair.push_back(zrow_panel(run, row, true));
      render::share_axes(pair);
      for (render::Panel& p : pair) f.panels.push_back(std::move(p));
    }
    f.legend = zrow_legend(true);
  } else if (name == "rotation" || name == "pdf_wx") {
    if (!r.stats.profiles.count("T_rot"))
      throw std::runtime_error(r.path + ": figure " + name +
                               " draws a rough gas's spins, and this file is of a smooth gas "
                               "(gas.beta = -1)");
    if (name == "pdf_wx") f.panels.push_back(spin_pdf_panel(r, kFig3, kFig3Names));
    else add_rotation_panels(r, f);
  } else if (name == "density") {
    f.panels.push_back(density_panel(r));
  } else if (name == "profiles") {
    // One run's N, N+-, T+-, P+- along z over the whole run, stacked.
    f.rows = 3;
    for (int row = 0; row < 3; ++row) f.panels.push_back(zrow_panel(r, row, false));
    f.legend = zrow_legend(false);
  } else {
    throw std::runtime_error("unknown figure '" + name + "'");
  }
  if (!f.legend.empty())
    for (auto& p : f.panels) p.legend = false;
  head_and_tag(f);
  apply_style(style, f);
  return f;
}

void warn_if_empty(const render::Figure& figure, const std::string& name) {
  for (const auto& p : figure.panels)
    if (!render::has_data(p))
      std::fprintf(stderr, "vibrobox: %s: panel \"%s\" has no data to draw\n", name.c_str(), p.title.c_str());
}

namespace {

// Frame j of phase_pdf_vz: the Fig. 4a pdfs of phase bin j, on axes fixed over the movie.
render::Panel phase_pdf_panel(const RunData& r, int j) {
  RunData at = r;  // this phase bin as a run of its own (row "whole run" = the bin)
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
  p.x.lo = -r.stats.phase_pdf_vz.v.back() / speed_unit(r);
  p.x.hi = -*p.x.lo;
  return p;
}

// Frame j of phase_profiles: n, 10 T+ and 10 T- along z in phase bin j, on a fixed y range.
render::Panel phase_profile_panel(const RunData& r, int j) {
  RunData at = r;
  for (const auto& [key, table] : r.stats.phase_profiles) {
    const auto row = table.value.begin() + j * table.cols;
    at.stats.pairs[key] = sim::Table{1, table.cols, std::vector<double>(row, row + table.cols),
                                     std::vector<double>(table.cols, NAN)};
  }
  at.stats.z_pair = r.stats.z;  // plotted against the raw bins
  const double v2 = speed_unit(r) * speed_unit(r);
  render::Panel p = profile_panel(at, {{"n", "N", 3}}, "N (balls per bin), 10 T_{±} / m V_e^{2}", 1.0);
  render::Panel t = profile_panel(at, {{"T_plus", "10 T_{+}", 0}, {"T_minus", "10 T_{−}", 1}}, "", v2 / 10);
  for (auto& s : t.series) p.series.push_back(std::move(s));
  double top = 1.0;
  for (const auto& [key, table] : r.stats.phase_profiles)
    if (key == "n" || key == "T_plus" || key == "T_minus")
      for (double v : table.value)
        if (std::isfinite(v)) top = std::max(top, key == "n" ? v : 10 * v / v2);
  p.y.lo = 0.0, p.y.hi = top * 1.05;
  p.legend_place = render::LegendPlace::Outside;  // the same place in every frame
  return p;
}

}  // namespace

std::vector<render::Figure> make_animation(const std::string& name, const RunData& r, const FigureStyle& style) {
  const int k = static_cast<int>(r.stats.phase.size());
  if (k == 0)
    throw std::runtime_error(r.path + ": no phase-resolved statistics (run the scene with stats.phase_bins > 0)");
  if (name != "phase_pdf_vz" && name != "phase_profiles")
    throw std::runtime_error("unknown animated figure '" + name + "'");
  std::vector<render::Panel> panels;
  for (int j = 0; j < k; ++j) {
    panels.push_back(name == "phase_pdf_vz" ? phase_pdf_panel(r, j) : phase_profile_panel(r, j));
    panels.back().title = r.title + ", phase " + fmt("%.3f", r.stats.phase[j]);
    apply_limits(style, panels.back());
  }
  render::Figure look;
  apply_style(style, look);
  if (name == "phase_pdf_vz") {
    // The legend still over the movie, where the curves of all its frames cross it least.
    const int slot = render::quietest_legend_slot(look, panels);
    for (auto& p : panels) p.legend_place = render::LegendPlace::Slot, p.legend_slot = slot;
  }
  std::vector<render::Figure> frames;
  for (auto& p : panels) {
    render::Figure f = look;
    f.panels = {std::move(p)};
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
  r.n = n;
  // Thermal walls' temperatures, gravity and its jitter: what the density figure's barometric law needs.
  if (r.drive.law == sim::Law::Thermal) {
    r.drive.t_lower = h5::read_double_attribute(params.id(), "drive.T0");
    r.drive.t_upper = h5::read_double_attribute(params.id(), "drive.T1");
  }
  if (h5::has_attribute(params.id(), "gravity.g")) r.gravity = h5::read_double_attribute(params.id(), "gravity.g");
  r.jitter = h5::has_attribute(params.id(), "gravity.jitter");
  const double e = h5::read_double_attribute(params.id(), "gas.e");
  r.height = r.stats.z.empty() ? 60.0 : r.stats.z.back() + r.stats.z.front();  // bins are symmetric
  r.title = paper_drive_name(r.drive) + ", N = " + std::to_string(n) + ", e = " + fmt("%g", e);
  if (r.gravity != 0.0) r.title += ", g = " + fmt("%.3g", r.gravity);
  if (r.jitter) r.title += " with g-jitter";
  // A rough gas's title names its tangential restitution.
  if (h5::has_attribute(params.id(), "gas.beta"))
    r.title += ", β = " + fmt("%g", h5::read_double_attribute(params.id(), "gas.beta"));
  return r;
}

}  // namespace app
