// The OSMesa backend. libOSMesa is opened at run time, so that a machine without it gets a clear
// message (and the package name) instead of a loader failure, and nothing needs a display.
// glcorearb.h first (through gl_context.h): osmesa.h pulls in GL/gl.h, whose guards would
// otherwise hide glcorearb's GL 1.x typedefs.
#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vector>

namespace render {
namespace {

using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyFn = void (*)(OSMesaContext);
using GetProcFn = void* (*)(const char*);

GetProcFn g_getproc = nullptr;

void* get_proc(const char* name) { return g_getproc(name); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) lib_ = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib_)
      throw RenderError("OSMesa is not installed (Debian: apt-get install libosmesa6); it renders "
                        "images without a display or GPU");
    auto create = reinterpret_cast<CreateFn>(dlsym(lib_, "OSMesaCreateContextAttribs"));
    auto make_current = reinterpret_cast<MakeCurrentFn>(dlsym(lib_, "OSMesaMakeCurrent"));
    destroy_ = reinterpret_cast<DestroyFn>(dlsym(lib_, "OSMesaDestroyContext"));
    g_getproc = reinterpret_cast<GetProcFn>(dlsym(lib_, "OSMesaGetProcAddress"));
    if (!create || !make_current || !destroy_ || !g_getproc)
      throw RenderError("this libOSMesa lacks OSMesaCreateContextAttribs (need Mesa 11 or later)");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = create(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
    // We draw into framebuffer objects; the default buffer is a single pixel.
    if (!make_current(ctx_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("OSMesa could not make its context current");
    gl_.load(get_proc);
  }
  ~OsmesaContext() override {
    if (ctx_) destroy_(ctx_);
    // The library stays loaded: Mesa does not support being unloaded and reloaded.
  }
  const GlFunctions& gl() const override { return gl_; }
  std::string description() const override {
    return std::string(reinterpret_cast<const char*>(gl_.GetString(GL_VERSION))) + ", " +
           reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
  }

 private:
  void* lib_ = nullptr;
  OSMesaContext ctx_ = nullptr;
  DestroyFn destroy_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
  GlFunctions gl_;
};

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

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace render
