// Text with sub- and superscripts for plots and overlays: "V_z", "T_{+}", "10^{3}", "m V_e^{2}".
// A '_' or '^' takes the next character (UTF-8 aware) or a {group}; scripts are 70% high, raised
// or lowered by a fraction of the size. Everything else is drawn as it is.
#pragma once

#include <string>

typedef struct _cairo cairo_t;

namespace render {

// Draws s with its baseline at y. align: 0 left of x, 0.5 centred on x, 1 right of x.
void draw_markup(cairo_t* cr, const std::string& s, double x, double y, double size, double align);

// The advance width of s at this size (what draw_markup would cover along the baseline).
double markup_width(cairo_t* cr, const std::string& s, double size);

}  // namespace render
