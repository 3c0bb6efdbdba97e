#include "render/overlay.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render {
namespace {

// cairo wants native-endian ARGB (BGRA bytes here); images are RGBA. Swap red and blue in the
// rows [y0, y1) that the overlays touch.
void swap_red_blue(Image& img, int y0, int y1) {
  const size_t end = static_cast<size_t>(y1) * img.width * 4;
  for (size_t k = static_cast<size_t>(y0) * img.width * 4; k < end; k += 4) std::swap(img.rgba[k], img.rgba[k + 2]);
}

// Overlays are drawn in bands of rows: the labels' at the top, legend and text at the bottom.
void draw_band(Image& img, const Picture& p, int y0, int y1, void (*draw)(cairo_t*, const Picture&)) {
  if (y1 <= y0) return;
  swap_red_blue(img, y0, y1);
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      img.rgba.data() + static_cast<size_t>(y0) * img.width * 4, CAIRO_FORMAT_RGB24, img.width, y1 - y0,
      img.width * 4);
  cairo_t* cr = cairo_create(surface);
  cairo_translate(cr, 0, -y0);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  draw(cr, p);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
  swap_red_blue(img, y0, y1);
  const size_t end = static_cast<size_t>(y1) * img.width * 4;
  for (size_t k = static_cast<size_t>(y0) * img.width * 4 + 3; k < end; k += 4) img.rgba[k] = 255;
}


void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void centred_text(cairo_t* cr, const std::string& s, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
  cairo_show_text(cr, s.c_str());
}

// A vertical arrow of the given length centred at (x, y), pointing up when dir > 0.
void arrow(cairo_t* cr, double x, double y, double length, int dir) {
  const double tip = y - dir * length / 2, tail = y + dir * length / 2, head = length * 0.35;
  cairo_set_line_width(cr, std::max(1.5, length * 0.09));
  cairo_move_to(cr, x, tail);
  cairo_line_to(cr, x, tip + dir * head * 0.6);
  cairo_stroke(cr);
  cairo_move_to(cr, x, tip);
  cairo_line_to(cr, x - head * 0.55, tip + dir * head);
  cairo_line_to(cr, x + head * 0.55, tip + dir * head);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void labels(cairo_t* cr, const Picture& p) {
  const double band = p.height * 0.08;
  for (int i = 0; i < static_cast<int>(p.cells.size()); ++i) {
    const CellView& c = p.cells[i];
    const Renderer::Viewport vp = Renderer::cell_viewport(p, i);
    const double cx = vp.x + vp.w / 2.0, cy = band * 0.62;
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
    set_font(cr, band * 0.42, true);
    centred_text(cr, c.label, cx, cy + band * 0.14);
    cairo_text_extents_t e;
    cairo_text_extents(cr, c.label.c_str(), &e);
    const int dir = c.wall_speed > 0 ? 1 : (c.wall_speed < 0 ? -1 : 0);
    if (dir != 0) {
      cairo_set_source_rgb(cr, 0.75, 0.2, 0.1);
      arrow(cr, cx + e.width / 2 + band * 0.45, cy, band * 0.62, dir);
    }
  }
}

void legend(cairo_t* cr, const Picture& p) {
  const Style& s = p.style;
  const double band = p.height * 0.10;
  const double w = std::min(p.width * 0.4, band * 7.0), h = band * 0.22;
  const double x0 = p.text.empty() ? (p.width - w) / 2 : p.width - w - band * 0.5;
  const double y0 = p.height - band * 0.72;
  cairo_pattern_t* grad = cairo_pattern_create_linear(x0, 0, x0 + w, 0);
  for (int k = 0; k <= 16; ++k) {
    const double t = k / 16.0;
    const Rgb c = s.color_by == "vz" ? diverging(2 * t - 1) : sequential(t);
    cairo_pattern_add_color_stop_rgb(grad, t, c[0], c[1], c[2]);
  }
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_set_source(cr, grad);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(grad);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  set_font(cr, band * 0.2, false);
  char buf[32];
  const double lo = s.color_by == "vz" ? -s.color_range : 0.0;
  for (int k = 0; k <= 4; ++k) {
    const double x = x0 + w * k / 4;
    std::snprintf(buf, sizeof buf, "%g", lo + (s.color_range - lo) * k / 4);
    cairo_move_to(cr, x, y0 + h);
    cairo_line_to(cr, x, y0 + h + band * 0.06);
    cairo_stroke(cr);
    centred_text(cr, buf, x, y0 + h + band * 0.28);
  }
  set_font(cr, band * 0.22, false);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.legend_title.c_str(), &e);
  cairo_move_to(cr, x0 - e.width - band * 0.25, y0 + h);
  cairo_show_text(cr, s.legend_title.c_str());
}

// Lines of text in the bottom-left corner, clear of the cells (their band is kept free when a
// legend or text is drawn).
void text_lines(cairo_t* cr, const Picture& p) {
  const double size = std::max(9.0, p.height * 0.022);
  set_font(cr, size, false);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  double y = p.height - size * (0.5 + 1.3 * (p.text.size() - 1));
  for (const auto& line : p.text) {
    cairo_move_to(cr, size * 0.6, y);
    cairo_show_text(cr, line.c_str());
    y += size * 1.3;
  }
}

void bottom_band(cairo_t* cr, const Picture& p) {
  if (p.style.legend && p.style.color_by != "uniform") legend(cr, p);
  if (!p.text.empty()) text_lines(cr, p);
}

}  // namespace

void draw_overlays(Image& img, const Picture& p) {
  if (p.cells.empty()) return;
  const Renderer::Viewport vp = Renderer::cell_viewport(p, 0);
  if (p.style.labels) draw_band(img, p, 0, vp.y, labels);
  draw_band(img, p, vp.y + vp.h, p.height, bottom_band);
}

}  // namespace render
