// Figures for papers: panels of curves on linear or log axes with ticks, labels (with sub- and
// superscripts: "V_z", "T_{+}", "10^{3}", see markup.h), legends, error bars or bands, dashes.
// A figure has a physical size: its page in points (1/72 in), a font size in points and, for
// PNG, a resolution. One drawing code (cairo) for three outputs: PNG (libpng), PDF and SVG
// (vector, fonts embedded).
#pragma once

#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/image.h"
#include "render/ticks.h"

typedef struct _cairo cairo_t;

namespace render {

struct Series {
  std::vector<double> x, y, err;  // err: one per point, or empty
  Rgb color{0, 0, 0};
  double width = 1.6;             // in tenths of the font size (1.6: 1.6 pt at a 10 pt font)
  std::vector<double> dash;       // empty: solid; lengths in line widths
  std::string label;              // shown in the legend unless the panel lists its own entries
  bool band = false;              // errors as a shaded band instead of bars
};

struct Axis {
  std::string label;
  bool log = false;
  std::optional<double> lo, hi;  // fixed range; otherwise from the data
  std::optional<double> floor;   // the data's range is not taken below this (a log pdf's 1e-4)
};

// One line of a legend: a swatch (colour, dash) and its text.
struct LegendEntry {
  std::string label;
  Rgb color{0, 0, 0};
  double width = 1.6;
  std::vector<double> dash;
};

// Where the legend goes. Auto: inside, in the first corner (or edge middle) no curve crosses,
// else outside to the right (or under the panel). TopRight: there, whatever it covers. Slot: the
// place legend_slot of legend_candidates (a movie's frames keep the one that suits them all).
enum class LegendPlace { Auto, Outside, TopRight, Slot };

struct Panel {
  std::string title;
  bool heading = false;  // the title names the panel's column: drawn even without titles
  std::string tag;       // e.g. "(a)", at the left of the title's line, whatever the titles
  Axis x, y;
  std::vector<Series> series;
  bool legend = true;
  LegendPlace legend_place = LegendPlace::Auto;
  int legend_slot = 0;                      // with LegendPlace::Slot
  std::vector<LegendEntry> legend_entries;  // empty: one per labelled series
  std::string note;                         // drawn in the middle, e.g. "no data"
};

struct Figure {
  double width = 504, height = 312;  // points: the page of a PDF or SVG (7 in x 4.33 in)
  double font = 10;                  // points: ticks, axis labels and titles; legends at 90%
  double dpi = 150;                  // PNG pixels per inch
  bool titles = true;                // the panels' titles drawn
  int rows = 1, cols = 1;
  std::vector<Panel> panels;         // row by row
  // One legend for every panel (their curves share colours and line styles), in rows under the
  // panels, across the figure's width.
  std::vector<LegendEntry> legend;
  int pixel_width() const;           // of the PNG: width * dpi / 72, rounded
  int pixel_height() const;
};

// Whether a panel's title is drawn: it has one, and the figure draws titles or it is a heading.
inline bool title_shown(const Figure& f, const Panel& p) { return !p.title.empty() && (f.titles || p.heading); }

// A rectangle in points, y down.
struct Rect {
  double x0, y0, x1, y1;
};

// Where a panel's data land: the plot rectangle (points, y down) and the axis ranges.
struct PlotArea {
  double x0, y0, x1, y1;
  Ticks xt, yt;
  bool xlog, ylog;
  double map_x(double x) const;
  double map_y(double y) const;
};

// A panel as drawn: its plot area and, when it has one, its legend's box and lines.
struct PanelLayout {
  PlotArea area;
  std::optional<Rect> legend;
  std::vector<LegendEntry> entries;
  int legend_columns = 1;  // entry k in column k % columns, row k / columns
  std::vector<double> column_x;  // each column's left edge from the box's; empty: equal columns
};

// The figure's legend under the panels: its band's height (0 without one), and each entry's
// place (the left end of its swatch and its baseline).
struct FigureLegend {
  double height = 0;
  std::vector<std::pair<double, double>> at;
};

std::vector<PanelLayout> layout_figure(const Figure& figure);
FigureLegend layout_legend(const Figure& figure);
PlotArea plot_area(const Figure& figure, int panel);
// Draws in points (a PNG surface is scaled by dpi / 72 first).
void draw_figure(cairo_t* cr, const Figure& figure);
Image rasterize(const Figure& figure);
// format: "png", "pdf", "svg", or "csv" (its numbers, render/plot_data.h). Throws RenderError.
void save_figure(const Figure& figure, const std::string& path, const std::string& format);

// A series' errors as drawn (a band's edges, or the bars' ends): for each point that can be
// drawn, value - err and value + err through the plot area (points, y down), in the axis's
// units as the series holds them; on a log axis the lower edge stops at a thousandth of the value.
struct ErrorBand {
  std::vector<std::pair<double, double>> lower, upper;
};
ErrorBand error_band(const PlotArea& area, const Panel& panel, const Series& series);

// Whether any series of the panel has a finite point to draw.
bool has_data(const Panel& panel);
// Whether a point can be drawn on this axis (finite, and > 0 on a log axis).
bool usable(double v, bool log);

}  // namespace render
