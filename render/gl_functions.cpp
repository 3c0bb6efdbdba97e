#include "render/gl_functions.h"

#include <cstdio>

namespace render {

void GlFunctions::load(void* (*getproc)(const char*)) {
#define VIBROBOX_LOAD(type, name)                                                    \
  name = reinterpret_cast<type>(getproc("gl" #name));                                \
  if (!name) throw RenderError("the OpenGL context lacks gl" #name);
  VIBROBOX_GL_FUNCTIONS(VIBROBOX_LOAD)
#undef VIBROBOX_LOAD
}

void GlFunctions::check(const std::string& what) const {
  const GLenum e = GetError();
  if (e == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", e);
  throw RenderError(what + ": OpenGL error " + code);
}

}  // namespace render
