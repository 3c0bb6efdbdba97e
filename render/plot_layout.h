// How a figure is laid out, as functions of its data and sizes: each panel's cell of the page,
// its margins from the text they hold, and where its legend covers no curve.
#pragma once

#include <vector>

#include "render/plot.h"

namespace render {

// A panel's data range along x or y (a linear y with its error bars, a log y its values): the
// drawable points only.
std::pair<double, double> data_range(const Panel& p, bool y_axis);

// For frames of a movie (one panel each, fixed axes): the legend slot their curves, all together,
// cross least, so that the legend stays still and covers as little as it can.
int quietest_legend_slot(const Figure& figure, const std::vector<Panel>& frames);

// One x range and one y range for all the panels (of a comparison): their data's union.
void share_axes(std::vector<Panel>& panels);

// Whether the segment (ax, ay)-(bx, by) passes through the rectangle (Liang-Barsky clipping).
bool segment_crosses(const Rect& r, double ax, double ay, double bx, double by);

// The polylines a series draws in the area: its runs of drawable points, mapped to points.
std::vector<std::vector<std::pair<double, double>>> series_polylines(const PlotArea& a, const Panel& p,
                                                                     const Series& s);

// How many segments of the panel's curves cross r (grown by `pad` on every side).
int curves_crossing(const PlotArea& a, const Panel& p, const Rect& r, double pad);

// The places tried for a legend box of w x h inside the area, best first: the top corners, the
// bottom corners, then the middles of the edges, each `inset` from the frame.
std::vector<Rect> legend_candidates(const PlotArea& a, double w, double h, double inset);

}  // namespace render
