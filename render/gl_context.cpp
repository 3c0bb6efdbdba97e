#include "render/gl_context.h"

#include <vector>

namespace render {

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

std::unique_ptr<GlContext> make_context(Backend backend) {
  std::string errors;
  auto failed = [&](const std::string& why) { errors += std::string(errors.empty() ? "" : "; ") + why; };
  std::vector<EglDeviceInfo> devices;
  if (backend != Backend::Osmesa) {
    try {
      devices = egl_devices();
    } catch (const RenderError& e) {
      failed(e.what());
    }
  }
  const std::vector<BackendTry> plan = backend_plan(backend, devices);
  if (backend != Backend::Osmesa && (plan.empty() || plan[0].platform != Platform::EglDevice) && !devices.empty())
    failed("EGL device: no GPU (only Mesa's software device)");
  for (const BackendTry& t : plan) {
    try {
      if (t.platform == Platform::EglDevice) return make_egl_device_context(t.device);
      if (t.platform == Platform::EglSurfaceless) return make_egl_surfaceless_context();
      return make_osmesa_context();
    } catch (const RenderError& e) {
      failed(e.what());
    }
  }
  const char* asked = backend == Backend::Egl ? "render.backend = \"egl\"" :
                      backend == Backend::Osmesa ? "render.backend = \"osmesa\"" : "no OpenGL backend";
  throw RenderError(std::string(asked) + " cannot start: " + errors);
}

}  // namespace render
