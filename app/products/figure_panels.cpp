#include "app/products/figure_panels.h"

#include <algorithm>
#include <cmath>

#include "app/scene/text.h"

namespace app {
namespace {

const render::Rgb kColours[] = {{0.85f, 0.10f, 0.10f}, {0.10f, 0.25f, 0.85f}, {0.00f, 0.60f, 0.60f},
                                {0.00f, 0.00f, 0.00f}, {0.55f, 0.55f, 0.55f}, {0.10f, 0.60f, 0.10f},
                                {0.55f, 0.10f, 0.65f}, {0.85f, 0.70f, 0.00f}};
const std::vector<double> kDashes[] = {{}, {5, 3}, {1, 2.5}, {6, 2.5, 1, 2.5}};

// The pdf position of a run nearest to z; -1 if none within half a bin.
int position_near(const sim::PdfTable& p, double z, double bin) {
  int best = -1;
  double d = bin / 2 + 1e-9;
  for (size_t k = 0; k < p.z.size(); ++k)
    if (std::abs(p.z[k] - z) <= d) d = std::abs(p.z[k] - z), best = static_cast<int>(k);
  return best;
}

// One position's pdf of the whole run as a series; its legend says what lies beyond the range.
render::Series pdf_series(const sim::PdfTable& p, int k, double ve, const std::string& name,
                          const char* unit = "V_e") {
  render::Series s;
  s.label = "z = " + name;
  const double outside = p.overflow_fraction(p.rows - 1, k);
  if (outside > 0) {
    const double vmax = p.v.back() + (p.v[1] - p.v[0]) / 2;
    s.label += " (" + fmt("%.2g", 100 * outside) + "% beyond ±" + fmt("%.3g", vmax / ve) + " " + unit + ")";
  }
  for (int b = 0; b < p.bins; ++b) {
    s.x.push_back(p.v[b] / ve);
    s.y.push_back(p.at(p.rows - 1, k, b) * ve);
  }
  return s;
}

// A linear pdf without its empty ends: the points beyond the last bins above a thousandth of its
// peak are dropped, so that the axis spans the distribution, not the whole speed range.
void trim_tails(render::Series& s, double fraction = 1e-3) {
  double peak = 0;
  for (double y : s.y)
    if (std::isfinite(y)) peak = std::max(peak, y);
  size_t a = 0, b = s.y.size();
  while (a < b && !(s.y[a] > fraction * peak)) ++a;
  while (b > a && !(s.y[b - 1] > fraction * peak)) --b;
  a = a > 0 ? a - 1 : a, b = b < s.y.size() ? b + 1 : b;  // one zero either side: the curve lands
  s.x = std::vector<double>(s.x.begin() + a, s.x.begin() + b);
  s.y = std::vector<double>(s.y.begin() + a, s.y.begin() + b);
}

// Row `row` of a /stats pair table along z, divided by scale, with its errors.
render::Series z_series(const RunData& r, const sim::Table& t, int row, double scale) {
  render::Series s;
  s.band = true;
  for (int c = 0; c < t.cols; ++c) {
    s.x.push_back(r.stats.z_pair[c]);
    s.y.push_back(t.at(row, c) / scale);
    s.err.push_back(t.error.empty() ? NAN : t.err(row, c) / scale);
  }
  return s;
}

}  // namespace

const char* const kZLabel = "z / D";

namespace {

// An empty panel along z: the run's title, z / D across, ylabel up.
render::Panel z_panel(const RunData& r, const std::string& ylabel) {
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = kZLabel;
  panel.y.label = ylabel;
  return panel;
}

}  // namespace

const char* const kNumberLabel = "N, N_{±} (balls per bin)";
const char* const kTemperatureLabel = "T_{±} / m V_e^{2}";
const char* const kPressureLabel = "P_{±} / m V_e^{2} per bin";

const render::Rgb& paper_colour(int k) { return kColours[k % 8]; }
const std::vector<double>& window_dash(int w) { return kDashes[w % 4]; }

render::Rgb window_colour(const render::Rgb& c, int w) {
  // Window 1 mixed 60% with white, then 40%, 20%, the last window the colour itself.
  static const float kWhite[] = {0.6f, 0.4f, 0.2f, 0.0f};
  const float f = kWhite[w % 4];
  return {c[0] + f * (1.0f - c[0]), c[1] + f * (1.0f - c[1]), c[2] + f * (1.0f - c[2])};
}

render::LegendEntry window_entry(int w) {
  return {"window " + std::to_string(w + 1), window_colour(kColours[3], w), 1.3, window_dash(w)};
}

double speed_unit(const RunData& r) { return r.meta.v_e > 0 ? r.meta.v_e : 1.0; }

std::vector<Quantity> number_quantities() { return {{"n", "N", 3}, {"N_plus", "N_{+}", 0}, {"N_minus", "N_{−}", 1}}; }
std::vector<Quantity> temperature_quantities() { return {{"T_plus", "T_{+}", 0}, {"T_minus", "T_{−}", 1}}; }
std::vector<Quantity> pressure_quantities() { return {{"P_plus", "P_{+}", 0}, {"P_minus", "P_{−}", 1}}; }

render::Panel pdf_panel(const RunData& r, int component, const std::vector<double>& fractions,
                        const std::vector<std::string>& names, bool log) {
  const sim::PdfTable& p = r.stats.pdf[component];
  const char* comp = component == 0 ? "z" : (component == 1 ? "x" : "y");
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = std::string("V_") + comp + " / V_e";
  panel.y.label = std::string("V_e p(V_") + comp + " | z)";
  panel.y.log = log;
  const double bin = r.stats.z.size() > 1 ? r.stats.z[1] - r.stats.z[0] : 1.0;
  for (size_t i = 0; i < fractions.size(); ++i) {
    const int k = position_near(p, fractions[i] * r.height, bin);
    if (k < 0) continue;
    render::Series s = pdf_series(p, k, speed_unit(r), names[i]);
    s.color = kColours[i % 8];
    if (!log) trim_tails(s);
    panel.series.push_back(std::move(s));
  }
  if (panel.series.empty()) panel.note = "no pdf at these z in this file";
  if (log) panel.y.floor = 1e-4;  // below: a few balls in a bin, noise
  return panel;
}

render::Panel spin_pdf_panel(const RunData& r, const std::vector<double>& fractions,
                             const std::vector<std::string>& names) {
  const sim::PdfTable& p = r.stats.pdf_wx;
  render::Panel panel;
  panel.title = r.title;
  panel.x.label = "ω_x D / V_e";
  panel.y.label = "(V_e / D) p(ω_x | z)";
  panel.y.log = true;
  panel.y.floor = 1e-4;
  const double ve = speed_unit(r), bin = r.stats.z.size() > 1 ? r.stats.z[1] - r.stats.z[0] : 1.0;
  int centre = -1;
  for (size_t i = 0; i < fractions.size(); ++i) {
    const int k = position_near(p, fractions[i] * r.height, bin);
    if (k < 0) continue;
    render::Series s = pdf_series(p, k, ve, names[i], "V_e / D");
    s.color = kColours[i % 8];
    trim_tails(s, 0.0);  // the range spans the fastest balls' spin: drawn where there is any
    panel.series.push_back(std::move(s));
    if (fractions[i] == 0.5) centre = k;
  }
  if (panel.series.empty()) panel.note = "no omega_x pdf at these z in this file";
  // Symmetric about no spin, over the spins drawn.
  double reach = 0;
  for (const auto& s : panel.series)
    for (double x : s.x) reach = std::max(reach, std::abs(x));
  if (reach > 0) panel.x.lo = -reach, panel.x.hi = reach;
  if (centre < 0 || p.rows < 1) return panel;
  // The Gaussian of the centre's variance (its second moment less the bins' dw^2 / 12): how far
  // the spins are from a Maxwellian.
  const int row = p.rows - 1;
  double m0 = 0, m2 = 0;
  for (int b = 0; b < p.bins; ++b) m0 += p.counts(row, centre, b), m2 += p.counts(row, centre, b) * p.v[b] * p.v[b];
  const double dw = p.v[1] - p.v[0], var = m0 > 0 ? m2 / m0 - dw * dw / 12 : 0.0;
  if (!(var > 0)) return panel;
  render::Series g;
  g.label = "Gaussian, the variance at z = L/2";
  g.color = kColours[3];
  g.dash = kDashes[1];
  g.width = 1.0;
  for (int b = 0; b < p.bins; ++b) {
    const double w = p.v[b], y = std::exp(-w * w / (2 * var)) / std::sqrt(2 * M_PI * var);
    g.x.push_back(w / ve);
    g.y.push_back(y * ve);
  }
  trim_tails(g, 1e-5);
  panel.series.push_back(std::move(g));
  return panel;
}

render::Panel window_panel(const RunData& r, const std::vector<Quantity>& quantities, const std::string& ylabel,
                           double scale) {
  render::Panel panel = z_panel(r, ylabel);
  int windows = 0;
  for (const Quantity& q : quantities) {
    const sim::Table& t = r.stats.pairs.at(q.name);
    windows = std::min(4, t.rows - 1);
    for (int w = 0; w < windows; ++w) {
      render::Series s = z_series(r, t, w, scale);
      s.color = window_colour(kColours[q.colour], w);
      s.dash = window_dash(w);
      s.width = 1.3;
      s.label = q.label + " window " + std::to_string(w + 1);
      panel.series.push_back(std::move(s));
    }
    panel.legend_entries.push_back({q.label, kColours[q.colour], 1.6, {}});
  }
  // The windows' styles once, in black's shades: which window is which.
  for (int w = 0; w < windows; ++w) panel.legend_entries.push_back(window_entry(w));
  return panel;
}

render::Panel profile_panel(const RunData& r, const std::vector<Quantity>& quantities, const std::string& ylabel,
                            double scale) {
  render::Panel panel = z_panel(r, ylabel);
  for (const Quantity& q : quantities) {
    const sim::Table& t = r.stats.pairs.at(q.name);
    render::Series s = z_series(r, t, t.rows - 1, scale);
    s.color = kColours[q.colour];
    s.label = q.label;
    panel.series.push_back(std::move(s));
  }
  return panel;
}

std::vector<double> barometric_counts(const RunData& r) {
  const sim::DriveParams& d = r.drive;
  if (d.law != sim::Law::Thermal || d.t_lower != d.t_upper || r.gravity == 0.0 || r.jitter) return {};
  const int bins = static_cast<int>(r.stats.z.size());
  const double span = r.height - 1.0, width = span / bins, k = std::abs(r.gravity) / d.t_lower;
  // The share of the gas in [a, b] from the floor gravity pulls to: (e^{-k a} - e^{-k b}) / (1 - e^{-k L}).
  std::vector<double> out;
  for (int i = 0; i < bins; ++i) {
    const double a = r.gravity < 0 ? i * width : span - (i + 1) * width, b = a + width;
    out.push_back(r.n * (std::exp(-k * a) - std::exp(-k * b)) / -std::expm1(-k * span));
  }
  return out;
}

render::Panel density_panel(const RunData& r) {
  render::Panel panel = z_panel(r, "N (balls per bin)");
  panel.y.log = true;
  panel.x.lo = 0.0, panel.x.hi = r.height;  // the whole cell, where no ball reaches too
  const sim::Table& t = r.stats.profiles.at("n");
  render::Series s;
  s.band = true;
  for (int c = 0; c < t.cols; ++c) {
    s.x.push_back(r.stats.z[c]);
    s.y.push_back(t.at(t.rows - 1, c));
    s.err.push_back(t.error.empty() ? NAN : t.err(t.rows - 1, c));
  }
  s.color = kColours[3];
  s.label = "N";
  panel.series.push_back(std::move(s));
  const std::vector<double> law = barometric_counts(r);
  if (!law.empty()) {
    render::Series b;
    b.x = r.stats.z, b.y = law;
    b.color = kColours[0];
    b.dash = {5, 3};
    b.label = "barometric, exp(−|g| z / T_0), T_0 = " + fmt("%g", r.drive.t_lower);
    panel.series.push_back(std::move(b));
  }
  return panel;
}

render::Panel drive_panel(const RunData& r) {
  render::Panel panel;
  panel.title = "drive laws (b = " + fmt("%g", r.drive.amplitude) + " D, T = " + fmt("%g", r.drive.period) + ")";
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

}  // namespace app
