// Overlays drawn with cairo onto a rendered image: cell labels with motion arrows, the colour
// legend, and lines of text (time, phase, N, e, drive). Real fonts through FreeType.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace render {

void draw_overlays(Image& image, const Picture& picture);

// The colour legend's five tick labels, in the units its title names (V_z / V_e, |V| / V_e,
// |ω| D / V_e): from -color_range (0 for a sequential map) to color_range, over color_unit,
// minus signs typeset.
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

// A scale bar's length in D: the largest 1, 2 or 5 times a power of ten that spans at most
// `most` pixels at `per_d` pixels per D.
double scale_bar_length(double per_d, double most);

// What a cell's lower-left corner says (the strings as drawn): "z" with an arrow along z when z
// lies across the frame (more horizontal than vertical on screen), "g" with an arrow the way
// gravity pulls in a cell that has it, and the scale bar's "<L> D" where the picture asks for one
// and the view is orthographic.
struct CornerMarks {
  bool z_arrow = false;
  Eigen::Vector2d z{0, -1};  // z's direction on screen (y down)
  bool g_arrow = false;
  Eigen::Vector2d g{0, 1};   // gravity's direction on screen
  std::string scale;         // "10 D", or empty
  double scale_pixels = 0;
};
CornerMarks corner_marks(const Picture& picture, int cell);

}  // namespace render
