// A contact sheet: pictures in a grid, each with its caption under it (the first line bold), on
// white, as one image.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"

namespace render {

struct SheetTile {
  Image image;
  std::vector<std::string> caption;  // lines, typeset (V_e, T_{+})
};

// columns: tiles per row (at least 1). Tiles may differ in size: each cell of the grid is as large
// as the largest, the picture centred in it.
Image contact_sheet(const std::vector<SheetTile>& tiles, int columns);

}  // namespace render
