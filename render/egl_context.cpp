// The EGL backend: no display, no window, a core-profile context made current without a surface
// (the renderer draws into framebuffer objects). libEGL is opened at run time, as libOSMesa is, so
// that one binary runs where either exists; the few EGL names used are declared here, so that the
// build needs no EGL headers. Two platforms: a GPU through EGL_EXT_platform_device (how NVIDIA and
// other drivers render headless), and Mesa's EGL_MESA_platform_surfaceless (llvmpipe).
#include <dlfcn.h>
#include <link.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace render {
namespace {

// EGL 1.5 types and constants (Khronos egl.h, eglext.h).
using EGLDisplay = void*;
using EGLConfig = void*;
using EGLContext = void*;
using EGLSurface = void*;
using EGLDeviceEXT = void*;
using EGLint = int32_t;
using EGLBoolean = unsigned;
using EGLenum = unsigned;
using EGLAttrib = intptr_t;
constexpr EGLint kNone = 0x3038, kSurfaceType = 0x3033, kRenderableType = 0x3040, kOpenglBit = 0x0008,
                 kDontCare = -1, kVendor = 0x3053, kExtensions = 0x3055, kMajor = 0x3098, kMinor = 0x30FB,
                 kProfileMask = 0x30FD, kCoreProfileBit = 0x1, kRendererExt = 0x335F, kDrmDeviceFile = 0x3233,
                 kDrmRenderNodeFile = 0x3377, kCudaDevice = 0x323A;
constexpr EGLenum kOpenglApi = 0x30A2, kPlatformDevice = 0x313F, kPlatformSurfaceless = 0x31DD;

struct Egl {
  void* lib = nullptr;
  void* (*get_proc)(const char*) = nullptr;
  EGLint (*get_error)() = nullptr;
  const char* (*query_string)(EGLDisplay, EGLint) = nullptr;
  EGLBoolean (*initialize)(EGLDisplay, EGLint*, EGLint*) = nullptr;
  EGLBoolean (*terminate)(EGLDisplay) = nullptr;
  EGLBoolean (*bind_api)(EGLenum) = nullptr;
  EGLBoolean (*choose_config)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*) = nullptr;
  EGLContext (*create_context)(EGLDisplay, EGLConfig, EGLContext, const EGLint*) = nullptr;
  EGLBoolean (*destroy_context)(EGLDisplay, EGLContext) = nullptr;
  EGLBoolean (*make_current)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) = nullptr;
  EGLContext (*current_context)() = nullptr;
  EGLDisplay (*platform_display)(EGLenum, void*, const EGLint*) = nullptr;
  EGLBoolean (*query_devices)(EGLint, EGLDeviceEXT*, EGLint*) = nullptr;
  const char* (*device_string)(EGLDeviceEXT, EGLint) = nullptr;
  EGLBoolean (*device_attrib)(EGLDeviceEXT, EGLint, EGLAttrib*) = nullptr;
};

template <class F>
void bind(void* lib, F& f, const char* name) {
  f = reinterpret_cast<F>(dlsym(lib, name));
}

template <class F>
void extension(const Egl& egl, F& f, const char* name) {
  f = reinterpret_cast<F>(egl.get_proc(name));
}

// libEGL and its entry points, loaded once. Throws RenderError when it is missing.
const Egl& egl() {
  static const Egl e = [] {
    Egl e;
    const char* name = std::getenv("VIBROBOX_EGL_LIBRARY");  // another libEGL (README, "Rendering backends")
    e.lib = dlopen(name && *name ? name : "libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!e.lib)
      throw RenderError(std::string("EGL: cannot open ") + (name && *name ? name : "libEGL.so.1") +
                        " (Debian: apt-get install libegl1 libegl-mesa0)");
    bind(e.lib, e.get_proc, "eglGetProcAddress");
    bind(e.lib, e.get_error, "eglGetError");
    bind(e.lib, e.query_string, "eglQueryString");
    bind(e.lib, e.initialize, "eglInitialize");
    bind(e.lib, e.terminate, "eglTerminate");
    bind(e.lib, e.bind_api, "eglBindAPI");
    bind(e.lib, e.choose_config, "eglChooseConfig");
    bind(e.lib, e.create_context, "eglCreateContext");
    bind(e.lib, e.destroy_context, "eglDestroyContext");
    bind(e.lib, e.make_current, "eglMakeCurrent");
    bind(e.lib, e.current_context, "eglGetCurrentContext");
    if (!e.get_proc || !e.initialize || !e.create_context || !e.make_current || !e.choose_config || !e.current_context)
      throw RenderError("this libEGL lacks the EGL 1.4 entry points");
    extension(e, e.platform_display, "eglGetPlatformDisplayEXT");
    extension(e, e.query_devices, "eglQueryDevicesEXT");
    extension(e, e.device_string, "eglQueryDeviceStringEXT");
    extension(e, e.device_attrib, "eglQueryDeviceAttribEXT");
    if (!e.platform_display) throw RenderError("this libEGL has no EGL_EXT_platform_base");
    return e;
  }();
  return e;
}

std::string hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(code));
  return buf;
}

void* get_proc(const char* name) { return egl().get_proc(name); }

// Keeps every library loaded so far loaded for good (RTLD_NODELETE): Mesa's driver, which EGL
// loads for a display, is not made to be unloaded and loaded again, and memory it keeps until
// exit would otherwise be reported by the leak checker from an unloaded, unnamed module. The
// names are gathered first and opened after the walk: dlopen inside dl_iterate_phdr's callback
// would run under the loader's lock.
void pin_loaded_libraries() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && *info->dlpi_name) static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
        return 0;
      },
      &names);
  for (const std::string& n : names) dlopen(n.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

// EGL displays are shared: eglGetPlatformDisplay gives every context of one device the same
// display, and eglTerminate ends it for all. So each is initialised by its first live context
// and terminated by its last.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

bool acquire_display(EGLDisplay d, EGLint* major, EGLint* minor) {
  std::lock_guard<std::mutex> lock(display_mutex);
  if (display_users[d] == 0 && !egl().initialize(d, major, minor)) return display_users.erase(d), false;
  ++display_users[d];
  return true;
}

void release_display(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(display_mutex);
  if (--display_users[d] > 0) return;
  display_users.erase(d);
  egl().terminate(d);
}

// Whether a space-separated extension list names ext.
bool has_word(const char* list, const std::string& ext) {
  const std::string s = std::string(" ") + list + " ";
  return s.find(" " + ext + " ") != std::string::npos;
}

class EglContext final : public GlContext {
 public:
  // Initialises the display and makes a 3.3 core context current on it, without a surface.
  // platform: how the log names it ("EGL device 0 of 1 [...]", "EGL surfaceless").
  EglContext(EGLDisplay display, Platform kind, std::string platform)
      : display_(display), kind_(kind), platform_(std::move(platform)) {
    const Egl& e = egl();
    EGLint major = 0, minor = 0;
    if (!display_ || !acquire_display(display_, &major, &minor)) {
      display_ = nullptr;
      throw RenderError(platform_ + ": no display (" + hex(e.get_error()) + ")");
    }
    if (!e.bind_api(kOpenglApi)) fail("binds no desktop OpenGL");
    const EGLint config_attribs[] = {kSurfaceType, kDontCare, kRenderableType, kOpenglBit, kNone};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!e.choose_config(display_, config_attribs, &config, 1, &configs) || configs < 1)
      fail("has no OpenGL configuration");
    const EGLint context_attribs[] = {kMajor, 3, kMinor, 3, kProfileMask, kCoreProfileBit, kNone};
    context_ = e.create_context(display_, config, nullptr, context_attribs);
    if (!context_) fail("could not create an OpenGL 3.3 core context");
    if (!e.make_current(display_, nullptr, nullptr, context_)) fail("could not make its context current");
    gl_.load(get_proc);
    vendor_ = e.query_string(display_, kVendor) ? e.query_string(display_, kVendor) : "?";
    pin_loaded_libraries();
  }
  ~EglContext() override {
    const Egl& e = egl();
    if (context_) {
      // Released only where it is the current one: another live context may be.
      if (e.current_context() == context_) e.make_current(display_, nullptr, nullptr, nullptr);
      e.destroy_context(display_, context_);
    }
    // Terminated with its last context: the driver's threads (llvmpipe's) end here, not in a race
    // with the exit. Its library stays loaded (pinned); the next context initialises it again.
    if (display_) release_display(display_);
  }
  const GlFunctions& gl() const override { return gl_; }
  std::string description() const override {
    return platform_ + " (" + vendor_ + "): OpenGL " + reinterpret_cast<const char*>(gl_.GetString(GL_VERSION)) +
           ", " + renderer() + "; " + renderer_kind(renderer());
  }
  Platform platform() const override { return kind_; }
  std::string name() const override { return platform_; }
  void make_current() const override {
    if (egl().current_context() != context_ && !egl().make_current(display_, nullptr, nullptr, context_))
      throw RenderError(platform_ + " could not make its context current (" + hex(egl().get_error()) + ")");
  }
  std::string renderer() const override { return reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER)); }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const EGLint code = egl().get_error();
    if (context_) egl().destroy_context(display_, context_);
    release_display(display_);
    display_ = nullptr, context_ = nullptr;
    throw RenderError(platform_ + " " + what + " (" + hex(code) + ")");
  }

  EGLDisplay display_ = nullptr;
  EGLContext context_ = nullptr;
  Platform kind_;
  std::string platform_, vendor_;
  GlFunctions gl_;
};

// Every EGL device, software ones included.
std::vector<EGLDeviceEXT> all_devices() {
  const Egl& e = egl();
  if (!e.query_devices || !e.device_string)
    throw RenderError("EGL device: this libEGL has no EGL_EXT_device_enumeration");
  EGLDeviceEXT devices[32];
  EGLint n = 0;
  if (!e.query_devices(32, devices, &n)) throw RenderError("EGL device: the devices cannot be listed");
  return std::vector<EGLDeviceEXT>(devices, devices + n);
}

// A device string, "" where the device has none.
std::string device_string(EGLDeviceEXT device, EGLint name) {
  const char* s = egl().device_string(device, name);
  return s ? s : "";
}

}  // namespace

std::vector<EglDeviceInfo> egl_devices() {
  std::vector<EglDeviceInfo> out;
  for (EGLDeviceEXT d : all_devices()) {
    EglDeviceInfo info;
    info.extensions = device_string(d, kExtensions);
    // Asked only of devices that offer them (others answer EGL_BAD_PARAMETER).
    if (has_word(info.extensions.c_str(), "EGL_EXT_device_query_name"))
      info.vendor = device_string(d, kVendor), info.renderer = device_string(d, kRendererExt);
    if (has_word(info.extensions.c_str(), "EGL_EXT_device_drm")) info.drm_file = device_string(d, kDrmDeviceFile);
    if (has_word(info.extensions.c_str(), "EGL_EXT_device_drm_render_node"))
      info.render_node = device_string(d, kDrmRenderNodeFile);
    EGLAttrib cuda = -1;
    if (has_word(info.extensions.c_str(), "EGL_NV_device_cuda") && egl().device_attrib &&
        egl().device_attrib(d, kCudaDevice, &cuda))
      info.cuda = static_cast<int>(cuda);
    out.push_back(std::move(info));
  }
  return out;
}

std::unique_ptr<GlContext> make_egl_device_context(int index) {
  const std::vector<EGLDeviceEXT> devices = all_devices();
  if (index < 0 || index >= static_cast<int>(devices.size()))
    throw RenderError("EGL device " + std::to_string(index) + ": no such device");
  const std::string name = platform_name(Platform::EglDevice, index, static_cast<int>(devices.size()),
                                         device_name(egl_devices()[index]));
  return std::make_unique<EglContext>(egl().platform_display(kPlatformDevice, devices[index], nullptr),
                                      Platform::EglDevice, name);
}

std::unique_ptr<GlContext> make_egl_surfaceless_context() {
  const char* ext = egl().query_string(nullptr, kExtensions);
  if (!ext || !has_word(ext, "EGL_MESA_platform_surfaceless"))
    throw RenderError("EGL surfaceless: this libEGL has no EGL_MESA_platform_surfaceless (Debian: libegl-mesa0)");
  return std::make_unique<EglContext>(egl().platform_display(kPlatformSurfaceless, nullptr, nullptr),
                                      Platform::EglSurfaceless, "EGL surfaceless");
}

}  // namespace render
