#include "render/plot_layout.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "render/cairo_handle.h"
#include "render/markup.h"

namespace render {
namespace {

Ticks axis_ticks(const Axis& a, std::pair<double, double> range, int target = 6) {
  if (a.floor) range.first = std::max(range.first, *a.floor), range.second = std::max(range.second, *a.floor);
  double lo = a.lo.value_or(range.first), hi = a.hi.value_or(range.second);
  // No data: a default range, kept around a bound that was given.
  if (!std::isfinite(lo) && !std::isfinite(hi)) lo = a.log ? 0.1 : 0.0, hi = 1.0;
  else if (!std::isfinite(hi)) hi = a.log ? lo * 1e4 : lo + 1.0;
  else if (!std::isfinite(lo)) lo = a.log ? hi * 1e-4 : hi - 1.0;
  // A fixed end beyond all the data: a decade (or a unit) on the open side.
  if (!(lo < hi) && a.lo && !a.hi) hi = a.log ? lo * 10 : lo + 1.0;
  if (!(lo < hi) && a.hi && !a.lo) lo = a.log ? hi / 10 : hi - 1.0;
  Ticks t = a.log ? log_ticks(lo, hi) : linear_ticks(lo, hi, target);
  if (a.lo) t.lo = *a.lo;
  if (a.hi) t.hi = *a.hi;
  return t;
}

// The legend's lines: the panel's own, or one per labelled series.
std::vector<LegendEntry> legend_entries(const Panel& p) {
  if (!p.legend) return {};
  if (!p.legend_entries.empty()) return p.legend_entries;
  std::vector<LegendEntry> out;
  for (const Series& s : p.series)
    if (!s.label.empty()) out.push_back({s.label, s.color, s.width, s.dash});
  return out;
}

// As many linear ticks as fit along `length`: labels (widths `extent` of each, or a line of
// text vertically) at least a font size apart.
Ticks fitted_ticks(cairo_t* cr, const Axis& a, std::pair<double, double> range, double length, double F,
                   bool horizontal) {
  Ticks t = axis_ticks(a, range);
  for (int target = 5; target >= 2 && !a.log; --target) {
    double extent = 1.2 * F;
    if (horizontal)
      for (const auto& l : t.labels) extent = std::max(extent, markup_width(cr, l, F));
    const double spacing = t.major.size() > 1 ? length * (t.major[1] - t.major[0]) / (t.hi - t.lo) : length;
    if (spacing >= extent + F) break;
    t = axis_ticks(a, range, target);
  }
  return t;
}

// The widest tick label of an axis.
double widest_label(cairo_t* cr, const Ticks& t, double font) {
  double w = 0;
  for (const auto& l : t.labels) w = std::max(w, markup_width(cr, l, font));
  return w;
}

// The plot rectangle inside the panel's cell: room for the y tick labels and the rotated y
// label on the left, the x tick labels and label below, the title above, a legend outside.
void place_area(cairo_t* cr, const Figure& f, const Panel& p, const Rect& cell, double legend_w, PlotArea& a) {
  const double F = f.font;
  const double right_tick = a.xt.labels.empty() ? 0 : markup_width(cr, a.xt.labels.back(), F) / 2;
  a.x0 = cell.x0 + 0.35 * F + 1.1 * F + 0.5 * F + widest_label(cr, a.yt, F) + 0.45 * F;
  a.x1 = cell.x1 - std::max(0.8 * F, right_tick + 0.2 * F) - legend_w;
  a.y0 = cell.y0 + (title_shown(f, p) || !p.tag.empty() ? 1.7 * F : 0.7 * F);
  a.y1 = cell.y1 - (1.35 * F + 1.55 * F + 0.3 * F);
}

// Legend box size for its entries: swatch, gap, text; one line per entry.
std::pair<double, double> legend_size(cairo_t* cr, const std::vector<LegendEntry>& entries, double F) {
  const double font = 0.9 * F;
  double w = 0;
  for (const auto& e : entries) w = std::max(w, markup_width(cr, e.label, font));
  return {w + 2.2 * F + 1.3 * F, 1.3 * font * entries.size() + 0.55 * F};
}

// The left edges of `cols` columns of the entries (row by row), each as wide as its widest
// entry, and their total width last.
std::vector<double> column_edges(cairo_t* cr, const std::vector<LegendEntry>& entries, int cols, double F) {
  std::vector<double> widths(cols, 0.0);
  for (size_t k = 0; k < entries.size(); ++k)
    widths[k % cols] = std::max(widths[k % cols], markup_width(cr, entries[k].label, 0.9 * F) + 2.2 * F + 1.3 * F);
  std::vector<double> edges{0.0};
  for (double w : widths) edges.push_back(edges.back() + w);
  return edges;
}

// The legend under the x label, in as many columns (each as wide as its entries) as the cell's
// width holds, clear of the page's edge; the plot area gives up its rows. Where that leaves the
// area under 40% of the cell, the top right corner.
void place_below(cairo_t* cr, const Figure& f, const Rect& cell, double w, PanelLayout& out) {
  PlotArea& a = out.area;
  const double F = f.font, n = static_cast<double>(out.entries.size()), room = cell.x1 - cell.x0 - 0.8 * F;
  int cols = static_cast<int>(n);
  std::vector<double> edges = column_edges(cr, out.entries, cols, F);
  while (cols > 1 && edges.back() > room) edges = column_edges(cr, out.entries, --cols, F);
  const double rows = std::ceil(n / cols), h = 1.3 * 0.9 * F * rows + 0.55 * F, margin = 0.3 * F;
  if (a.y1 - a.y0 - h - 2 * margin < 0.4 * (cell.y1 - cell.y0)) {
    out.legend = Rect{a.x1 - 0.45 * F - w, a.y0 + 0.45 * F, a.x1 - 0.45 * F, a.y0 + 0.45 * F + h};
    return;
  }
  a.y1 -= h + 2 * margin;
  const double x0 = (cell.x0 + cell.x1 - edges.back()) / 2;
  out.legend = Rect{x0, cell.y1 - margin - h, x0 + edges.back(), cell.y1 - margin};
  out.legend_columns = cols;
  out.column_x.assign(edges.begin(), edges.end() - 1);
}

PanelLayout layout_panel(cairo_t* cr, const Figure& f, int i, double legend_band) {
  const Panel& p = f.panels[i];
  const double cw = f.width / f.cols, ch = (f.height - legend_band) / f.rows;
  const Rect cell{(i % f.cols) * cw, (i / f.cols) * ch, (i % f.cols + 1) * cw, (i / f.cols + 1) * ch};
  PanelLayout out;
  PlotArea& a = out.area;
  a.xlog = p.x.log, a.ylog = p.y.log;
  // The y ticks for the cell's height, the area for their labels, the x ticks for its width.
  a.yt = fitted_ticks(cr, p.y, data_range(p, true), ch - 4.6 * f.font, f.font, false);
  a.xt = axis_ticks(p.x, data_range(p, false));
  place_area(cr, f, p, cell, 0, a);
  a.xt = fitted_ticks(cr, p.x, data_range(p, false), a.x1 - a.x0, f.font, true);
  out.entries = legend_entries(p);
  if (out.entries.empty()) return out;
  const auto [w, h] = legend_size(cr, out.entries, f.font);
  const double inset = 0.45 * f.font, pad = 0.25 * f.font;
  if (p.legend_place == LegendPlace::TopRight) {
    out.legend = Rect{a.x1 - inset - w, a.y0 + inset, a.x1 - inset, a.y0 + inset + h};
    return out;
  }
  if (p.legend_place == LegendPlace::Slot) {
    const auto slots = legend_candidates(a, w, h, inset);
    if (!slots.empty()) out.legend = slots[std::clamp<size_t>(p.legend_slot, 0, slots.size() - 1)];
    else out.legend = Rect{a.x1 - inset - w, a.y0 + inset, a.x1 - inset, a.y0 + inset + h};
    return out;
  }
  if (p.legend_place == LegendPlace::Auto)
    for (const Rect& r : legend_candidates(a, w, h, inset))
      if (curves_crossing(a, p, r, pad) == 0) {
        out.legend = r;
        return out;
      }
  // Outside, to the right: the plot area gives up the legend's width, unless that leaves it
  // under 65% of the cell (then it goes under the panel, or at worst the top right corner).
  const PlotArea inside = a;
  place_area(cr, f, p, cell, w + 0.6 * f.font, a);
  if (a.x1 - a.x0 < 0.65 * (cell.x1 - cell.x0)) {
    a = inside;
    place_below(cr, f, cell, w, out);
    return out;
  }
  a.xt = fitted_ticks(cr, p.x, data_range(p, false), a.x1 - a.x0, f.font, true);
  out.legend = Rect{a.x1 + 0.6 * f.font, a.y0, a.x1 + 0.6 * f.font + w, a.y0 + h};
  return out;
}

}  // namespace

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

std::pair<double, double> data_range(const Panel& p, bool y_axis) {
  const bool log = y_axis ? p.y.log : p.x.log;
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : p.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log)) continue;
      const double v = y_axis ? s.y[k] : s.x[k];
      double a = v, b = v;
      // A linear axis holds the error bars; a log one the values (an error bar reaching into
      // the next decade would leave it empty), the bars clipped at the frame.
      if (y_axis && !log && k < s.err.size() && std::isfinite(s.err[k])) a = v - s.err[k], b = v + s.err[k];
      lo = std::min(lo, a), hi = std::max(hi, b);
    }
  return {lo, hi};
}

int quietest_legend_slot(const Figure& f, const std::vector<Panel>& frames) {
  // One figure of all the frames' curves on the first frame's axes: the slot they cross least.
  Figure all = f;
  all.panels = {frames.at(0)};
  for (size_t k = 1; k < frames.size(); ++k)
    for (const Series& s : frames[k].series) all.panels[0].series.push_back(s);
  all.panels[0].legend_place = LegendPlace::Slot;
  const PanelLayout l = layout_figure(all)[0];
  if (!l.legend) return 0;
  const Rect& r = *l.legend;
  const auto slots = legend_candidates(l.area, r.x1 - r.x0, r.y1 - r.y0, 0.45 * f.font);
  int best = 0, fewest = -1;
  for (size_t k = 0; k < slots.size(); ++k) {
    const int n = curves_crossing(l.area, all.panels[0], slots[k], 0.25 * f.font);
    if (fewest < 0 || n < fewest) best = static_cast<int>(k), fewest = n;
  }
  return best;
}

void share_axes(std::vector<Panel>& panels) {
  for (const bool y : {false, true}) {
    std::pair<double, double> all{INFINITY, -INFINITY};
    for (const Panel& p : panels) {
      const auto r = data_range(p, y);
      all = {std::min(all.first, r.first), std::max(all.second, r.second)};
    }
    for (Panel& p : panels) {
      Axis& a = y ? p.y : p.x;
      // The union's ticks, snapped outward, kept where a panel fixed a bound.
      const Ticks t = axis_ticks(a, all);
      a.lo = a.lo.value_or(t.lo), a.hi = a.hi.value_or(t.hi);
    }
  }
}

bool segment_crosses(const Rect& r, double ax, double ay, double bx, double by) {
  // Clip the parameter range [t0, t1] of a + t (b - a) against each of the four edges.
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - r.x0, r.x1 - ax, ay - r.y0, r.y1 - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

std::vector<std::vector<std::pair<double, double>>> series_polylines(const PlotArea& a, const Panel& p,
                                                                     const Series& s) {
  std::vector<std::vector<std::pair<double, double>>> out(1);
  for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
    if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log)) {
      if (!out.back().empty()) out.emplace_back();  // the line breaks here
      continue;
    }
    out.back().emplace_back(a.map_x(s.x[k]), a.map_y(s.y[k]));
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

int curves_crossing(const PlotArea& a, const Panel& p, const Rect& r, double pad) {
  const Rect g{r.x0 - pad, r.y0 - pad, r.x1 + pad, r.y1 + pad};
  int n = 0;
  for (const Series& s : p.series)
    for (const auto& line : series_polylines(a, p, s)) {
      if (line.size() == 1) n += segment_crosses(g, line[0].first, line[0].second, line[0].first, line[0].second);
      for (size_t k = 1; k < line.size(); ++k)
        n += segment_crosses(g, line[k - 1].first, line[k - 1].second, line[k].first, line[k].second);
    }
  return n;
}

std::vector<Rect> legend_candidates(const PlotArea& a, double w, double h, double inset) {
  const double l = a.x0 + inset, r = a.x1 - inset - w, t = a.y0 + inset, b = a.y1 - inset - h;
  const double cx = (a.x0 + a.x1 - w) / 2, cy = (a.y0 + a.y1 - h) / 2;
  if (r < l || b < t) return {};  // it does not fit inside
  const std::pair<double, double> corners[] = {{r, t}, {l, t}, {r, b}, {l, b}, {cx, t}, {cx, b}, {r, cy}, {l, cy}};
  std::vector<Rect> out;
  for (const auto& [x, y] : corners) out.push_back({x, y, x + w, y + h});
  return out;
}

double PlotArea::map_x(double x) const {
  const double f = xlog ? (std::log10(x) - std::log10(xt.lo)) / (std::log10(xt.hi) - std::log10(xt.lo))
                        : (x - xt.lo) / (xt.hi - xt.lo);
  return x0 + f * (x1 - x0);
}

double PlotArea::map_y(double y) const {
  const double f = ylog ? (std::log10(y) - std::log10(yt.lo)) / (std::log10(yt.hi) - std::log10(yt.lo))
                        : (y - yt.lo) / (yt.hi - yt.lo);
  return y1 - f * (y1 - y0);
}

// Text is measured on a scratch surface in the figure's font.
struct Measure {
  CairoSurface surface = CairoSurface::image(CAIRO_FORMAT_A8, 1, 1);
  CairoContext cr{surface};
  Measure() { cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL); }
};

FigureLegend layout_legend(const Figure& f) {
  FigureLegend out;
  if (f.legend.empty()) return out;
  Measure m;
  const double F = f.font, font = 0.9 * F, line = 1.3 * font, swatch = 2.2 * F;
  // Entries left to right, a new row when the next would pass the right margin.
  double x = 0.8 * F, row = 0;
  for (const LegendEntry& e : f.legend) {
    const double w = swatch + 0.3 * F + markup_width(m.cr.get(), e.label, font);
    if (x > 0.8 * F && x + w > f.width - 0.8 * F) x = 0.8 * F, ++row;
    out.at.emplace_back(x, row * line);
    x += w + 1.2 * F;
  }
  out.height = (row + 1) * line + 0.6 * F;
  // Baselines from the band's top, which is the figure's bottom minus its height.
  for (auto& [ex, ey] : out.at) ey += f.height - out.height + 0.3 * F + 0.8 * line;
  return out;
}

std::vector<PanelLayout> layout_figure(const Figure& f) {
  Measure m;
  const double band = layout_legend(f).height;
  std::vector<PanelLayout> out;
  for (int i = 0; i < static_cast<int>(f.panels.size()); ++i) out.push_back(layout_panel(m.cr.get(), f, i, band));
  return out;
}

PlotArea plot_area(const Figure& f, int panel) { return layout_figure(f).at(panel).area; }

}  // namespace render
