// Cameras: presets framed on a box (front view along x like the paper's Fig. 1, an oblique 3/4
// view) or explicit; orthographic or perspective. Matrices in OpenGL conventions.
#pragma once

#include <Eigen/Core>
#include <string>

namespace render {

// Front (along -x: y right, z up), side (along -x: z right, for wide frames), oblique (a 3/4 view
// in perspective), explicit (eye, target, up), or auto: front or side, whichever draws the cells
// larger in the frame (framing.h), so that a tall cell stands in a tall frame and lies in a wide one.
enum class CameraPreset { Auto, Front, Side, Oblique, Explicit };

struct CameraSpec {
  CameraPreset preset = CameraPreset::Auto;
  bool perspective = false;      // the oblique preset is drawn in perspective unless asked
  Eigen::Vector3d eye{-80.0, 10.0, 30.0}, target{10.0, 10.0, 30.0}, up{0.0, 0.0, 1.0};
  double fov_deg = 30.0;     // vertical, perspective only
  double ortho_height = 0.0;  // explicit orthographic: view height in box units (0: fit)

  bool operator==(const CameraSpec&) const = default;
};

struct Camera {
  Eigen::Matrix4f view, projection;
  bool ortho = true;
  double pixel_size = 1.0;  // view units per pixel (ortho) or per pixel and unit depth
};

// A camera for spec that frames the box [lo, hi] in a viewport of the given pixel size.
Camera make_camera(const CameraSpec& spec, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   int width, int height);

// A point's pixel position (x right, y down from the top-left corner) in that viewport.
Eigen::Vector2d project(const Camera& camera, const Eigen::Vector3d& p, int width, int height);

}  // namespace render
