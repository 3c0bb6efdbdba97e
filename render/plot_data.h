// A figure's numbers as it draws them, for another tool (a referee's "please change the colours"):
// one CSV row (RFC 4180) per point of every series of every panel, in the axes' units.
#pragma once

#include <ostream>
#include <string>

#include "render/plot.h"

namespace render {

// The header, then a row per point: panel (0-based, row by row), tag, title, x_label, y_label
// (the figure's markup: "T_{+}", "m V_e^{2}"), series (its legend label), colour (#rrggbb), dash
// (lengths in line widths, space-separated; empty: solid), x, y, err (empty where the series has
// no errors; nan where a point is not drawn). Numbers to 17 significant digits: read back, they
// are the drawn doubles.
void write_figure_csv(const Figure& figure, std::ostream& out);

// A field as CSV writes it: quoted (quotes doubled) where it holds a comma, a quote or a line end.
std::string csv_field(const std::string& text);

}  // namespace render
