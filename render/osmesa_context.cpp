// The OSMesa backend. libOSMesa is opened at run time, so that a machine without it gets a clear
// message (and the package name) instead of a loader failure, and nothing needs a display. The
// few OSMesa names used are declared here (from Mesa's GL/osmesa.h): the build needs no OSMesa
// headers.
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace render {
namespace {

using OSMesaContext = struct osmesa_context*;
constexpr int kFormat = 0x22, kDepthBits = 0x30, kStencilBits = 0x31, kAccumBits = 0x32, kProfile = 0x33,
              kCoreProfile = 0x34, kMajorVersion = 0x36, kMinorVersion = 0x37;

using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyFn = void (*)(OSMesaContext);
using GetProcFn = void* (*)(const char*);

GetProcFn g_getproc = nullptr;

void* get_proc(const char* name) { return g_getproc(name); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const char* name = std::getenv("VIBROBOX_OSMESA_LIBRARY");  // another libOSMesa (README)
    if (name && *name) {
      lib_ = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    } else {
      lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
      if (!lib_) lib_ = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    }
    if (!lib_)
      throw RenderError(std::string("OSMesa: cannot open ") + (name && *name ? name : "libOSMesa.so.8") +
                        " (Debian: apt-get install libosmesa6; Mesa 25.1 and later have none: use EGL)");
    auto create = reinterpret_cast<CreateFn>(dlsym(lib_, "OSMesaCreateContextAttribs"));
    make_current_ = reinterpret_cast<MakeCurrentFn>(dlsym(lib_, "OSMesaMakeCurrent"));
    destroy_ = reinterpret_cast<DestroyFn>(dlsym(lib_, "OSMesaDestroyContext"));
    g_getproc = reinterpret_cast<GetProcFn>(dlsym(lib_, "OSMesaGetProcAddress"));
    if (!create || !make_current_ || !destroy_ || !g_getproc)
      throw RenderError("this libOSMesa lacks OSMesaCreateContextAttribs (need Mesa 11 or later)");
    const int attribs[] = {kFormat,      GL_RGBA, kDepthBits,    0, kStencilBits,  0, kAccumBits, 0,
                           kProfile,     kCoreProfile, kMajorVersion, 3, kMinorVersion, 3, 0};
    ctx_ = create(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
    // We draw into framebuffer objects; the default buffer is a single pixel.
    make_current();
    gl_.load(get_proc);
  }
  ~OsmesaContext() override {
    if (ctx_) destroy_(ctx_);
    // The library stays loaded: Mesa does not support being unloaded and reloaded.
  }
  const GlFunctions& gl() const override { return gl_; }
  std::string description() const override {
    const std::string renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    return std::string("OSMesa: OpenGL ") + reinterpret_cast<const char*>(gl_.GetString(GL_VERSION)) + ", " +
           renderer + "; " + renderer_kind(renderer);
  }
  Platform platform() const override { return Platform::Osmesa; }
  std::string name() const override { return "OSMesa"; }
  void make_current() const override {
    if (!make_current_(ctx_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("OSMesa could not make its context current");
  }
  std::string renderer() const override { return reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER)); }

 private:
  void* lib_ = nullptr;
  OSMesaContext ctx_ = nullptr;
  DestroyFn destroy_ = nullptr;
  MakeCurrentFn make_current_ = nullptr;
  mutable std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
  GlFunctions gl_;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace render
