#include "render/gl_context.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace render {
namespace {

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

const char* asked_text(Backend b) {
  switch (b) {
    case Backend::Egl: return "render.backend = \"egl\"";
    case Backend::Llvmpipe: return "render.backend = \"llvmpipe\"";
    case Backend::Osmesa: return "render.backend = \"osmesa\"";
    default: return "no OpenGL backend";
  }
}

// Whether a glvnd EGL vendor file in the folders glvnd reads names NVIDIA's library.
bool nvidia_egl_vendor() {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  if (const char* f = std::getenv("__EGL_VENDOR_LIBRARY_FILENAMES")) {
    std::stringstream s(f);
    for (std::string p; std::getline(s, p, ':');) files.emplace_back(p);
  }
  const char* dirs = std::getenv("__EGL_VENDOR_LIBRARY_DIRS");
  std::stringstream s(dirs ? dirs : "/etc/glvnd/egl_vendor.d:/usr/share/glvnd/egl_vendor.d");
  std::error_code ec;
  for (std::string d; std::getline(s, d, ':');)
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) files.push_back(it->path());
  for (const fs::path& p : files) {
    std::ifstream in(p);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("nvidia") != std::string::npos) return true;
  }
  return false;
}

// The device's DRM node asked for, from the scene or else from VIBROBOX_EGL_DEVICE.
DeviceRequest device_asked(const DeviceRequest& scene) {
  if (scene.asked()) return scene;
  const char* env = std::getenv("VIBROBOX_EGL_DEVICE");
  if (!env || !*env) return scene;
  const auto r = parse_device_request(env);
  if (!r)
    throw RenderError(std::string("VIBROBOX_EGL_DEVICE=") + env +
                      ": expected a device index (0, 1, ...) or a DRM node (/dev/dri/renderD128)");
  return *r;
}

}  // namespace

int GlContext::max_samples() const {
  GLint n = 0;
  gl().GetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

int GlContext::max_size() const {
  GLint n = 0;
  gl().GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &n);
  return n;
}

std::unique_ptr<GlContext> start_plan(Backend asked, const BackendPlan& plan, const StartTry& start,
                                      const std::string& advice) {
  std::vector<std::string> errors = plan.skipped;
  for (const BackendTry& t : plan.tries) {
    try {
      std::unique_ptr<GlContext> c = start(t);
      const std::string soft = software_rasterizer(c->renderer());
      if (t.gpu_only && !soft.empty()) {
        errors.push_back(c->name() + ": renders with " + soft + ", in software: not a GPU");
        continue;
      }
      if (asked == Backend::Auto && !soft.empty()) {
        errors.push_back(c->name() + " renders with " + soft);
        c->fallback = join(errors);
      }
      return c;
    } catch (const RenderError& e) {
      if (std::find(errors.begin(), errors.end(), e.what()) == errors.end()) errors.push_back(e.what());
    }
  }
  if (errors.empty()) errors.push_back("nothing to try");
  throw RenderError(std::string(asked_text(asked)) + " cannot start: " + join(errors) +
                    (asked == Backend::Egl ? ". " + advice : ""));
}

GpuFacts gpu_facts() {
  namespace fs = std::filesystem;
  GpuFacts f;
  std::error_code ec;
  f.nvidia_device = fs::exists("/dev/nvidiactl", ec) || fs::exists("/dev/nvidia0", ec);
  f.nvidia_egl_vendor = nvidia_egl_vendor();
  if (const char* caps = std::getenv("NVIDIA_DRIVER_CAPABILITIES")) f.driver_capabilities = caps;
  f.in_container = fs::exists("/.dockerenv", ec) || fs::exists("/run/.containerenv", ec) ||
                   std::getenv("NVIDIA_VISIBLE_DEVICES");
  for (fs::directory_iterator it("/dev/dri", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string p = it->path().string();
    if (it->path().filename().string().rfind("renderD", 0) != 0) continue;
    f.render_nodes.push_back(p);
    if (access(p.c_str(), R_OK | W_OK) != 0) f.unreadable_nodes.push_back(p);
  }
  return f;
}

std::unique_ptr<GlContext> make_context(Backend backend, const DeviceRequest& device) {
  std::vector<EglDeviceInfo> devices;
  std::string list_error;
  if (backend != Backend::Osmesa) {
    try {
      devices = egl_devices();
    } catch (const RenderError& e) {
      list_error = e.what();
    }
  }
  BackendPlan plan = backend_plan(backend, devices, device_asked(device), first_cuda_index(std::getenv("CUDA_VISIBLE_DEVICES")));
  if (!list_error.empty()) plan.skipped.insert(plan.skipped.begin(), list_error);
  const StartTry start = [](const BackendTry& t) {
    if (t.platform == Platform::EglDevice) return make_egl_device_context(t.device);
    if (t.platform == Platform::EglSurfaceless) return make_egl_surfaceless_context();
    return make_osmesa_context();
  };
  return start_plan(backend, plan, start, backend == Backend::Egl ? gpu_advice(gpu_facts()) : "");
}

void log_context(const GlContext& c) {
  if (!c.fallback.empty()) std::fprintf(stderr, "vibrobox: rendering in software, no GPU: %s\n", c.fallback.c_str());
  std::fprintf(stderr, "vibrobox: rendering with %s\n", c.description().c_str());
}

}  // namespace render
