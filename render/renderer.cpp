#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include "render/occlusion.h"
#include "render/overlay.h"
#include "render/shader.h"
#include "render/shaders.h"

namespace render {

struct Renderer::Gpu {
  GLuint sphere = 0, sphere_marked = 0, line = 0;  // programs (sphere_marked: MARKING defined)
  GLuint sphere_vao = 0, quad = 0, instances = 0;
  GLuint line_vao = 0, lines = 0;
  GLuint fbo_ms = 0, color_ms = 0, depth_ms = 0;  // multisampled target
  GLuint fbo = 0, color = 0, depth = 0;           // single-sample (resolve) target
  int width = 0, height = 0, samples = 0;
  std::vector<float> instance_data, line_data, depth_key, cover;  // cover: the occlusion's
  std::vector<uint32_t> order;
};

namespace {

constexpr float kRadius = 0.5f;

GLint uniform(const GlFunctions& gl, GLuint program, const char* name) {
  return gl.GetUniformLocation(program, name);
}

// Rendering upside down (y flipped in clip space) makes glReadPixels return rows top-down.
void set_camera(const GlFunctions& gl, GLuint program, const Camera& cam) {
  Eigen::Matrix4f flip = Eigen::Matrix4f::Identity();
  flip(1, 1) = -1.0f;
  const Eigen::Matrix4f projection = flip * cam.projection;
  gl.UniformMatrix4fv(uniform(gl, program, "view"), 1, GL_FALSE, cam.view.data());
  gl.UniformMatrix4fv(uniform(gl, program, "projection"), 1, GL_FALSE, projection.data());
}

// A ball's colour from its velocity v and, for the spin maps, its angular velocity w.
Rgb ball_color(const Style& style, const Eigen::Vector3d& v, const Eigen::Vector3d* w) {
  if (style.color_by == ColorBy::Vz) return diverging(v.z() / style.color_range);
  if (style.color_by == ColorBy::Speed) return sequential(v.norm() / style.color_range);
  if (style.color_by == ColorBy::Spin && w) return sequential(w->norm() / style.color_range);
  if (style.color_by == ColorBy::SpinX && w) return diverging(w->x() / style.color_range);
  return style.uniform;
}

// Floats per ball in the instance buffer: centre, colour, orientation (x, y, z, w).
constexpr int kInstanceFloats = 10;

// The smallest ball, in pixels across, that gets its marking.
constexpr double kMarkingPixels = 9.0;

// A shader's source with `#define name` after its #version line.
std::string with_define(const char* source, const char* name) {
  std::string s = source;
  const size_t eol = s.find('\n');
  return s.insert(eol == std::string::npos ? s.size() : eol + 1, std::string("#define ") + name + "\n");
}

// The 12 edges of the cell where it is now.
void cell_edges(const CellView& c, std::vector<float>& out) {
  const double z0 = c.wall_offset, z1 = c.wall_offset + c.box.z();
  const double x[2] = {0.0, c.box.x()}, y[2] = {0.0, c.box.y()}, z[2] = {z0, z1};
  auto add = [&](double ax, double ay, double az, double bx, double by, double bz) {
    for (double v : {ax, ay, az, bx, by, bz}) out.push_back(static_cast<float>(v));
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      add(x[i], y[j], z[0], x[i], y[j], z[1]);  // along z
      add(x[i], y[0], z[j], x[i], y[1], z[j]);  // along y
      add(x[0], y[i], z[j], x[1], y[i], z[j]);  // along x
    }
}

}  // namespace

Renderer::Renderer(GlContext& context) : context_(context), gpu_(std::make_unique<Gpu>()) {
  context_.make_current();  // another context of this thread may have been current
  const GlFunctions& gl = context_.gl();
  gpu_->sphere = build_program(gl, shaders::sphere_vert, shaders::sphere_frag, "sphere");
  gpu_->sphere_marked = build_program(gl, with_define(shaders::sphere_vert, "MARKING").c_str(),
                                      with_define(shaders::sphere_frag, "MARKING").c_str(), "sphere (marked)");
  gpu_->line = build_program(gl, shaders::line_vert, shaders::line_frag, "line");
  // The impostor quad, then one (centre, colour, orientation) record per ball.
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  gl.GenVertexArrays(1, &gpu_->sphere_vao);
  gl.BindVertexArray(gpu_->sphere_vao);
  gl.GenBuffers(1, &gpu_->quad);
  gl.BindBuffer(GL_ARRAY_BUFFER, gpu_->quad);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl.GenBuffers(1, &gpu_->instances);
  gl.BindBuffer(GL_ARRAY_BUFFER, gpu_->instances);
  for (GLuint a : {1u, 2u, 3u}) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribPointer(a, a == 3 ? 4 : 3, GL_FLOAT, GL_FALSE, kInstanceFloats * sizeof(float),
                           reinterpret_cast<void*>((a - 1) * 3 * sizeof(float)));
    gl.VertexAttribDivisor(a, 1);
  }
  gl.GenVertexArrays(1, &gpu_->line_vao);
  gl.BindVertexArray(gpu_->line_vao);
  gl.GenBuffers(1, &gpu_->lines);
  gl.BindBuffer(GL_ARRAY_BUFFER, gpu_->lines);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl.BindVertexArray(0);
  gl.check("setting up the renderer");
}

Renderer::~Renderer() {
  context_.make_current();
  const GlFunctions& gl = context_.gl();
  gl.DeleteProgram(gpu_->sphere);
  gl.DeleteProgram(gpu_->sphere_marked);
  gl.DeleteProgram(gpu_->line);
  GLuint buffers[] = {gpu_->quad, gpu_->instances, gpu_->lines};
  gl.DeleteBuffers(3, buffers);
  GLuint vaos[] = {gpu_->sphere_vao, gpu_->line_vao};
  gl.DeleteVertexArrays(2, vaos);
  GLuint fbos[] = {gpu_->fbo_ms, gpu_->fbo};
  gl.DeleteFramebuffers(2, fbos);
  GLuint rbs[] = {gpu_->color_ms, gpu_->depth_ms, gpu_->color, gpu_->depth};
  gl.DeleteRenderbuffers(4, rbs);
}

void Renderer::ensure_targets(int width, int height, int samples) {
  Gpu& g = *gpu_;
  if (g.width == width && g.height == height && g.samples == samples) return;
  const GlFunctions& gl = context_.gl();
  auto make = [&](GLuint& fbo, GLuint& color, GLuint& depth, int n) {
    if (!fbo) {
      gl.GenFramebuffers(1, &fbo);
      gl.GenRenderbuffers(1, &color);
      gl.GenRenderbuffers(1, &depth);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH_COMPONENT24, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                        " framebuffer with " + std::to_string(n) + " samples");
  };
  make(g.fbo, g.color, g.depth, 0);
  if (samples > 1) make(g.fbo_ms, g.color_ms, g.depth_ms, samples);
  g.width = width, g.height = height, g.samples = samples;
  gl.check("making the framebuffers");
}

// The balls of order that can show, in their order: those hidden behind nearer ones left out.
void Renderer::cull_hidden_balls(const CellView& c, const Camera& cam, const Viewport& vp, std::vector<uint32_t>& order) {
  std::vector<BallOnScreen> on_screen(c.positions.size());
  const Eigen::Matrix4d view = cam.view.cast<double>();
  for (size_t k = 0; k < c.positions.size(); ++k) {
    const Eigen::Vector2d px = project(cam, c.positions[k], vp.w, vp.h);
    on_screen[k] = {px.x(), px.y(), (view * c.positions[k].homogeneous()).z()};
  }
  const std::vector<uint8_t> hidden = hidden_balls(on_screen, kRadius / cam.pixel_size, kRadius, vp.w, vp.h, gpu_->cover);
  const size_t before = order.size();
  std::erase_if(order, [&](uint32_t k) { return hidden[k] != 0; });
  culled_ += before - order.size();
}

void Renderer::draw_cell(const Picture& p, int i) {
  const GlFunctions& gl = context_.gl();
  Gpu& g = *gpu_;
  const CellView& c = p.cells[i];
  const Viewport vp = cell_viewport(p, i);
  gl.Viewport(vp.x, vp.y, vp.w, vp.h);  // the picture is drawn upside down: rows from the top
  const Camera cam = cell_camera(p, i);
  // The cell's edges.
  g.line_data.clear();
  cell_edges(c, g.line_data);
  gl.UseProgram(g.line);
  set_camera(gl, g.line, cam);
  gl.Uniform4f(uniform(gl, g.line, "color"), 0.25f, 0.25f, 0.28f, 1.0f);
  gl.BindVertexArray(g.line_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.lines);
  gl.BufferData(GL_ARRAY_BUFFER, g.line_data.size() * sizeof(float), g.line_data.data(), GL_STREAM_DRAW);
  gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(g.line_data.size() / 3));
  // The balls; without multisampling, drawn back to front so that their antialiased edges blend
  // over what lies behind.
  const size_t n = c.positions.size();
  g.order.resize(n);
  for (size_t k = 0; k < n; ++k) g.order[k] = static_cast<uint32_t>(k);
  if (g.samples <= 1) {
    const Eigen::Vector4f row = cam.view.row(2);
    g.depth_key.resize(n);
    for (size_t k = 0; k < n; ++k)
      g.depth_key[k] = row.x() * float(c.positions[k].x()) + row.y() * float(c.positions[k].y()) +
                       row.z() * float(c.positions[k].z());
    std::sort(g.order.begin(), g.order.end(), [&](uint32_t a, uint32_t b) {
      return g.depth_key[a] < g.depth_key[b] || (g.depth_key[a] == g.depth_key[b] && a < b);
    });
    if (cam.ortho && p.cull_hidden) cull_hidden_balls(c, cam, vp, g.order);
  }
  const size_t drawn = g.order.size();
  g.instance_data.resize(kInstanceFloats * drawn);
  // The marking where it can be seen: balls at least kMarkingPixels wide (a thumbnail's 5-pixel
  // balls would only turn grey with it); perspective views keep it.
  const bool visible = !cam.ortho || 2.0 * kRadius / cam.pixel_size >= kMarkingPixels;
  const bool marked = p.style.marking && c.orientations.size() == n && visible;
  for (size_t m = 0; m < drawn; ++m) {
    const size_t k = g.order[m];
    const Eigen::Vector3d* w = k < c.angular_velocities.size() ? &c.angular_velocities[k] : nullptr;
    const Rgb col = k < c.velocities.size() ? ball_color(p.style, c.velocities[k], w) : p.style.uniform;
    float* d = &g.instance_data[kInstanceFloats * m];
    for (int a = 0; a < 3; ++a) d[a] = static_cast<float>(c.positions[k][a]), d[3 + a] = col[a];
    const Eigen::Quaterniond q = marked ? c.orientations[k] : Eigen::Quaterniond::Identity();
    d[6] = static_cast<float>(q.x()), d[7] = static_cast<float>(q.y());
    d[8] = static_cast<float>(q.z()), d[9] = static_cast<float>(q.w());
  }
  // Rough balls with their marking: the program that paints it; the others never pay for it.
  const GLuint program = marked ? g.sphere_marked : g.sphere;
  gl.UseProgram(program);
  set_camera(gl, program, cam);
  gl.Uniform1f(uniform(gl, program, "radius"), kRadius);
  gl.Uniform1i(uniform(gl, program, "ortho"), cam.ortho ? 1 : 0);
  gl.Uniform1i(uniform(gl, program, "lighting"), p.style.lighting ? 1 : 0);
  gl.Uniform1f(uniform(gl, program, "pixel_size"), static_cast<float>(cam.pixel_size));
  gl.BindVertexArray(g.sphere_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.instances);
  gl.BufferData(GL_ARRAY_BUFFER, g.instance_data.size() * sizeof(float), g.instance_data.data(), GL_STREAM_DRAW);
  gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(drawn));
}

Image Renderer::render(const Picture& p) {
  context_.make_current();
  const GlFunctions& gl = context_.gl();
  if (p.width < 1 || p.height < 1 || p.width > context_.max_size() || p.height > context_.max_size())
    throw RenderError("image size " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                      " is beyond this OpenGL's limit of " + std::to_string(context_.max_size()));
  const int samples = std::clamp(p.samples, 1, std::max(1, context_.max_samples()));
  ensure_targets(p.width, p.height, samples);
  Gpu& g = *gpu_;
  gl.BindFramebuffer(GL_FRAMEBUFFER, samples > 1 ? g.fbo_ms : g.fbo);
  gl.Viewport(0, 0, p.width, p.height);
  gl.ClearColor(p.style.background[0], p.style.background[1], p.style.background[2], 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  // No dithering: on by default in GL, and a GPU may dither 8-bit targets where llvmpipe does not.
  gl.Disable(GL_DITHER);
  // Edge coverage: as a sample mask with multisampling, else blended (alpha kept at 1).
  if (samples > 1) {
    gl.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  } else {
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }
  culled_ = 0;
  for (int i = 0; i < static_cast<int>(p.cells.size()); ++i) draw_cell(p, i);
  gl.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  gl.Disable(GL_BLEND);
  if (samples > 1) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo_ms);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fbo);
    gl.BlitFramebuffer(0, 0, p.width, p.height, 0, 0, p.width, p.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
  Image img;
  img.width = p.width, img.height = p.height;
  img.rgba.resize(static_cast<size_t>(p.width) * p.height * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, p.width, p.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  gl.check("rendering");
  draw_overlays(img, p);
  return img;
}

}  // namespace render
