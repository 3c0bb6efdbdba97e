// Colour maps for the balls: diverging (signed quantities like Vz: blue, white, red) and
// sequential (|v|: dark blue to yellow), piecewise linear between a few control colours.
#pragma once

#include <array>

namespace render {

using Rgb = std::array<float, 3>;

// t in [-1, 1]: -1 blue, 0 light grey, +1 red (clamped).
Rgb diverging(double t);
// t in [0, 1] (clamped).
Rgb sequential(double t);

}  // namespace render
