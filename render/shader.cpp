#include "render/shader.h"

#include <vector>

namespace render {
namespace {

GLuint compile(const GlFunctions& gl, GLenum kind, const char* source, const std::string& name) {
  const GLuint s = gl.CreateShader(kind);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    gl.GetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(len + 1, '\0');
    gl.GetShaderInfoLog(s, len, nullptr, log.data());
    gl.DeleteShader(s);
    throw RenderError("shader " + name + " does not compile: " + log.data());
  }
  return s;
}

}  // namespace

GLuint build_program(const GlFunctions& gl, const char* vertex, const char* fragment,
                     const std::string& name) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex, name + ".vert");
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment, name + ".frag");
  const GLuint p = gl.CreateProgram();
  gl.AttachShader(p, vs);
  gl.AttachShader(p, fs);
  gl.LinkProgram(p);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    gl.GetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(len + 1, '\0');
    gl.GetProgramInfoLog(p, len, nullptr, log.data());
    gl.DeleteProgram(p);
    throw RenderError("program " + name + " does not link: " + log.data());
  }
  return p;
}

}  // namespace render
