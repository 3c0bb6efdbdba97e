#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace render {
namespace {

Eigen::Matrix4f look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();  // forward
  const Eigen::Vector3d s = f.cross(up).normalized();     // right
  const Eigen::Vector3d u = s.cross(f);                    // true up
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Eigen::Matrix4f orthographic(double half_w, double half_h, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_w;
  m(1, 1) = 1.0 / half_h;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m.cast<float>();
}

Eigen::Matrix4f perspective(double fov_y, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m.cast<float>();
}

}  // namespace

Camera make_camera(const CameraSpec& spec, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   int width, int height) {
  const Eigen::Vector3d centre = 0.5 * (lo + hi), extent = hi - lo;
  const double radius = 0.5 * extent.norm(), aspect = double(width) / height;
  Eigen::Vector3d eye, target = centre, up(0, 0, 1);
  bool persp = spec.perspective;
  if (spec.preset == CameraPreset::Front || spec.preset == CameraPreset::Auto) {
    eye = centre + Eigen::Vector3d(3.0 * radius, 0, 0);  // looking along -x: y right, z up
  } else if (spec.preset == CameraPreset::Side) {
    eye = centre + Eigen::Vector3d(3.0 * radius, 0, 0);  // looking along -x: z right, y down
    up = Eigen::Vector3d(0, -1, 0);
  } else if (spec.preset == CameraPreset::Oblique) {
    eye = centre + 3.0 * radius * Eigen::Vector3d(-0.62, -0.50, 0.30).normalized();
    persp = true;
  } else {
    eye = spec.eye, target = spec.target, up = spec.up;
  }
  Camera cam;
  cam.view = look_at(eye, target, up);
  const double dist = (target - eye).norm();
  if (!persp) {
    // Fit the box's extent across and along the view, with a small margin.
    double half_w = 0, half_h = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                              (corner & 4) ? hi.z() : lo.z());
      const Eigen::Vector4f q = cam.view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
      half_w = std::max(half_w, std::abs(double(q.x())));
      half_h = std::max(half_h, std::abs(double(q.y())));
    }
    half_w *= 1.04, half_h *= 1.04;
    if (spec.preset == CameraPreset::Explicit && spec.ortho_height > 0) half_h = spec.ortho_height / 2, half_w = 0;
    if (half_w / half_h > aspect) half_h = half_w / aspect; else half_w = half_h * aspect;
    cam.projection = orthographic(half_w, half_h, std::max(1e-3, dist - 2 * radius), dist + 2 * radius);
    cam.ortho = true;
    cam.pixel_size = 2.0 * half_h / height;
  } else {
    double fov = spec.fov_deg * std::numbers::pi / 180.0;
    if (spec.preset != CameraPreset::Explicit) {
      // Fit the box's corners, seen from the eye, across and along the view with a 4% margin.
      double tan_h = 0.0;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                                (corner & 4) ? hi.z() : lo.z());
        const Eigen::Vector4f q = cam.view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
        const double depth = -double(q.z());  // the eye looks along -z, 3 radii from the centre
        tan_h = std::max({tan_h, std::abs(double(q.y())) / depth, std::abs(double(q.x())) / depth / aspect});
      }
      fov = 2.0 * std::atan(1.04 * tan_h);
    }
    cam.projection = perspective(fov, aspect, std::max(1e-3, dist - 1.5 * radius), dist + 1.5 * radius);
    cam.ortho = false;
    cam.pixel_size = 2.0 * std::tan(fov / 2.0) / height;
  }
  return cam;
}

Eigen::Vector2d project(const Camera& camera, const Eigen::Vector3d& p, int width, int height) {
  const Eigen::Vector4f clip =
      camera.projection * camera.view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height};
}

}  // namespace render
