// An off-screen OpenGL context behind a small interface: the drawing code asks only for the GL
// functions. OSMesa (Mesa's llvmpipe, no display, no GPU) is the backend we ship; an EGL
// (surfaceless or device) backend would implement the same interface.
#pragma once

#include <memory>
#include <string>

#include "render/gl_functions.h"

namespace render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual const GlFunctions& gl() const = 0;
  virtual std::string description() const = 0;  // version and renderer strings
  int max_samples() const;
  int max_size() const;  // largest renderbuffer side
};

// The OSMesa backend (core profile 3.3 or later). Throws RenderError with the package to install
// when OSMesa is missing or cannot make a core context.
std::unique_ptr<GlContext> make_osmesa_context();

// The default backend.
inline std::unique_ptr<GlContext> make_context() { return make_osmesa_context(); }

}  // namespace render
