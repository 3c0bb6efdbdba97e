// An off-screen OpenGL context behind a small interface: the drawing code asks only for the GL
// functions. Two backends, each opened at run time: EGL (a GPU through the device platform, or
// Mesa's surfaceless llvmpipe) and OSMesa (Mesa's llvmpipe; gone from Mesa 25.1 on).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/backend_choice.h"
#include "render/gl_functions.h"

namespace render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual const GlFunctions& gl() const = 0;
  // The backend and what drives it, and whether that is a GPU: "EGL surfaceless (Mesa Project):
  // OpenGL 4.5 ..., llvmpipe (LLVM ...); software renderer (llvmpipe)", "EGL device 0 of 1
  // [NVIDIA, NVIDIA H100 80GB HBM3] (NVIDIA): OpenGL 4.6.0 ..., NVIDIA H100 ...; GPU".
  virtual std::string description() const = 0;
  virtual Platform platform() const = 0;
  int max_samples() const;
  int max_size() const;  // largest renderbuffer side
};

// Each throws RenderError saying what is missing and the package to install.
std::unique_ptr<GlContext> make_osmesa_context();
// What EGL says of each of its devices (EGL_EXT_device_enumeration), software ones included.
std::vector<EglDeviceInfo> egl_devices();
// Device `index` of egl_devices(); refused when its GL renderer is a software rasteriser.
std::unique_ptr<GlContext> make_egl_device_context(int index);
std::unique_ptr<GlContext> make_egl_surfaceless_context();  // Mesa's surfaceless platform

// The backend asked for, tried in the order of backend_plan over egl_devices(): auto tries each
// GPU through EGL, then EGL surfaceless, then OSMesa; egl the two EGL platforms. Throws
// RenderError naming every try and why it failed.
std::unique_ptr<GlContext> make_context(Backend backend = Backend::Auto);

}  // namespace render
