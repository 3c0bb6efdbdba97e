// Figures for papers: panels of curves on linear or log axes with ticks, labels (with sub- and
// superscripts: "V_z", "T_{+}", "10^{3}"), legends, error bars or bands, dashes. One drawing
// code (cairo) for three outputs: PNG (libpng, fast), PDF and SVG (vector).
#pragma once

#include <optional>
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
  double width = 1.6;
  std::vector<double> dash;  // empty: solid; lengths in line widths
  std::string label;
  bool band = false;  // errors as a shaded band instead of bars
};

struct Axis {
  std::string label;
  bool log = false;
  std::optional<double> lo, hi;  // fixed range; otherwise from the data
};

struct Panel {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  bool legend = true;
  bool legend_outside = false;  // to the right of the plot area (for many curves)
  std::string note;  // drawn in the middle, e.g. "no data"
};

struct Figure {
  int width = 900, height = 600;  // pixels (PNG) or points (PDF, SVG)
  int rows = 1, cols = 1;
  std::vector<Panel> panels;  // row by row
};

// Where a panel's data land: the plot rectangle and the axis ranges.
struct PlotArea {
  double x0, y0, x1, y1;  // device units, y down
  Ticks xt, yt;
  bool xlog, ylog;
  double map_x(double x) const;
  double map_y(double y) const;
};

PlotArea plot_area(const Figure& figure, int panel);
void draw_figure(cairo_t* cr, const Figure& figure);
Image rasterize(const Figure& figure);
// format: "png", "pdf" or "svg". Throws RenderError.
void save_figure(const Figure& figure, const std::string& path, const std::string& format);

// Whether any series of the panel has a finite point to draw.
bool has_data(const Panel& panel);

}  // namespace render
