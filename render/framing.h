// How the cells of a picture share its pixels: the orientation (CameraPreset::Auto resolved to
// the one that draws them larger), one equal viewport per cell, side by side when upright or
// stacked when lying, each framing the same extent so that every cell is drawn at one scale, with
// a band above each for its label and caption.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/camera.h"

namespace render {

struct Picture;

// A pixel rectangle, x and y from the top-left corner.
struct Viewport {
  int x, y, w, h;
};

struct Framing {
  CameraPreset preset = CameraPreset::Front;  // never Auto
  bool stacked = false;                       // lying cells one above the other
  int label_band = 0;                         // pixels above each viewport (0: no labels)
  int bottom_band = 0;                        // pixels under the cells for text and legend
  std::vector<Viewport> viewports;
  Eigen::Vector3d extent{0, 0, 0};            // what each viewport frames, the largest cell's
};

Framing frame_cells(const Picture& picture);

// Auto: Side (z across) when lying cells stacked come out a quarter larger than upright cells
// side by side in the room each gets; Front otherwise (the paper's Fig. 1 stands the cell up). extent: the framed box (y across, z along the cell).
CameraPreset auto_preset(const Eigen::Vector3d& extent, int cells, int width, int height, int label_band,
                         int bottom_band);

}  // namespace render
