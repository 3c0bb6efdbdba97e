// Overlays drawn with cairo onto a rendered image: cell labels with motion arrows, the colour
// legend, and lines of text (time, phase, N, e, drive). Real fonts through FreeType.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace render {

void draw_overlays(Image& image, const Picture& picture);

// The colour legend's five tick labels, in the units of the quantity the colour shows (the
// legend's title names it: V_z, |V|, |ω| D): from -color_range (0 for a sequential map) to
// color_range, minus signs typeset.
std::vector<std::string> legend_ticks(const Style& style);

// Where the bottom band puts its parts, left to right (pixels): the text lines end at
// text_right; the drive-phase inset spans [inset_x0, inset_x1] when drawn; the legend, title and
// first tick label included, spans [legend_left, legend_x1] (its bar from legend_x0).
struct BottomLayout {
  double text_right = 0;
  bool inset = false;
  double inset_x0 = 0, inset_x1 = 0;
  bool legend = false;
  double legend_left = 0, legend_x0 = 0, legend_x1 = 0;
};
BottomLayout bottom_layout(const Picture& picture);

}  // namespace render
