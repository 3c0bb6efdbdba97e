#include "app/scene/figure_style.h"

#include <algorithm>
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
  if (!style.letters)
    for (render::Panel& p : f.panels) p.tag.clear();
}

}  // namespace app
