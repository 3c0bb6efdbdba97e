#include "app/scene/figure_style.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace app {
namespace {

struct Preset {
  double width;   // points
  double aspect;  // panel height / panel width
  double font;    // points
  double dpi;     // PNG
};

// A journal column (3.4 in), a page (7 in), a 16:9 slide (10 in x 5.625 in at 192 dpi: 1920 x 1080).
Preset preset_of(FigurePreset p) {
  switch (p) {
    case FigurePreset::Column: return {3.4 * 72, 0.75, 8, 300};
    case FigurePreset::Page: return {7.0 * 72, 0.62, 10, 200};
    case FigurePreset::Slide: return {10.0 * 72, 0.5625, 16, 192};
  }
  return {7.0 * 72, 0.62, 10, 200};
}

// The user's ends over the figure's own (shared or fixed); a figure's end on the wrong side of
// the user's other end is dropped, to follow the data.
void limit(render::Axis& a, const AxisLimits& l) {
  if (l.lo) a.lo = l.lo;
  if (l.hi) a.hi = l.hi;
  if (a.lo && a.hi && !(*a.lo < *a.hi)) (l.lo ? a.hi : a.lo).reset();
}

}  // namespace

const NameTable<FigurePreset>& figure_preset_names() {
  static const NameTable<FigurePreset> t(
      {{FigurePreset::Column, "column"}, {FigurePreset::Page, "page"}, {FigurePreset::Slide, "slide"}});
  return t;
}

const char* length_units() { return "a number with a unit: in, cm, mm or pt (e.g. \"3.4in\")"; }

std::optional<double> parse_length(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v <= 0) return std::nullopt;
  const std::string unit(end);
  if (unit == "in") return v * 72;
  if (unit == "cm") return v * 72 / 2.54;
  if (unit == "mm") return v * 72 / 25.4;
  if (unit == "pt") return v;
  return std::nullopt;
}

std::string length_text(double points) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6gin", points / 72);
  if (parse_length(buf) && std::abs(*parse_length(buf) - points) < 1e-9) return buf;
  std::snprintf(buf, sizeof buf, "%.10gpt", points);
  return buf;
}

const char* limits_form() {
  return "\"A:B\", numbers with A < B (leave an end out to follow the data: \"1e-5:\", \":4\")";
}

std::string limits_text(const AxisLimits& l) {
  auto end = [](const std::optional<double>& v) {
    char buf[40] = "";
    if (v) std::snprintf(buf, sizeof buf, "%.17g", *v);
    return std::string(buf);
  };
  return end(l.lo) + ":" + end(l.hi);
}

std::optional<AxisLimits> parse_limits(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) return std::nullopt;
  // One end: empty (the data's), or a whole finite number.
  auto end = [](const std::string& t, std::optional<double>& out) {
    if (t.empty()) return true;
    if (std::isspace(static_cast<unsigned char>(t[0]))) return false;
    char* stop = nullptr;
    const double v = std::strtod(t.c_str(), &stop);
    if (stop != t.c_str() + t.size() || !std::isfinite(v)) return false;
    out = v;
    return true;
  };
  AxisLimits l;
  if (!end(text.substr(0, colon), l.lo) || !end(text.substr(colon + 1), l.hi)) return std::nullopt;
  if (!l.lo && !l.hi) return std::nullopt;
  if (l.lo && l.hi && !(*l.lo < *l.hi)) return std::nullopt;
  return l;
}

std::string limits_refused(const std::string& figure, bool y, const AxisLimits& l) {
  if (y && !figure_one_y_quantity(figure))
    return figure + "'s rows plot different quantities on y: one y range cannot fit them (it takes an x range)";
  if (y && figure_log_y(figure) && ((l.lo && *l.lo <= 0) || (l.hi && *l.hi <= 0)))
    return figure + "'s y axis is logarithmic: its ends must be > 0";
  return "";
}

void apply_limits(const FigureStyle& style, render::Panel& panel) {
  limit(panel.x, style.xlim);
  limit(panel.y, style.ylim);
}

void apply_style(const FigureStyle& style, render::Figure& f) {
  const Preset p = preset_of(style.preset);
  f.font = style.font.value_or(p.font);
  f.width = style.width.value_or(p.width);
  const double panel_h = std::max(p.aspect * f.width / f.cols, 13 * f.font);
  f.height = panel_h * f.rows;
  f.height += render::layout_legend(f).height;  // the shared legend's rows under the panels
  if (style.height) f.height = *style.height;
  f.dpi = style.dpi.value_or(p.dpi);
  f.titles = style.title;
  for (render::Panel& p : f.panels) {
    if (!style.letters) p.tag.clear();
    apply_limits(style, p);
  }
}

}  // namespace app
