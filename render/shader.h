// Compiling and linking GLSL programs; a compile or link failure becomes a RenderError with the
// driver's log.
#pragma once

#include <string>

#include "render/gl_functions.h"

namespace render {

GLuint build_program(const GlFunctions& gl, const char* vertex, const char* fragment,
                     const std::string& name);

}  // namespace render
