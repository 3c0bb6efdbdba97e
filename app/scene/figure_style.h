// A figure's size and type, as [[plot]] and `vibrobox plot` give them: a preset for the common
// targets (a journal column, a page, a slide) and what the user changes of it (width, height,
// font size, PNG resolution, titles). Lengths are physical: "3.4in", "8.6cm", "86mm", "245pt".
#pragma once

#include <optional>
#include <string>

#include "app/scene/figure_names.h"
#include "app/scene/setting_names.h"
#include "render/plot.h"

namespace app {

enum class FigurePreset { Column, Page, Slide };
const NameTable<FigurePreset>& figure_preset_names();  // "column", "page", "slide"

// An axis range the user fixed: either end, or both; an end left out follows the data.
struct AxisLimits {
  std::optional<double> lo, hi;
  bool operator==(const AxisLimits&) const = default;
};

struct FigureStyle {
  FigurePreset preset = FigurePreset::Page;
  std::optional<double> width, height;  // points, the whole figure; absent: the preset's
  std::optional<double> font;           // points
  std::optional<double> dpi;            // PNG only
  bool title = true;
  bool letters = true;  // (a), (b), ... on the panels of a figure of several
  AxisLimits xlim, ylim;  // every panel's x, y range (--xlim, --ylim; xlim, ylim of [[plot]])

  bool operator==(const FigureStyle&) const = default;
};

// The preset alone, as its style.
inline FigureStyle style_of(FigurePreset preset) {
  FigureStyle s;
  s.preset = preset;
  return s;
}

// "3.4in" -> 244.8 (points); nullopt when the text is not a positive number with a unit
// (in, cm, mm, pt).
std::optional<double> parse_length(const std::string& text);
// Points as the shortest of in / pt that reads back exactly: 244.8 -> "3.4in".
std::string length_text(double points);
// The units parse_length takes, for messages.
const char* length_units();

// "A:B", "A:" or ":B" (an end left out follows the data); nullopt unless the given ends are
// finite numbers and A < B.
std::optional<AxisLimits> parse_limits(const std::string& text);
// The limits as parse_limits reads them back, exactly: "-3:5.5", "1e-05:".
std::string limits_text(const AxisLimits& limits);
// What parse_limits takes, for messages.
const char* limits_form();
// Why the figure cannot take these limits on its x (y = false) or y axis, or "" when it can: one
// y range for panels of different quantities (fig6, profiles, rotation), an end <= 0 on a log axis.
std::string limits_refused(const std::string& figure, bool y, const AxisLimits& limits);

// The style's xlim and ylim on the panel's axes (a figure's own end on the wrong side of the
// user's other end is dropped).
void apply_limits(const FigureStyle& style, render::Panel& panel);

// The figure's page, font, resolution and titles from the style, for its grid of panels: the
// preset's width, each panel as tall as the preset's aspect makes it (at least 13 lines of text);
// its panels' letters and axis limits.
void apply_style(const FigureStyle& style, render::Figure& figure);

}  // namespace app
