#include "render/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "render/cairo_handle.h"
#include "render/markup.h"
#include "render/plot_data.h"
#include "render/plot_layout.h"
#include "render/render_error.h"
#include "vibrobox/version.h"

namespace render {
namespace {

void set_dash(cairo_t* cr, const std::vector<double>& dash, double width) {
  std::vector<double> d;
  for (double v : dash) d.push_back(v * width);
  cairo_set_dash(cr, d.empty() ? nullptr : d.data(), static_cast<int>(d.size()), 0);
}

bool in_range(double v, const Ticks& t) {
  return v >= std::min(t.lo, t.hi) - 1e-9 && v <= std::max(t.lo, t.hi) + 1e-9;
}

// The frame, the ticks inside it (major and minor) and the tick labels outside.
void draw_ticks(cairo_t* cr, const PlotArea& a, double F) {
  const double tick = 0.45 * F, minor = 0.27 * F;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.07 * F);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
  cairo_stroke(cr);
  for (size_t k = 0; k < a.xt.major.size(); ++k) {
    if (!in_range(a.xt.major[k], a.xt)) continue;
    const double x = a.map_x(a.xt.major[k]);
    cairo_move_to(cr, x, a.y1), cairo_line_to(cr, x, a.y1 - tick);
    cairo_move_to(cr, x, a.y0), cairo_line_to(cr, x, a.y0 + tick);
    draw_markup(cr, a.xt.labels[k], x, a.y1 + 1.2 * F, F, 0.5);
  }
  for (double v : a.xt.minor)
    if (in_range(v, a.xt)) cairo_move_to(cr, a.map_x(v), a.y1), cairo_line_to(cr, a.map_x(v), a.y1 - minor);
  for (size_t k = 0; k < a.yt.major.size(); ++k) {
    if (!in_range(a.yt.major[k], a.yt)) continue;
    const double y = a.map_y(a.yt.major[k]);
    cairo_move_to(cr, a.x0, y), cairo_line_to(cr, a.x0 + tick, y);
    cairo_move_to(cr, a.x1, y), cairo_line_to(cr, a.x1 - tick, y);
    draw_markup(cr, a.yt.labels[k], a.x0 - 0.45 * F, y + 0.35 * F, F, 1.0);
  }
  for (double v : a.yt.minor)
    if (in_range(v, a.yt)) cairo_move_to(cr, a.x0, a.map_y(v)), cairo_line_to(cr, a.x0 + minor, a.map_y(v));
  cairo_stroke(cr);
}

// The font size at which s fits in `room` (at most F, at least 60% of it).
double fitting_size(cairo_t* cr, const std::string& s, double F, double room) {
  const double w = markup_width(cr, s, F);
  return w <= room ? F : std::max(0.6 * F, F * room / w);
}

// The axis labels (x below, y rotated on the left) and the title above, each shrunk to its room.
void draw_labels(cairo_t* cr, const Figure& f, const PanelLayout& l, const Panel& p, double left) {
  const PlotArea& a = l.area;
  const double F = f.font, cell_w = f.width / f.cols;
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_markup(cr, p.x.label, (a.x0 + a.x1) / 2, a.y1 + 2.7 * F, fitting_size(cr, p.x.label, F, a.x1 - a.x0), 0.5);
  cairo_save(cr);
  cairo_translate(cr, left + 0.35 * F + 0.85 * F, (a.y0 + a.y1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  // Up to a font size past each end of the axis; with a tag above it, no higher than the axis.
  const double y_room = a.y1 - a.y0 + (p.tag.empty() ? 2 * F : 0.0);
  draw_markup(cr, p.y.label, 0, 0, fitting_size(cr, p.y.label, F, y_room), 0.5);
  cairo_restore(cr);
  // The tag at the line's left, then the title: centred on the plot area where it fits there,
  // else on the rest of the panel's cell.
  const double tag_w = p.tag.empty() ? 0.0 : markup_width(cr, p.tag, F) + 0.5 * F;
  if (!p.tag.empty()) draw_markup(cr, p.tag, left + 0.35 * F, a.y0 - 0.55 * F, F, 0.0);
  if (!title_shown(f, p)) return;
  const double size = fitting_size(cr, p.title, F, cell_w - 0.4 * F - tag_w);
  const double half = markup_width(cr, p.title, size) / 2;
  const double x = std::clamp((a.x0 + a.x1) / 2, left + 0.2 * F + tag_w + half, left + cell_w - 0.2 * F - half);
  draw_markup(cr, p.title, x, a.y0 - 0.55 * F, size, 0.5);
}

// The figure's own legend, in rows under the panels.
void draw_figure_legend(cairo_t* cr, const Figure& f) {
  const FigureLegend l = layout_legend(f);
  const double F = f.font, font = 0.9 * F, swatch = 2.2 * F, lw = F / 10;
  for (size_t k = 0; k < f.legend.size(); ++k) {
    const LegendEntry& e = f.legend[k];
    const auto [x, y] = l.at[k];
    cairo_set_source_rgb(cr, e.color[0], e.color[1], e.color[2]);
    cairo_set_line_width(cr, e.width * lw);
    set_dash(cr, e.dash, e.width * lw);
    cairo_move_to(cr, x, y - 0.33 * font), cairo_line_to(cr, x + swatch, y - 0.33 * font);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_markup(cr, e.label, x + swatch + 0.3 * F, y, font, 0.0);
  }
}

// The series' error band (shaded) or bars, under its line.
void draw_errors(cairo_t* cr, const PlotArea& a, const Panel& p, const Series& s, double lw) {
  const auto [lower, upper] = error_band(a, p, s);
  if (lower.empty()) return;
  if (s.band) {
    cairo_set_source_rgba(cr, s.color[0], s.color[1], s.color[2], 0.18);
    cairo_move_to(cr, upper[0].first, upper[0].second);
    for (auto& q : upper) cairo_line_to(cr, q.first, q.second);
    for (auto it = lower.rbegin(); it != lower.rend(); ++it) cairo_line_to(cr, it->first, it->second);
    cairo_close_path(cr);
    cairo_fill(cr);
    return;
  }
  cairo_set_source_rgb(cr, s.color[0], s.color[1], s.color[2]);
  cairo_set_line_width(cr, 0.6 * lw);
  cairo_set_dash(cr, nullptr, 0, 0);
  for (size_t k = 0; k < lower.size(); ++k)
    cairo_move_to(cr, lower[k].first, lower[k].second), cairo_line_to(cr, upper[k].first, upper[k].second);
  cairo_stroke(cr);
}

// The line, broken where a point cannot be drawn (NaN, or <= 0 on a log axis).
void draw_line(cairo_t* cr, const PlotArea& a, const Panel& p, const Series& s, double lw) {
  cairo_set_source_rgb(cr, s.color[0], s.color[1], s.color[2]);
  cairo_set_line_width(cr, s.width * lw);
  set_dash(cr, s.dash, s.width * lw);
  for (const auto& line : series_polylines(a, p, s)) {
    cairo_move_to(cr, line[0].first, line[0].second);
    for (const auto& [x, y] : line) cairo_line_to(cr, x, y);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_legend(cairo_t* cr, const PanelLayout& l, double F) {
  if (!l.legend) return;
  const Rect& r = *l.legend;
  const double font = 0.9 * F, line = 1.3 * font, swatch = 2.2 * F, lw = F / 10;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.06 * F);
  cairo_stroke(cr);
  const int cols = l.legend_columns;
  const double col_w = (r.x1 - r.x0) / cols;
  for (size_t k = 0; k < l.entries.size(); ++k) {
    const LegendEntry& e = l.entries[k];
    const double x = r.x0 + (l.column_x.empty() ? (k % cols) * col_w : l.column_x[k % cols]),
                 y = r.y0 + 0.275 * F + line * (k / cols + 0.5);
    cairo_set_source_rgb(cr, e.color[0], e.color[1], e.color[2]);
    cairo_set_line_width(cr, e.width * lw);
    set_dash(cr, e.dash, e.width * lw);
    cairo_move_to(cr, x + 0.5 * F, y), cairo_line_to(cr, x + 0.5 * F + swatch, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_markup(cr, e.label, x + 0.8 * F + swatch, y + 0.33 * font, font, 0.0);
  }
}

void draw_panel(cairo_t* cr, const Figure& f, int i, const PanelLayout& l) {
  const Panel& p = f.panels[i];
  const PlotArea& a = l.area;
  const double lw = f.font / 10;
  cairo_save(cr);
  cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
  cairo_clip(cr);
  for (const Series& s : p.series) draw_errors(cr, a, p, s, lw);  // every band under every line
  for (const Series& s : p.series) draw_line(cr, a, p, s, lw);
  cairo_restore(cr);
  draw_ticks(cr, a, f.font);
  draw_labels(cr, f, l, p, (i % f.cols) * f.width / f.cols);
  draw_legend(cr, l, f.font);
  const std::string note = !p.note.empty() ? p.note : (has_data(p) ? "" : "no data");
  if (!note.empty()) {
    cairo_set_source_rgb(cr, 0.55, 0.1, 0.1);
    draw_markup(cr, note, (a.x0 + a.x1) / 2, (a.y0 + a.y1) / 2, 1.3 * f.font, 0.5);
  }
}

// The figure drawn on an image surface of its pixel size, checked.
CairoSurface draw_image(const Figure& f) {
  CairoSurface surface = CairoSurface::image(CAIRO_FORMAT_RGB24, f.pixel_width(), f.pixel_height());
  CairoContext cr(surface);
  cairo_scale(cr.get(), f.dpi / 72.0, f.dpi / 72.0);
  draw_figure(cr.get(), f);
  cr.check("drawing the figure");
  return surface;
}

}  // namespace

int Figure::pixel_width() const { return static_cast<int>(std::lround(width * dpi / 72.0)); }
int Figure::pixel_height() const { return static_cast<int>(std::lround(height * dpi / 72.0)); }

ErrorBand error_band(const PlotArea& a, const Panel& p, const Series& s) {
  ErrorBand band;
  for (size_t k = 0; k < s.x.size() && k < s.y.size() && k < s.err.size(); ++k) {
    if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log) || !std::isfinite(s.err[k])) continue;
    // On a log axis the lower edge stops at a thousandth of the value.
    const double lo = p.y.log ? std::max(s.y[k] - s.err[k], s.y[k] * 1e-3) : s.y[k] - s.err[k];
    band.lower.emplace_back(a.map_x(s.x[k]), a.map_y(lo));
    band.upper.emplace_back(a.map_x(s.x[k]), a.map_y(s.y[k] + s.err[k]));
  }
  return band;
}

bool has_data(const Panel& p) {
  for (const Series& s : p.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (usable(s.x[k], p.x.log) && usable(s.y[k], p.y.log)) return true;
  return false;
}

void draw_figure(cairo_t* cr, const Figure& f) {
  const std::vector<PanelLayout> layout = layout_figure(f);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (int i = 0; i < static_cast<int>(f.panels.size()); ++i) draw_panel(cr, f, i, layout[i]);
  draw_figure_legend(cr, f);
}

Image rasterize(const Figure& f) {
  const CairoSurface surface = draw_image(f);
  Image img;
  img.width = f.pixel_width(), img.height = f.pixel_height();
  img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
  const unsigned char* data = surface.data();
  const int stride = surface.stride();
  for (int y = 0; y < img.height; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    uint8_t* out = &img.rgba[static_cast<size_t>(y) * img.width * 4];
    for (int x = 0; x < img.width; ++x) {
      const uint32_t px = row[x];
      out[4 * x] = (px >> 16) & 0xff, out[4 * x + 1] = (px >> 8) & 0xff, out[4 * x + 2] = px & 0xff;
      out[4 * x + 3] = 255;
    }
  }
  return img;
}

void save_figure(const Figure& f, const std::string& path, const std::string& format) {
  if (format == "png") {
    const CairoSurface surface = draw_image(f);
    write_png_cairo(path, surface.data(), f.pixel_width(), f.pixel_height(), surface.stride(),
                    {{"Software", vibrobox::kSoftware}}, 1);
    return;
  }
  if (format == "csv") {
    std::ofstream out(path);
    write_figure_csv(f, out);
    out.close();
    if (!out) throw RenderError("cannot write " + path);
    return;
  }
  cairo_surface_t* s = nullptr;
  if (format == "pdf") s = cairo_pdf_surface_create(path.c_str(), f.width, f.height);
  else if (format == "svg") s = cairo_svg_surface_create(path.c_str(), f.width, f.height);
  else throw RenderError("unknown figure format '" + format + "' (png, pdf, svg or csv)");
  CairoSurface surface(s, "cannot write " + path);
  {
    CairoContext cr(surface);
    draw_figure(cr.get(), f);
    cr.check("cannot write " + path);
  }
  surface.finish("cannot write " + path);
}

}  // namespace render
