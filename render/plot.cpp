#include "render/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "render/cairo_handle.h"
#include "render/render_error.h"
#include "vibrobox/version.h"

namespace render {
namespace {

double scale_of(const Figure& f) {
  return std::min(f.width / double(f.cols) / 900.0, f.height / double(f.rows) / 600.0);
}

// Text with _x, _{...}, ^x, ^{...} for sub- and superscripts. align: 0 left, 0.5 centre, 1 right.
double markup_width(cairo_t* cr, const std::string& s, double size);
void draw_markup(cairo_t* cr, const std::string& s, double x, double y, double size, double align,
                 bool measure_only = false, double* width = nullptr) {
  double pen = 0;
  size_t i = 0;
  auto run = [&](const std::string& piece, double sz, double rise) {
    cairo_set_font_size(cr, sz);
    cairo_text_extents_t e;
    cairo_text_extents(cr, piece.c_str(), &e);
    if (!measure_only) {
      cairo_move_to(cr, x + pen, y - rise);
      cairo_show_text(cr, piece.c_str());
    }
    pen += e.x_advance;
  };
  if (!measure_only && align != 0.0) x -= align * markup_width(cr, s, size);
  std::string plain;
  while (i < s.size()) {
    const char c = s[i];
    if ((c == '_' || c == '^') && i + 1 < s.size()) {
      if (!plain.empty()) run(plain, size, 0), plain.clear();
      std::string piece;
      if (s[i + 1] == '{') {
        const size_t end = s.find('}', i + 2);
        piece = s.substr(i + 2, end == std::string::npos ? std::string::npos : end - i - 2);
        i = end == std::string::npos ? s.size() : end + 1;
      } else {
        // One character (UTF-8 aware).
        size_t len = 1;
        while (i + 1 + len < s.size() && (static_cast<unsigned char>(s[i + 1 + len]) & 0xC0) == 0x80) ++len;
        piece = s.substr(i + 1, len);
        i += 1 + len;
      }
      run(piece, size * 0.7, c == '^' ? size * 0.42 : -size * 0.22);
      continue;
    }
    plain += c;
    ++i;
  }
  if (!plain.empty()) run(plain, size, 0);
  cairo_set_font_size(cr, size);
  if (width) *width = pen;
}

double markup_width(cairo_t* cr, const std::string& s, double size) {
  double w = 0;
  draw_markup(cr, s, 0, 0, size, 0, true, &w);
  return w;
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// Data range of a panel along one axis (including error bars on y).
std::pair<double, double> data_range(const Panel& p, bool y_axis) {
  const bool log = y_axis ? p.y.log : p.x.log;
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : p.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log)) continue;
      const double v = y_axis ? s.y[k] : s.x[k];
      double a = v, b = v;
      if (y_axis && k < s.err.size() && std::isfinite(s.err[k])) {
        a = v - s.err[k], b = v + s.err[k];
        if (log && a <= 0) a = v;
      }
      lo = std::min(lo, a), hi = std::max(hi, b);
    }
  return {lo, hi};
}

Ticks axis_ticks(const Axis& a, std::pair<double, double> range) {
  double lo = a.lo.value_or(range.first), hi = a.hi.value_or(range.second);
  // No data: a default range, kept around a bound that was given.
  if (!std::isfinite(lo) && !std::isfinite(hi)) lo = a.log ? 0.1 : 0.0, hi = 1.0;
  else if (!std::isfinite(hi)) hi = a.log ? lo * 1e4 : lo + 1.0;
  else if (!std::isfinite(lo)) lo = a.log ? hi * 1e-4 : hi - 1.0;
  Ticks t = a.log ? log_ticks(lo, hi) : linear_ticks(lo, hi);
  if (a.lo) t.lo = *a.lo;
  if (a.hi) t.hi = *a.hi;
  return t;
}

void set_dash(cairo_t* cr, const Series& s) {
  if (s.dash.empty()) {
    cairo_set_dash(cr, nullptr, 0, 0);
    return;
  }
  std::vector<double> d;
  for (double v : s.dash) d.push_back(v * s.width);
  cairo_set_dash(cr, d.data(), static_cast<int>(d.size()), 0);
}

void draw_axes(cairo_t* cr, const PlotArea& a, const Panel& p, double sc) {
  const double font = 13 * sc, tick = 6 * sc, minor = 3.5 * sc;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0 * sc);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
  cairo_stroke(cr);
  auto in = [](double v, double lo, double hi) { return v >= std::min(lo, hi) - 1e-9 && v <= std::max(lo, hi) + 1e-9; };
  for (size_t k = 0; k < a.xt.major.size(); ++k) {
    const double v = a.xt.major[k];
    if (!in(v, a.xt.lo, a.xt.hi)) continue;
    const double x = a.map_x(v);
    cairo_move_to(cr, x, a.y1), cairo_line_to(cr, x, a.y1 - tick);
    cairo_move_to(cr, x, a.y0), cairo_line_to(cr, x, a.y0 + tick);
    draw_markup(cr, a.xt.labels[k], x, a.y1 + font * 1.3, font, 0.5);
  }
  for (double v : a.xt.minor)
    if (in(v, a.xt.lo, a.xt.hi)) {
      const double x = a.map_x(v);
      cairo_move_to(cr, x, a.y1), cairo_line_to(cr, x, a.y1 - minor);
    }
  for (size_t k = 0; k < a.yt.major.size(); ++k) {
    const double v = a.yt.major[k];
    if (!in(v, a.yt.lo, a.yt.hi)) continue;
    const double y = a.map_y(v);
    cairo_move_to(cr, a.x0, y), cairo_line_to(cr, a.x0 + tick, y);
    cairo_move_to(cr, a.x1, y), cairo_line_to(cr, a.x1 - tick, y);
    draw_markup(cr, a.yt.labels[k], a.x0 - font * 0.5, y + font * 0.35, font, 1.0);
  }
  for (double v : a.yt.minor)
    if (in(v, a.yt.lo, a.yt.hi)) {
      const double y = a.map_y(v);
      cairo_move_to(cr, a.x0, y), cairo_line_to(cr, a.x0 + minor, y);
    }
  cairo_stroke(cr);
  // Axis labels and title.
  draw_markup(cr, p.x.label, (a.x0 + a.x1) / 2, a.y1 + font * 2.9, font * 1.1, 0.5);
  cairo_save(cr);
  cairo_translate(cr, a.x0 - font * 4.2, (a.y0 + a.y1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  draw_markup(cr, p.y.label, 0, 0, font * 1.1, 0.5);
  cairo_restore(cr);
  if (!p.title.empty()) draw_markup(cr, p.title, (a.x0 + a.x1) / 2, a.y0 - font * 0.7, font * 1.1, 0.5);
}

void draw_series(cairo_t* cr, const PlotArea& a, const Panel& p, const Series& s, double sc) {
  cairo_set_source_rgb(cr, s.color[0], s.color[1], s.color[2]);
  // Error bands or bars first, under the line.
  if (!s.err.empty()) {
    if (s.band) {
      cairo_set_source_rgba(cr, s.color[0], s.color[1], s.color[2], 0.22);
      std::vector<std::pair<double, double>> lower, upper;
      for (size_t k = 0; k < s.x.size(); ++k) {
        if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log) || !std::isfinite(s.err[k])) continue;
        const double lo = p.y.log ? std::max(s.y[k] - s.err[k], s.y[k] * 1e-3) : s.y[k] - s.err[k];
        lower.emplace_back(a.map_x(s.x[k]), a.map_y(lo));
        upper.emplace_back(a.map_x(s.x[k]), a.map_y(s.y[k] + s.err[k]));
      }
      if (!lower.empty()) {
        cairo_move_to(cr, upper[0].first, upper[0].second);
        for (auto& q : upper) cairo_line_to(cr, q.first, q.second);
        for (auto it = lower.rbegin(); it != lower.rend(); ++it) cairo_line_to(cr, it->first, it->second);
        cairo_close_path(cr);
        cairo_fill(cr);
      }
    } else {
      cairo_set_line_width(cr, 1.0 * sc);
      cairo_set_dash(cr, nullptr, 0, 0);
      for (size_t k = 0; k < s.x.size(); ++k) {
        if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log) || !std::isfinite(s.err[k])) continue;
        const double x = a.map_x(s.x[k]);
        const double lo = p.y.log ? std::max(s.y[k] - s.err[k], s.y[k] * 1e-3) : s.y[k] - s.err[k];
        cairo_move_to(cr, x, a.map_y(lo));
        cairo_line_to(cr, x, a.map_y(s.y[k] + s.err[k]));
      }
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, s.color[0], s.color[1], s.color[2]);
  }
  // The line, broken where a point cannot be drawn (NaN, or <= 0 on a log axis).
  cairo_set_line_width(cr, s.width * sc);
  set_dash(cr, s);
  bool pen_down = false;
  for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
    if (!usable(s.x[k], p.x.log) || !usable(s.y[k], p.y.log)) {
      pen_down = false;
      continue;
    }
    const double x = a.map_x(s.x[k]), y = a.map_y(s.y[k]);
    if (pen_down) cairo_line_to(cr, x, y); else cairo_move_to(cr, x, y);
    pen_down = true;
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_legend(cairo_t* cr, const PlotArea& a, const Panel& p, double sc) {
  std::vector<const Series*> labelled;
  for (const Series& s : p.series) if (!s.label.empty()) labelled.push_back(&s);
  if (labelled.empty() || !p.legend) return;
  const double font = 11.5 * sc, line = font * 1.35, swatch = 22 * sc;
  double w = 0;
  for (const Series* s : labelled) w = std::max(w, markup_width(cr, s->label, font));
  const double bw = w + swatch + font * 1.6, bh = line * labelled.size() + font * 0.6;
  const double bx = p.legend_outside ? a.x1 + font * 0.8 : a.x1 - bw - font * 0.6, by = a.y0 + font * 0.6;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.8 * sc);
  cairo_stroke(cr);
  for (size_t k = 0; k < labelled.size(); ++k) {
    const Series& s = *labelled[k];
    const double y = by + font * 0.3 + line * (k + 0.5);
    cairo_set_source_rgb(cr, s.color[0], s.color[1], s.color[2]);
    cairo_set_line_width(cr, s.width * sc);
    set_dash(cr, s);
    cairo_move_to(cr, bx + font * 0.5, y);
    cairo_line_to(cr, bx + font * 0.5 + swatch, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_markup(cr, s.label, bx + font + swatch, y + font * 0.35, font, 0.0);
  }
}

}  // namespace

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

bool has_data(const Panel& p) {
  for (const Series& s : p.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (usable(s.x[k], p.x.log) && usable(s.y[k], p.y.log)) return true;
  return false;
}

PlotArea plot_area(const Figure& f, int i) {
  const Panel& p = f.panels[i];
  const double sc = scale_of(f);
  const double cw = double(f.width) / f.cols, ch = double(f.height) / f.rows;
  const double cx = (i % f.cols) * cw, cy = (i / f.cols) * ch;
  PlotArea a;
  a.x0 = cx + 78 * sc, a.x1 = cx + cw - (p.legend_outside ? 0.28 * cw : 18 * sc);
  a.y0 = cy + (p.title.empty() ? 16 : 34) * sc, a.y1 = cy + ch - 58 * sc;
  a.xlog = p.x.log, a.ylog = p.y.log;
  a.xt = axis_ticks(p.x, data_range(p, false));
  a.yt = axis_ticks(p.y, data_range(p, true));
  return a;
}

void draw_figure(cairo_t* cr, const Figure& f) {
  const double sc = scale_of(f);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (int i = 0; i < static_cast<int>(f.panels.size()); ++i) {
    const Panel& p = f.panels[i];
    const PlotArea a = plot_area(f, i);
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    for (const Series& s : p.series) draw_series(cr, a, p, s, sc);
    cairo_restore(cr);
    draw_axes(cr, a, p, sc);
    draw_legend(cr, a, p, sc);
    const std::string note = !p.note.empty() ? p.note : (has_data(p) ? "" : "no data");
    if (!note.empty()) {
      cairo_set_source_rgb(cr, 0.55, 0.1, 0.1);
      draw_markup(cr, note, (a.x0 + a.x1) / 2, (a.y0 + a.y1) / 2, 18 * sc, 0.5);
    }
  }
}

// The figure drawn on an image surface of its size, checked.
CairoSurface draw_image(const Figure& f) {
  CairoSurface surface = CairoSurface::image(CAIRO_FORMAT_RGB24, f.width, f.height);
  CairoContext cr(surface);
  draw_figure(cr.get(), f);
  cr.check("drawing the figure");
  return surface;
}

Image rasterize(const Figure& f) {
  const CairoSurface surface = draw_image(f);
  Image img;
  img.width = f.width, img.height = f.height;
  img.rgba.resize(static_cast<size_t>(f.width) * f.height * 4);
  const unsigned char* data = surface.data();
  const int stride = surface.stride();
  for (int y = 0; y < f.height; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    uint8_t* out = &img.rgba[static_cast<size_t>(y) * f.width * 4];
    for (int x = 0; x < f.width; ++x) {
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
    write_png_cairo(path, surface.data(), f.width, f.height, surface.stride(), {{"Software", vibrobox::kSoftware}}, 1);
    return;
  }
  cairo_surface_t* s = nullptr;
  if (format == "pdf") s = cairo_pdf_surface_create(path.c_str(), f.width, f.height);
  else if (format == "svg") s = cairo_svg_surface_create(path.c_str(), f.width, f.height);
  else throw RenderError("unknown figure format '" + format + "' (png, pdf or svg)");
  CairoSurface surface(s, "cannot write " + path);
  {
    CairoContext cr(surface);
    draw_figure(cr.get(), f);
    cr.check("cannot write " + path);
  }
  surface.finish("cannot write " + path);
}

}  // namespace render
