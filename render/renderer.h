// Draws cells of balls off-screen: ray-cast sphere impostors (one instanced quad per ball), the
// cell's edges where the cell is at that instant (lab frame), colour by a quantity, several
// cells side by side, and overlays (labels, motion arrows, legend, text) through cairo. Knows
// nothing of collisions: it gets positions, velocities and the wall offset.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/framing.h"
#include "render/colormap.h"
#include "render/gl_context.h"
#include "render/image.h"

namespace render {

struct CellView {
  Eigen::Vector3d box{20.0, 20.0, 60.0};
  double wall_offset = 0.0;  // lab z of the lower wall
  double wall_speed = 0.0;   // sign gives the arrow
  double reach = 0.0;        // the drive amplitude: the view frames [-reach, Lz + reach]
  double gravity = 0.0;      // along z; not 0: the corner's "g" arrow shows which way it pulls
  std::span<const Eigen::Vector3d> positions, velocities;
  // Rough gases: each ball's angular velocity (colour by spin) and orientation (a unit
  // quaternion, body to world: the marking painted on the ball turns with it). Empty: none.
  std::span<const Eigen::Vector3d> angular_velocities;
  std::span<const Eigen::Quaterniond> orientations;
  std::string label;    // drawn above the cell
  std::string caption;  // under the label (law, e, phase) in a picture of several cells
  // With a caption: the cell's drive over one period in [-1, 1] and its phase, drawn as a small
  // inset right of the caption (phase >= 0; none for walls that do not move).
  std::vector<double> drive_curve;
  double phase = -1.0;
  // Balls no pixel of which can show (behind nearer balls, orthographic views with samples = 1)
  // are not drawn: the same pixels, less llvmpipe work (occlusion.h). Off only to compare.
  bool cull_hidden = true;
};

// What a ball's colour says: its V_z (diverging map), its speed (sequential), its spin |w|
// (sequential) or w_x (diverging; rough gases), or nothing.
enum class ColorBy { Vz, Speed, Uniform, Spin, SpinX };

struct Style {
  ColorBy color_by = ColorBy::Vz;
  double color_range = 2.0;     // |vz| or |v| at the ends of the map
  Rgb uniform{0.85f, 0.55f, 0.20f};
  Rgb background{1.0f, 1.0f, 1.0f};
  bool lighting = true;
  bool labels = true;   // cell labels and motion arrows
  bool legend = true;   // colour legend (not for "uniform")
  // Balls with an orientation carry a marking that turns with them: a band on the body's equator
  // (z = 0) with a dot of the other shade at its +x, and a dot at its +z pole; where the balls
  // are at least 9 pixels across (orthographic views).
  bool marking = true;
  std::string legend_title = "V_z / V_e";
  double color_unit = 1.0;  // the legend's ticks are the values over this (V_e), in its title's units
  // A bar of a round length in D at each cell's lower left (orthographic views: one scale).
  bool scale_bar = false;
};

struct Picture {
  int width = 1280, height = 720;
  // 1: analytic edge antialiasing (balls sorted back to front and blended); 2-4: multisampling
  // with alpha to coverage (llvmpipe offers 4 at most).
  int samples = 1;
  CameraSpec camera;
  Style style;
  std::vector<CellView> cells;
  std::vector<std::string> text;  // overlay lines, bottom left
  // Phase indicator (drawn when phase >= 0): the drive's offset over one period, in [-1, 1].
  std::vector<double> drive_curve;
  double phase = -1.0;
  // Balls no pixel of which can show (behind nearer balls, orthographic views with samples = 1)
  // are not drawn: the same pixels, less llvmpipe work (occlusion.h). Off only to compare.
  bool cull_hidden = true;
};

class Renderer {
 public:
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Throws RenderError for a size beyond the context's limits or a GL failure.
  Image render(const Picture& picture);
  // How many balls the last render left out as hidden (Picture::cull_hidden).
  size_t culled() const { return culled_; }

  // Pixel rectangle (x, y from the top-left, w, h) of cell i of n in a picture, and its camera.
  using Viewport = render::Viewport;  // framing.h: where each cell goes, and at what scale
  static Viewport cell_viewport(const Picture& picture, int i);
  static Camera cell_camera(const Picture& picture, int i);

 private:
  struct Gpu;
  void ensure_targets(int width, int height, int samples);
  void draw_cell(const Picture& picture, int i);
  void cull_hidden_balls(const CellView& cell, const Camera& camera, const Viewport& viewport,
                         std::vector<uint32_t>& order);

  GlContext& context_;
  std::unique_ptr<Gpu> gpu_;
  size_t culled_ = 0;
};

}  // namespace render
