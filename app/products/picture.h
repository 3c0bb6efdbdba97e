// What a picture of the scene shows at one moment, built the same way for images and movie
// frames: every cell's balls and cell position, labels, legend, text, the phase indicator.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "app/scene/scene.h"
#include "render/renderer.h"
#include "sim/kernel.h"

namespace app {

// One cell at one moment (views into a frame or a captured copy).
struct CellState {
  std::span<const sim::Vec3> r, v;
  double time = 0, phase = 0, offset = 0;
  double direction = 0;  // where the cell is about to move: > 0 up
  // Rough gases: angular velocities and orientations (empty for smooth ones).
  std::span<const sim::Vec3> w;
  std::span<const Eigen::Quaterniond> q;
};

CellState state_of(const sim::Frame& f, const sim::WallLaw& law);

// A stored orientation (w, x, y, z) as a quaternion; throws std::runtime_error, the message
// starting with `what`, unless it is a unit one.
Eigen::Quaterniond stored_orientation(const double* wxyz, const std::string& what);

// moment: "perigee", "apogee", or "" (shown after the phase in the text). laws: each cell's
// wall law (its kernel's, or a stored run's as its scene gives it).
render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<const sim::WallLaw*>& laws,
                           const std::vector<CellState>& cells, const std::string& moment);
render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<sim::Kernel*>& kernels,
                           const std::vector<CellState>& cells, const std::string& moment);
render::Picture picture_of(const Scene& scene, const ImageSpec& look,
                           const std::vector<sim::Kernel*>& kernels,
                           const std::vector<sim::Frame>& frames, const std::string& moment);

}  // namespace app
