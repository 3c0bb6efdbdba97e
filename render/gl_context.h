// An off-screen OpenGL context behind a small interface: the drawing code asks only for the GL
// functions. Two backends, each opened at run time: EGL (a GPU through the device platform, or
// Mesa's surfaceless llvmpipe) and OSMesa (Mesa's llvmpipe; gone from Mesa 25.1 on).
#pragma once

#include <memory>
#include <string>

#include "render/gl_functions.h"

namespace render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual const GlFunctions& gl() const = 0;
  // The backend and what drives it: "EGL surfaceless (Mesa Project): OpenGL 4.5 ..., llvmpipe ...".
  virtual std::string description() const = 0;
  int max_samples() const;
  int max_size() const;  // largest renderbuffer side
};

// Which backend draws: auto (a GPU through EGL, else EGL surfaceless, else OSMesa), or one forced.
enum class Backend { Auto, Egl, Osmesa };

// Each throws RenderError saying what is missing and the package to install.
std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_device_context();       // a GPU, never Mesa's software device
std::unique_ptr<GlContext> make_egl_surfaceless_context();  // Mesa's surfaceless platform

// The backend asked for: auto tries a GPU through EGL, then EGL surfaceless, then OSMesa; egl tries
// the two EGL platforms. Throws RenderError naming every try and why it failed.
std::unique_ptr<GlContext> make_context(Backend backend = Backend::Auto);

}  // namespace render
