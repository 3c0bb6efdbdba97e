#include "render/gl_context.h"

#include <functional>
#include <utility>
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
  using Maker = std::unique_ptr<GlContext> (*)();
  std::vector<Maker> tries;
  if (backend != Backend::Osmesa) tries = {make_egl_device_context, make_egl_surfaceless_context};
  if (backend != Backend::Egl) tries.push_back(make_osmesa_context);
  std::string errors;
  for (Maker make : tries) {
    try {
      return make();
    } catch (const RenderError& e) {
      errors += std::string(errors.empty() ? "" : "; ") + e.what();
    }
  }
  const char* asked = backend == Backend::Egl ? "render.backend = \"egl\"" :
                      backend == Backend::Osmesa ? "render.backend = \"osmesa\"" : "no OpenGL backend";
  throw RenderError(std::string(asked) + " cannot start: " + errors);
}

}  // namespace render
