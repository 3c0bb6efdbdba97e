// cairo surfaces and contexts behind RAII, each created with its status checked (as h5::Handle
// is for HDF5): a failed allocation or file becomes a RenderError naming what was being made.
#pragma once

#include <cairo.h>

#include <memory>
#include <string>

#include "render/render_error.h"

namespace render {

// Throws RenderError("what: cairo's message") unless status is success.
inline void check_cairo(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) throw RenderError(what + ": " + cairo_status_to_string(status));
}

class CairoSurface {
 public:
  // Takes ownership; checks the surface's status (cairo returns an error surface, never null).
  CairoSurface(cairo_surface_t* s, const std::string& what) : s_(s, cairo_surface_destroy) {
    check_cairo(cairo_surface_status(s), what);
  }
  static CairoSurface image(cairo_format_t format, int width, int height) {
    return {cairo_image_surface_create(format, width, height), "cairo image surface"};
  }
  cairo_surface_t* get() const { return s_.get(); }
  // Flushes, checks, and gives the pixels of an image surface.
  const unsigned char* data() const {
    cairo_surface_flush(get());
    check_cairo(cairo_surface_status(get()), "cairo image surface");
    return cairo_image_surface_get_data(get());
  }
  int stride() const { return cairo_image_surface_get_stride(get()); }
  // Finishes a file surface (PDF, SVG): the file is complete, or this throws.
  void finish(const std::string& what) {
    cairo_surface_finish(get());
    check_cairo(cairo_surface_status(get()), what);
  }

 private:
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> s_;
};

class CairoContext {
 public:
  explicit CairoContext(const CairoSurface& surface) : cr_(cairo_create(surface.get()), cairo_destroy) {
    check_cairo(cairo_status(get()), "cairo context");
  }
  cairo_t* get() const { return cr_.get(); }
  // After drawing: a context that failed on the way (out of memory, a bad matrix) throws.
  void check(const std::string& what) const { check_cairo(cairo_status(get()), what); }

 private:
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr_;
};

}  // namespace render
