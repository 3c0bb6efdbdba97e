// The OpenGL 3.3+ core entry points the renderer uses, loaded through the context's
// GetProcAddress, so that no GL library is linked and any backend (OSMesa, EGL) can provide them.
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "render/render_error.h"

namespace render {

#define VIBROBOX_GL_FUNCTIONS(X)                                                              \
  X(PFNGLGETSTRINGPROC, GetString)                                                            \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                        \
  X(PFNGLGETERRORPROC, GetError)                                                              \
  X(PFNGLENABLEPROC, Enable)                                                                  \
  X(PFNGLDISABLEPROC, Disable)                                                                \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                            \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                                            \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                                            \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                            \
  X(PFNGLVIEWPORTPROC, Viewport)                                                              \
  X(PFNGLSCISSORPROC, Scissor)                                                                \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                                          \
  X(PFNGLCLEARPROC, Clear)                                                                    \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                                          \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                        \
  X(PFNGLFINISHPROC, Finish)                                                                  \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                          \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                                        \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                                \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                          \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                                          \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                    \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                                          \
  X(PFNGLBUFFERDATAPROC, BufferData)                                                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                                \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                        \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                                        \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                      \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                      \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                    \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                        \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                              \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                                      \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                    \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                      \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                        \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                      \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                            \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                    \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                          \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                          \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                              \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                            \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                                            \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                                            \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                                            \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                                \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                          \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                                \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                  \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                              \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                        \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                              \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)                  \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlFunctions {
#define VIBROBOX_DECLARE(type, name) type name = nullptr;
  VIBROBOX_GL_FUNCTIONS(VIBROBOX_DECLARE)
#undef VIBROBOX_DECLARE

  // Fills every pointer through getproc("glName"); throws RenderError naming a missing one.
  void load(void* (*getproc)(const char*));
  // Throws RenderError("what: GL error 0x...") if the GL reported an error since the last check.
  void check(const std::string& what) const;
};

}  // namespace render
