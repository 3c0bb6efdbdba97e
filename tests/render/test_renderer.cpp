// The renderer on hand-placed scenes: the pixel at each ball's projected centre has its colour,
// the background elsewhere, nearer balls hide farther ones, sizes are as asked; the same input
// gives the same PNG bytes; perigee and apogee differ where the cell moved. No DISPLAY needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "render/overlay.h"
#include "render/renderer.h"
#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using Eigen::Vector3d;

render::GlContext& context() {
  static std::unique_ptr<render::GlContext> c = [] {
    unsetenv("DISPLAY");
    // The pixels are held to references made with llvmpipe: by default Mesa's software device
    // through EGL, whatever GPU the machine has; CTest runs them again on OSMesa (render.osmesa),
    // and the context test on auto (render.auto).
    const char* b = std::getenv("VIBROBOX_TEST_BACKEND");
    const std::string backend = b ? b : "llvmpipe";
    return render::make_context(backend == "egl"        ? render::Backend::Egl
                                : backend == "llvmpipe" ? render::Backend::Llvmpipe
                                : backend == "osmesa"   ? render::Backend::Osmesa
                                                        : render::Backend::Auto);
  }();
  return *c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vibrobox_test_" + name)).string();
}

struct HandScene {
  std::vector<Vector3d> r, v;
  render::Picture picture(int w, int h) const {
    render::Picture p;
    p.width = w, p.height = h;
    p.samples = 4;
    p.style.color_by = render::ColorBy::Uniform;
    p.style.lighting = false;
    p.style.labels = false;
    p.style.legend = false;
    render::CellView c;
    c.positions = r;
    c.velocities = v;
    p.cells.push_back(c);
    return p;
  }
};

bool near_color(const uint8_t* px, const render::Rgb& c, int tol = 3) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(px[k] - static_cast<int>(std::lround(c[k] * 255))) > tol) return false;
  return true;
}

TEST(Renderer, BallsAtTheirProjectedCentresBackgroundElsewhere) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 5, 10), Vector3d(10, 15, 45), Vector3d(3, 10, 30)}, {}};
  render::Picture p = s.picture(320, 480);
  const render::Image img = renderer.render(p);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 480);
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  for (const auto& r : s.r) {
    const Eigen::Vector2d q = render::project(cam, r, 320, 480);
    EXPECT_TRUE(near_color(img.pixel(int(q.x()), int(q.y())), p.style.uniform))
        << r.transpose() << " at " << q.transpose();
  }
  // Far from every ball: background (white).
  for (const Vector3d& empty : {Vector3d(10, 10, 20), Vector3d(10, 3, 50)}) {
    const Eigen::Vector2d q = render::project(cam, empty, 320, 480);
    EXPECT_TRUE(near_color(img.pixel(int(q.x()), int(q.y())), {1, 1, 1})) << empty.transpose();
  }
}

// Two contexts of one display live in one thread (the tests' own and a run's, or two renderers):
// each renderer makes its context current before it draws, and the one ended first neither
// terminates the display the other shares nor leaves the thread without its context.
TEST(Renderer, TwoContextsInOneThreadDrawTheSamePictureWhicheverEndsFirst) {
  HandScene s{{Vector3d(10, 5, 10), Vector3d(10, 15, 45), Vector3d(3, 10, 30)}, {}};
  const render::Picture p = s.picture(160, 240);
  render::Renderer mine(context());
  const std::vector<uint8_t> before = mine.render(p).rgba;
  const char* b = std::getenv("VIBROBOX_TEST_BACKEND");
  const render::Backend backend = b && std::string(b) == "osmesa" ? render::Backend::Osmesa : render::Backend::Llvmpipe;
  {
    auto other = render::make_context(backend);
    render::Renderer theirs(*other);
    EXPECT_EQ(theirs.render(p).rgba, before);
    EXPECT_EQ(mine.render(p).rgba, before);  // drawn on mine again, with theirs alive
  }
  EXPECT_EQ(mine.render(p).rgba, before);  // and after theirs has ended
}

// A ball is as wide on screen as its diameter projects: the row through its centre is the
// ball's colour over 2 r pixels (r the projected radius), background around.
TEST(Renderer, BallDiameterInPixelsIsItsProjectedDiameter) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 10, 30)}, {}};
  render::Picture p = s.picture(400, 600);
  const render::Image img = renderer.render(p);
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  const Eigen::Vector2d c = render::project(cam, s.r[0], 400, 600);
  // The front view looks along x: y runs across the screen.
  const double radius = (render::project(cam, s.r[0] + Vector3d(0, 0.5, 0), 400, 600) - c).norm();
  ASSERT_GT(radius, 4.0);
  const int row = static_cast<int>(c.y());
  int width = 0;
  // Within three radii of the centre (the cell's edges are farther).
  for (int x = static_cast<int>(c.x() - 3 * radius); x <= static_cast<int>(c.x() + 3 * radius); ++x)
    width += !near_color(img.pixel(x, row), {1, 1, 1}, 40);
  EXPECT_NEAR(width, 2 * radius, 2.0);
}

TEST(Renderer, NearerBallHidesFartherOne) {
  render::Renderer renderer(context());
  // Both on the same line of sight along x (the front view looks along -x): the one at large x
  // is in front. Colour by vz to tell them apart: +2 red, -2 blue.
  HandScene s{{Vector3d(18, 10, 30), Vector3d(8, 10, 30)}, {Vector3d(0, 0, 2), Vector3d(0, 0, -2)}};
  render::Picture p = s.picture(200, 400);
  p.style.color_by = render::ColorBy::Vz;
  const render::Image img = renderer.render(p);
  const Eigen::Vector2d q = render::project(render::Renderer::cell_camera(p, 0), s.r[0], 200, 400);
  EXPECT_TRUE(near_color(img.pixel(int(q.x()), int(q.y())), render::diverging(1.0)));
  // And swapped.
  std::swap(s.v[0], s.v[1]);
  p = s.picture(200, 400);
  p.style.color_by = render::ColorBy::Vz;
  const render::Image img2 = renderer.render(p);
  EXPECT_TRUE(near_color(img2.pixel(int(q.x()), int(q.y())), render::diverging(-1.0)));
}

TEST(Renderer, SameInputSamePngBytes) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 5, 10), Vector3d(10, 15, 45)}, {Vector3d(0, 0, 1), Vector3d(0, 0, -1)}};
  render::Picture p = s.picture(256, 256);
  p.style.color_by = render::ColorBy::Vz;
  p.style.lighting = true;
  p.style.labels = true;
  p.style.legend = true;
  p.cells[0].label = "N = 2";
  p.text = {"t = 1.5"};
  const std::string a = temp_path("a.png"), b = temp_path("b.png");
  render::write_png(a, renderer.render(p), {{"scene", "test"}, {"seed", "1"}});
  render::write_png(b, renderer.render(p), {{"scene", "test"}, {"seed", "1"}});
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string da((std::istreambuf_iterator<char>(fa)), {}), db((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(da.empty());
  EXPECT_EQ(da, db);
  render::TextChunks text;
  const render::Image back = render::read_png(a, &text);
  EXPECT_EQ(back.width, 256);
  ASSERT_EQ(text.size(), 2u);
  EXPECT_EQ(text[0].first, "scene");
  EXPECT_EQ(text[1].second, "1");
}

TEST(Renderer, PerigeeAndApogeeDifferWhereTheCellMoved) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 10, 30)}, {}};
  render::Picture p = s.picture(200, 500);
  p.cells[0].reach = 1.0;
  p.cells[0].wall_offset = -1.0;
  const render::Image perigee = renderer.render(p);
  p.cells[0].wall_offset = 1.0;
  const render::Image apogee = renderer.render(p);
  // The lower edge of the cell moved up by 2 units: rows near z = -1 and z = +1 change; the
  // ball in the middle (same lab position) does not.
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  int changed_low = 0, changed_mid = 0;
  const int y_low0 = int(render::project(cam, Vector3d(0, 10, -1), 200, 500).y());
  const int y_low1 = int(render::project(cam, Vector3d(0, 10, 1), 200, 500).y());
  const int y_mid = int(render::project(cam, Vector3d(0, 10, 30), 200, 500).y());
  for (int y = y_low1 - 2; y <= y_low0 + 2; ++y)
    for (int x = 0; x < 200; ++x)
      changed_low += std::memcmp(perigee.pixel(x, y), apogee.pixel(x, y), 3) != 0;
  for (int x = 0; x < 200; ++x) changed_mid += std::memcmp(perigee.pixel(x, y_mid), apogee.pixel(x, y_mid), 3) != 0;
  EXPECT_GT(changed_low, 100);
  EXPECT_EQ(changed_mid, 0);
}

TEST(Renderer, RefusesImpossibleSizes) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 10, 30)}, {}};
  render::Picture p = s.picture(100000, 100);
  EXPECT_THROW(renderer.render(p), render::RenderError);
}

}  // namespace

namespace {

// The bottom band at any size: the text, the drive-phase inset and the legend (its title and
// first tick label included) side by side, none over another, all inside the picture. At
// 900x1000 the inset used to be drawn over the legend's title and its -2 tick.
TEST(Overlay, BottomBandPartsNeverOverlap) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {900, 1000}, {320, 240}, {1280, 720}, {1920, 1080}, {1500, 1200}, {600, 1200}, {300, 900}}) {
    render::Picture p;
    p.width = w, p.height = h;
    p.text = {"t = 2.00   phase 0.50 (apogee)", "e = 0.8   sawtooth   V_e = 1"};
    p.phase = 0.5;
    p.drive_curve = {-1, 0, 1, 0, -1};
    p.style.legend_title = "V_z";
    const render::BottomLayout l = render::bottom_layout(p);
    ASSERT_TRUE(l.legend);
    EXPECT_LE(l.legend_x1, w) << w << "x" << h;
    if (l.inset) {
      EXPECT_GE(l.inset_x0, l.text_right) << w << "x" << h;
      EXPECT_LE(l.inset_x1, l.legend_left) << w << "x" << h;
    }
    if (w >= 900) EXPECT_TRUE(l.inset) << w << "x" << h;  // room enough for all three
    EXPECT_GE(l.legend_left, l.text_right) << w << "x" << h;
  }
}

}  // namespace

namespace {

// Colour by vz (diverging) and by speed (sequential): the centre of an unlit ball has the map's
// colour of its velocity over the colour range; an explicit camera looking at a ball puts it at
// the image centre, a perspective one draws a nearer ball larger.
TEST(Renderer, ColourModesAndExplicitCameras) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 4, 10), Vector3d(10, 10, 30), Vector3d(10, 16, 50)},
              {Vector3d(0, 0, 2), Vector3d(0, 0, -1), Vector3d(0, 0.6, 0.8)}};
  render::Picture p = s.picture(320, 480);
  p.style.legend = false;
  p.style.color_range = 2.0;
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  auto centre_of = [&](const render::Image& img, int i) {
    const Eigen::Vector2d q = render::project(cam, s.r[i], 320, 480);
    return img.pixel(int(q.x()), int(q.y()));
  };
  p.style.color_by = render::ColorBy::Vz;
  const render::Image vz = renderer.render(p);
  EXPECT_TRUE(near_color(centre_of(vz, 0), render::diverging(1.0), 6));
  EXPECT_TRUE(near_color(centre_of(vz, 1), render::diverging(-0.5), 6));
  EXPECT_TRUE(near_color(centre_of(vz, 2), render::diverging(0.4), 6));
  p.style.color_by = render::ColorBy::Speed;
  const render::Image speed = renderer.render(p);
  EXPECT_TRUE(near_color(centre_of(speed, 0), render::sequential(1.0), 6));
  EXPECT_TRUE(near_color(centre_of(speed, 1), render::sequential(0.5), 6));
  EXPECT_TRUE(near_color(centre_of(speed, 2), render::sequential(0.5), 6));
  // An explicit camera from -x at the middle ball: it is at the centre of the picture.
  p.style.color_by = render::ColorBy::Uniform;
  p.camera.preset = render::CameraPreset::Explicit;
  p.camera.eye = Vector3d(-60, 10, 30);
  p.camera.target = Vector3d(10, 10, 30);
  p.camera.up = Vector3d(0, 0, 1);
  p.camera.perspective = true;
  p.camera.fov_deg = 30;
  const render::Image look = renderer.render(p);
  EXPECT_TRUE(near_color(look.pixel(160, 240), p.style.uniform));
  // Perspective: the same ball from half as far is about twice as wide.
  auto width_at_centre = [&](const render::Image& img) {
    int w = 0;
    for (int x = 0; x < 320; ++x) w += near_color(img.pixel(x, 240), p.style.uniform, 40);
    return w;
  };
  const int far = width_at_centre(look);
  p.camera.eye = Vector3d(-25, 10, 30);
  const int near = width_at_centre(renderer.render(p));
  EXPECT_GT(far, 3);
  EXPECT_NEAR(double(near) / far, 2.0, 0.25);
}

// A ball spinning about the line of sight at |w| = 2: its orientations at two frames 0.55 apart
// (from the kernel, which integrates them) turn its marking's light dot (body +x, set 40 degrees
// off the line of sight) about the ball's image centre by |w| dt = 1.1 rad, and each frame's dot
// is where the orientation projects it.
TEST(Renderer, TheMarkingTurnsWithTheBallByTheExpectedAngle) {
  render::Renderer renderer(context());
  const Vector3d centre(1, 1, 1);
  HandScene s{{centre}, {Vector3d::Zero()}};
  render::Picture p = s.picture(240, 240);
  p.samples = 1;
  p.style.background = {0, 0, 0};
  p.cells[0].box = Vector3d(2, 2, 2);
  p.camera.preset = render::CameraPreset::Front;
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  // Towards the eye (view-space +z) in world coordinates, and the dot's direction.
  const Vector3d eye = cam.view.row(2).head<3>().cast<double>().normalized();
  const Vector3d up = (Vector3d(0, 0, 1) - eye.z() * eye).normalized();
  const double tilt = 50.0 * M_PI / 180;  // from the line of sight
  const Vector3d dot_dir = std::cos(tilt) * eye + std::sin(tilt) * up;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitX(), dot_dir);
  // One ball in a big closed box, spun about the line of sight.
  sim::GasParams gas;
  gas.n = 1;
  gas.box = Vector3d(200, 200, 200);
  gas.rough.beta = 0.5;
  sim::DriveParams drive;
  drive.law = sim::Law::Static;
  sim::Kernel k(gas, sim::make_wall_law(drive, 200.0));
  k.spin(std::vector<Vector3d>{2.0 * eye});
  auto dot_angle = [&](const Eigen::Quaterniond& q, double* expected) {
    const std::vector<Eigen::Quaterniond> o = {q * q0};
    p.cells[0].orientations = o;
    const render::Image img = renderer.render(p);
    const Eigen::Vector2d c = render::project(cam, centre, 240, 240);
    const Eigen::Vector2d d = render::project(cam, centre + 0.5 * (q * dot_dir), 240, 240) - c;
    *expected = std::atan2(d.y(), d.x());
    double sx = 0, sy = 0, m = 0;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 240; ++x) {
        const uint8_t* px = img.pixel(x, y);
        if (px[0] > 215 && px[1] > 215 && px[2] > 215) sx += x + 0.5, sy += y + 0.5, m += 1;
      }
    EXPECT_GT(m, 10) << "no dot drawn";
    return std::atan2(sy / m - c.y(), sx / m - c.x());
  };
  double e1 = 0, e2 = 0;
  const Eigen::Quaterniond first = k.frame().orientations[0];
  const double a1 = dot_angle(first, &e1);
  k.run({UINT64_MAX, 0.55});
  const double a2 = dot_angle(k.frame().orientations[0], &e2);
  const double deg = M_PI / 180;
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };
  EXPECT_NEAR(wrap(a1 - e1), 0.0, 3 * deg);
  EXPECT_NEAR(wrap(a2 - e2), 0.0, 3 * deg);
  EXPECT_NEAR(std::abs(wrap(a2 - a1)), 1.1, 3 * deg);
  // No marking asked: no dot.
  p.style.marking = false;
  double unused = 0;
  const std::vector<Eigen::Quaterniond> o = {q0};
  p.cells[0].orientations = o;
  const render::Image plain = renderer.render(p);
  int light = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 240; ++x) light += plain.pixel(x, y)[2] > 215;
  EXPECT_EQ(light, 0);
  (void)unused;
  // Asked, but on a ball 6 pixels across (a thumbnail's): none either, the same pixels as without.
  p.style.marking = true;
  p.width = p.height = 12;
  const render::Image tiny = renderer.render(p);
  p.cells[0].orientations = {};
  EXPECT_EQ(tiny.rgba, renderer.render(p).rgba);
}

// Spin colours: |w| on the sequential map, w_x on the diverging one.
TEST(Renderer, SpinColoursFollowTheAngularVelocities) {
  render::Renderer renderer(context());
  HandScene s{{Vector3d(10, 4, 10), Vector3d(10, 16, 50)}, {Vector3d(0, 0, 2), Vector3d(0, 0, -1)}};
  const std::vector<Vector3d> w = {Vector3d(1, 0, 0), Vector3d(-0.6, 0.8, 0)};
  render::Picture p = s.picture(320, 480);
  p.cells[0].angular_velocities = w;
  p.style.color_range = 2.0;
  const render::Camera cam = render::Renderer::cell_camera(p, 0);
  auto centre_of = [&](const render::Image& img, int i) {
    const Eigen::Vector2d q = render::project(cam, s.r[i], 320, 480);
    return img.pixel(int(q.x()), int(q.y()));
  };
  p.style.color_by = render::ColorBy::Spin;
  const render::Image spin = renderer.render(p);
  EXPECT_TRUE(near_color(centre_of(spin, 0), render::sequential(0.5), 6));
  EXPECT_TRUE(near_color(centre_of(spin, 1), render::sequential(0.5), 6));
  p.style.color_by = render::ColorBy::SpinX;
  const render::Image spin_x = renderer.render(p);
  EXPECT_TRUE(near_color(centre_of(spin_x, 0), render::diverging(0.5), 6));
  EXPECT_TRUE(near_color(centre_of(spin_x, 1), render::diverging(-0.3), 6));
}

}  // namespace

// The context says which backend it is, and the one CTest asked for is the one that drew: the
// first of the plan over this machine's own EGL devices (render/backend_choice.h). No GPU here:
// every device is Mesa's software one, so auto and egl take EGL surfaceless, on llvmpipe; the
// log line ends saying whether the renderer is software.
TEST(Renderer, TheContextNamesItsBackendAndWhetherItIsSoftware) {
  const std::string d = context().description();
  const char* b = std::getenv("VIBROBOX_TEST_BACKEND");
  const std::string asked = b ? b : "llvmpipe";
  EXPECT_NE(d.find("OpenGL "), std::string::npos) << d;
  const std::string kind = d.substr(d.rfind("; ") + 2);
  EXPECT_EQ(kind, d.find("llvmpipe") != std::string::npos ? "software renderer (llvmpipe)" : "GPU") << d;
  EXPECT_EQ(d.rfind(context().name() + " (", 0) == 0 || d.rfind(context().name() + ": ", 0) == 0, true) << d;
  if (asked == "osmesa") {
    EXPECT_EQ(context().platform(), render::Platform::Osmesa);
    EXPECT_EQ(d.rfind("OSMesa: OpenGL ", 0), 0u) << d;
    return;
  }
  std::vector<render::EglDeviceInfo> devices;
  try {
    devices = render::egl_devices();
  } catch (const std::exception& e) {
    EXPECT_EQ(context().platform(), render::Platform::Osmesa) << e.what();  // auto past a missing EGL
    return;
  }
  if (asked == "llvmpipe") {  // Mesa's software device, whatever GPUs the machine has
    EXPECT_EQ(d.rfind("EGL device ", 0), 0u) << d;
    EXPECT_NE(d.find("[Mesa's software device]"), std::string::npos) << d;
    EXPECT_EQ(kind, "software renderer (llvmpipe)") << d;
    EXPECT_TRUE(context().fallback.empty()) << context().fallback;  // software asked: no fall back
    return;
  }
  const auto plan = render::backend_plan(asked == "egl" ? render::Backend::Egl : render::Backend::Auto, devices);
  EXPECT_EQ(context().platform(), plan.tries.at(0).platform) << d;
  if (plan.tries[0].platform == render::Platform::EglSurfaceless) {
    EXPECT_EQ(d.rfind("EGL surfaceless (", 0), 0u) << d;
    // Where surfaceless draws in software (this machine), auto says it fell back, and why.
    if (kind != "GPU") EXPECT_NE(context().fallback.find("EGL surfaceless renders with llvmpipe"), std::string::npos);
  } else {
    EXPECT_EQ(d.rfind("EGL device " + std::to_string(plan.tries[0].device) + " of ", 0), 0u) << d;
    EXPECT_EQ(kind, "GPU") << d;
    EXPECT_TRUE(context().fallback.empty()) << context().fallback;
  }
}
