#include "render/overlay.h"

#include <cairo.h>

#include "render/cairo_handle.h"
#include "render/markup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace render {
namespace {

// cairo wants native-endian ARGB (BGRA bytes here); images are RGBA. Swap red and blue in the
// rows [y0, y1) that the overlays touch.
void swap_red_blue(Image& img, int y0, int y1) {
  const size_t end = static_cast<size_t>(y1) * img.width * 4;
  for (size_t k = static_cast<size_t>(y0) * img.width * 4; k < end; k += 4) std::swap(img.rgba[k], img.rgba[k + 2]);
}

// Overlays are drawn in bands of rows: the labels' at the top, legend and text at the bottom.
void draw_band(Image& img, const Picture& p, int y0, int y1, const std::function<void(cairo_t*, const Picture&)>& draw) {
  if (y1 <= y0) return;
  swap_red_blue(img, y0, y1);
  {
    CairoSurface surface(cairo_image_surface_create_for_data(img.rgba.data() + static_cast<size_t>(y0) * img.width * 4,
                                                             CAIRO_FORMAT_RGB24, img.width, y1 - y0, img.width * 4),
                         "cairo overlay surface");
    {
      CairoContext cr(surface);
      cairo_translate(cr.get(), 0, -y0);
      cairo_set_antialias(cr.get(), CAIRO_ANTIALIAS_GRAY);
      draw(cr.get(), p);
      cr.check("drawing the overlay");
    }
    surface.data();  // flushed into the image, checked
  }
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

// An arrow of the given length centred at (x, y), pointing along the unit screen vector (dx, dy).
void arrow(cairo_t* cr, double x, double y, double length, double dx, double dy) {
  const double head = length * 0.35, half = length / 2;
  const double tx = x + dx * half, ty = y + dy * half;  // tip
  cairo_set_line_width(cr, std::max(1.5, length * 0.09));
  cairo_move_to(cr, x - dx * half, y - dy * half);
  cairo_line_to(cr, tx - dx * head * 0.6, ty - dy * head * 0.6);
  cairo_stroke(cr);
  cairo_move_to(cr, tx, ty);
  cairo_line_to(cr, tx - dx * head - dy * head * 0.55, ty - dy * head + dx * head * 0.55);
  cairo_line_to(cr, tx - dx * head + dy * head * 0.55, ty - dy * head - dx * head * 0.55);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void drive_inset(cairo_t* cr, const std::vector<double>& curve, double phase, double x0, double y0, double w, double h,
                 double line, double dot);

// Cell i's label (bold) in the band above its viewport, with the arrow of the wall's motion, and
// under it the cell's caption (law, e, phase) where it has one.
void cell_label(cairo_t* cr, const Picture& p, const Framing& f, int i) {
  const CellView& c = p.cells[i];
  const Viewport& vp = f.viewports[i];
  const double band = f.label_band, top = vp.y - band, cx = vp.x + vp.w / 2.0;
  const bool caption = !c.caption.empty();
  const double size = band * (caption ? 0.34 : 0.42), base = top + band * (caption ? 0.42 : 0.76);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
  set_font(cr, size, true);
  draw_markup(cr, c.label, cx, base, size, 0.5);
  const double label_w = markup_width(cr, c.label, size);
  if (caption) {
    // The caption and the drive's inset within the cell's width: a smaller font where they would
    // reach into the next cell's (three cells in a frame not much wider than tall).
    const bool inset = c.phase >= 0 && c.drive_curve.size() >= 2;
    const double inset_w = inset ? band * 1.15 : 0.0;
    double csize = band * 0.25;
    set_font(cr, csize, false);
    // Centred on the cell: half its width holds half the caption and the whole inset.
    const double fit = 0.98 * vp.w - 2.0 * inset_w, wide = markup_width(cr, c.caption, csize);
    if (wide > fit && fit > 0) csize *= fit / wide;
    set_font(cr, csize, false);
    draw_markup(cr, c.caption, cx, top + band * 0.84, csize, 0.5);
    // The cell's own drive, right of its caption, where its walls move.
    if (inset) {
      const double w = band * 0.9, h = band * 0.3;
      const double x0 = cx + markup_width(cr, c.caption, csize) / 2 + band * 0.25;
      drive_inset(cr, c.drive_curve, c.phase, x0, top + band * 0.84 - h * 0.85, w, h, 1.0, std::max(1.5, band * 0.04));
    }
  }
  const int dir = c.wall_speed > 0 ? 1 : (c.wall_speed < 0 ? -1 : 0);
  if (dir != 0) {
    // The motion is along z: its direction on screen comes from the camera.
    const Camera cam = Renderer::cell_camera(p, i);
    const Eigen::Vector2d a = project(cam, Eigen::Vector3d(0, 0, 0), vp.w, vp.h);
    const Eigen::Vector2d b = project(cam, Eigen::Vector3d(0, 0, 1), vp.w, vp.h);
    const Eigen::Vector2d d = (b - a).normalized() * dir;
    cairo_set_source_rgb(cr, 0.75, 0.2, 0.1);
    arrow(cr, cx + label_w / 2 + band * 0.5, base - size * 0.35, band * (caption ? 0.5 : 0.62), d.x(), d.y());
  }
}

// The z arrow and scale bar at a cell's lower left, on a white box over the balls.
void corner(cairo_t* cr, const CornerMarks& m, const Viewport& vp, double h) {
  const double pad = h * 0.2, x0 = vp.x + pad, y1 = vp.y + vp.h - pad, size = h * 0.5;
  set_font(cr, size, false);
  const double z_w = m.z_arrow ? h * 1.4 : 0.0, g_w = m.g_arrow ? h * 1.4 : 0.0;
  const double bar_w = m.scale.empty() ? 0.0 : m.scale_pixels + pad + markup_width(cr, m.scale, size);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, x0 - pad * 0.5, y1 - h + pad * 0.5, z_w + g_w + bar_w + pad, h - pad);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
  const double mid = y1 - h / 2 + pad * 0.25;
  if (m.z_arrow) {
    arrow(cr, x0 + h * 0.45, mid, h * 0.7, m.z.x(), m.z.y());
    draw_markup(cr, "z", x0 + h * 0.95, mid + size * 0.35, size, 0.0);
  }
  if (m.g_arrow) {
    cairo_set_source_rgb(cr, 0.1, 0.35, 0.15);
    arrow(cr, x0 + z_w + h * 0.45, mid, h * 0.7, m.g.x(), m.g.y());
    draw_markup(cr, "g", x0 + z_w + h * 0.95, mid + size * 0.35, size, 0.0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
  }
  if (!m.scale.empty()) {
    const double bx = x0 + z_w + g_w;
    cairo_set_line_width(cr, std::max(1.5, h * 0.08));
    cairo_move_to(cr, bx, mid), cairo_line_to(cr, bx + m.scale_pixels, mid);
    for (double x : {bx, bx + m.scale_pixels}) cairo_move_to(cr, x, mid - h * 0.15), cairo_line_to(cr, x, mid + h * 0.15);
    cairo_stroke(cr);
    draw_markup(cr, m.scale, bx + m.scale_pixels + pad, mid + size * 0.35, size, 0.0);
  }
}

// The size of the bottom band's parts: a tenth of the picture's height, or of its width in a
// portrait picture (a legend as tall as a tenth of a tall thin picture would not fit across).
double bottom_scale(const Picture& p) { return 0.10 * std::min(p.height, p.width); }

// The legend's bar: where it starts and how wide it is; the title sits left of it.
struct LegendBox {
  double x0, w;
};

// The title's width and the room the bar's first tick label takes left of the bar.
double legend_left_margin(cairo_t* cr, const Picture& p) {
  const double band = bottom_scale(p);
  set_font(cr, band * 0.22, false);
  return markup_width(cr, p.style.legend_title, band * 0.22) + band * 0.25;
}

// Centred when alone; else at the right edge, narrowed so that its title clears `left` (the end
// of the text and the phase inset), down to half its width.
LegendBox legend_box(cairo_t* cr, const Picture& p, double left) {
  const double band = bottom_scale(p);
  double w = std::min(p.width * 0.4, band * 7.0);
  if (p.text.empty()) return {(p.width - w) / 2, w};
  const double right = p.width - band * 0.5, room = right - left - legend_left_margin(cr, p);
  w = std::max(0.5 * w, std::min(w, room));
  return {right - w, w};
}

void legend(cairo_t* cr, const Picture& p, const LegendBox& box) {
  const Style& s = p.style;
  const double band = bottom_scale(p);
  const double w = box.w, h = band * 0.22, x0 = box.x0;
  const double y0 = p.height - band * 0.72;
  cairo_pattern_t* grad = cairo_pattern_create_linear(x0, 0, x0 + w, 0);
  for (int k = 0; k <= 16; ++k) {
    const double t = k / 16.0;
    const bool signed_map = s.color_by == ColorBy::Vz || s.color_by == ColorBy::SpinX;
    const Rgb c = signed_map ? diverging(2 * t - 1) : sequential(t);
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
  const std::vector<std::string> ticks = legend_ticks(s);
  for (int k = 0; k <= 4; ++k) {
    const double x = x0 + w * k / 4;
    const std::string& tick = ticks[k];
    cairo_move_to(cr, x, y0 + h);
    cairo_line_to(cr, x, y0 + h + band * 0.06);
    cairo_stroke(cr);
    centred_text(cr, tick, x, y0 + h + band * 0.28);
  }
  set_font(cr, band * 0.22, false);
  draw_markup(cr, s.legend_title, x0 - band * 0.25, y0 + h, band * 0.22, 1.0);
}

// The width the lines of text take at a font size.
double text_width(cairo_t* cr, const Picture& p, double size) {
  set_font(cr, size, false);
  double right = 0;
  for (const auto& line : p.text) right = std::max(right, size * 0.6 + markup_width(cr, line, size));
  return right;
}

// The text's font size: 2.2% of the height (9 px at least), smaller where the lines would
// reach past half the width beside a legend (6 px at least).
double text_size(cairo_t* cr, const Picture& p) {
  const double size = std::max(9.0, p.height * 0.022);
  const bool legend = p.style.legend && p.style.color_by != ColorBy::Uniform;
  const double right = text_width(cr, p, size);
  if (!legend || right <= 0.5 * p.width) return size;
  return std::max(6.0, size * 0.5 * p.width / right);
}

// Where the lines of text of the bottom-left corner end.
double text_right(cairo_t* cr, const Picture& p) {
  return p.text.empty() ? 0.0 : text_width(cr, p, text_size(cr, p));
}

// Lines of text in the bottom-left corner, clear of the cells (their band is kept free when a
// legend or text is drawn).
void text_lines(cairo_t* cr, const Picture& p) {
  const double size = text_size(cr, p);
  set_font(cr, size, false);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  double y = p.height - size * (0.5 + 1.3 * (p.text.size() - 1));
  for (const auto& line : p.text) {
    draw_markup(cr, line, size * 0.6, y, size, 0.0);  // typeset: V_e, T_{+}
    y += size * 1.3;
  }
}

// A small plot of the drive over one period, in the box (x0, y0, w, h), a dot at the phase.
void drive_inset(cairo_t* cr, const std::vector<double>& curve, double phase, double x0, double y0, double w, double h,
                 double line, double dot) {
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  const size_t n = curve.size();
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.3);
  cairo_set_line_width(cr, line);
  for (size_t k = 0; k < n; ++k) {
    const double x = x0 + w * k / (n - 1), y = y0 + h * (0.5 - 0.42 * curve[k]);
    if (k == 0) cairo_move_to(cr, x, y); else cairo_line_to(cr, x, y);
  }
  cairo_stroke(cr);
  const double f = phase * (n - 1);
  const size_t k = std::min(n - 2, static_cast<size_t>(f));
  const double s = curve[k] + (f - k) * (curve[k + 1] - curve[k]);
  cairo_set_source_rgb(cr, 0.75, 0.2, 0.1);
  cairo_arc(cr, x0 + w * phase, y0 + h * (0.5 - 0.42 * s), dot, 0, 2 * M_PI);
  cairo_fill(cr);
}

// The picture's inset, right of the text in the bottom band.
void phase_indicator(cairo_t* cr, const Picture& p, double x0) {
  const double band = bottom_scale(p);
  drive_inset(cr, p.drive_curve, p.phase, x0, p.height - band * 0.8, band * 1.6, band * 0.6, std::max(1.0, band * 0.025),
              std::max(2.0, band * 0.06));
}

// Text at the left, then the phase inset, then the legend, none over another: the legend
// narrows to clear the inset, and the inset is left out where even that leaves no room (the
// phase is in the text too).
BottomLayout layout(cairo_t* cr, const Picture& p) {
  const double band = bottom_scale(p), gap = band * 0.3;
  BottomLayout out;
  out.text_right = text_right(cr, p);
  out.inset = p.phase >= 0 && p.drive_curve.size() >= 2;
  out.inset_x0 = out.text_right + gap;
  out.inset_x1 = out.inset_x0 + band * 1.6;
  out.legend = p.style.legend && p.style.color_by != ColorBy::Uniform;
  if (!out.legend) return out;
  // The first tick label reaches about a quarter band left of the bar.
  const double tick = band * 0.25, margin = legend_left_margin(cr, p);
  LegendBox box = legend_box(cr, p, (out.inset ? out.inset_x1 : out.text_right) + gap + tick);
  if (out.inset && box.x0 - margin - tick < out.inset_x1 + gap) {
    out.inset = false;
    box = legend_box(cr, p, out.text_right + gap + tick);
  }
  out.legend_x0 = box.x0, out.legend_x1 = box.x0 + box.w;
  out.legend_left = box.x0 - margin - tick;
  return out;
}

void bottom_band(cairo_t* cr, const Picture& p) {
  const BottomLayout l = layout(cr, p);
  if (l.legend) legend(cr, p, {l.legend_x0, l.legend_x1 - l.legend_x0});
  if (!p.text.empty()) text_lines(cr, p);
  if (l.inset) phase_indicator(cr, p, l.inset_x0);
}

}  // namespace

std::vector<std::string> legend_ticks(const Style& s) {
  std::vector<std::string> out;
  char buf[32];
  const double lo = s.color_by == ColorBy::Vz || s.color_by == ColorBy::SpinX ? -s.color_range : 0.0;
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(buf, sizeof buf, "%g", (lo + (s.color_range - lo) * k / 4) / s.color_unit);
    std::string tick = buf;
    if (tick[0] == '-') tick.replace(0, 1, "\u2212");  // a minus sign, not a hyphen
    out.push_back(tick);
  }
  return out;
}

BottomLayout bottom_layout(const Picture& p) {
  const CairoSurface surface = CairoSurface::image(CAIRO_FORMAT_ARGB32, 1, 1);
  const CairoContext cr(surface);
  return layout(cr.get(), p);
}

double scale_bar_length(double per_d, double most) {
  if (!(per_d > 0) || !(most > 0)) return 0.0;
  const double reach = most / per_d, p = std::pow(10.0, std::floor(std::log10(reach)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= reach * (1 + 1e-12)) return m * p;
  return p;
}

namespace {

// Cell i's marks in its viewport of the framing.
CornerMarks marks_in(const Picture& p, const Viewport& vp, int i) {
  CornerMarks m;
  if (!p.style.labels) return m;
  const Camera cam = Renderer::cell_camera(p, i);
  const Eigen::Vector2d a = project(cam, Eigen::Vector3d(0, 0, 0), vp.w, vp.h);
  const Eigen::Vector2d d = project(cam, Eigen::Vector3d(0, 0, 1), vp.w, vp.h) - a;
  if (d.norm() > 0) m.z = d.normalized();
  m.z_arrow = std::abs(m.z.x()) > std::abs(m.z.y());
  const double g = p.cells[i].gravity;
  m.g_arrow = g != 0.0;
  if (m.g_arrow) m.g = g < 0.0 ? Eigen::Vector2d(-m.z) : m.z;
  if (p.style.scale_bar && cam.ortho) {
    const double length = scale_bar_length(1.0 / cam.pixel_size, 0.18 * vp.w);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g D", length);
    m.scale = buf, m.scale_pixels = length / cam.pixel_size;
  }
  return m;
}

}  // namespace

CornerMarks corner_marks(const Picture& p, int i) { return marks_in(p, frame_cells(p).viewports.at(i), i); }

void draw_overlays(Image& img, const Picture& p) {
  if (p.cells.empty()) return;
  const Framing f = frame_cells(p);
  if (p.style.labels)
    for (int i = 0; i < static_cast<int>(p.cells.size()); ++i) {
      const Viewport& vp = f.viewports[i];
      draw_band(img, p, vp.y - f.label_band, vp.y, [&](cairo_t* cr, const Picture&) { cell_label(cr, p, f, i); });
      const CornerMarks m = marks_in(p, vp, i);
      const int h = std::max(14, static_cast<int>(std::lround(0.05 * std::min(p.width, p.height))));
      if (m.z_arrow || m.g_arrow || !m.scale.empty())
        draw_band(img, p, vp.y + vp.h - h, vp.y + vp.h, [&](cairo_t* cr, const Picture&) { corner(cr, m, vp, h); });
    }
  draw_band(img, p, p.height - f.bottom_band, p.height, bottom_band);
}

}  // namespace render
