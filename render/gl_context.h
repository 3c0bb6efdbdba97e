// An off-screen OpenGL context behind a small interface: the drawing code asks only for the GL
// functions. Two backends, each opened at run time: EGL (a GPU through the device platform, Mesa's
// software device, or Mesa's surfaceless platform) and OSMesa (Mesa's llvmpipe; gone from Mesa
// 25.1 on).
#pragma once

#include <functional>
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
  // [NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/renderD128] (NVIDIA): OpenGL 4.6.0 ..., NVIDIA H100
  // ...; GPU".
  virtual std::string description() const = 0;
  virtual Platform platform() const = 0;
  virtual std::string name() const = 0;      // the platform in the log's words (platform_name)
  virtual std::string renderer() const = 0;  // GL_RENDERER
  // Makes it the thread's current context (the renderer does, before it draws: two contexts may
  // live in one thread). Throws RenderError when the driver refuses.
  virtual void make_current() const = 0;
  int max_samples() const;
  int max_size() const;  // largest renderbuffer side
  // Why auto draws in software, where it does: the GPUs it passed over and why ("" otherwise).
  std::string fallback;
};

// Each throws RenderError saying what is missing and the package to install.
std::unique_ptr<GlContext> make_osmesa_context();
// What EGL says of each of its devices (EGL_EXT_device_enumeration), software ones included.
std::vector<EglDeviceInfo> egl_devices();
std::unique_ptr<GlContext> make_egl_device_context(int index);  // device `index` of egl_devices()
std::unique_ptr<GlContext> make_egl_surfaceless_context();      // Mesa's surfaceless platform

// Follows a plan: each try started in turn (start throws RenderError when one cannot), a
// gpu_only try refused when it renders in software; the first that holds is returned, with, for
// auto in software, its fallback. None: one RenderError naming every try and why, and for egl
// the advice (gpu_advice).
using StartTry = std::function<std::unique_ptr<GlContext>(const BackendTry&)>;
std::unique_ptr<GlContext> start_plan(Backend asked, const BackendPlan& plan, const StartTry& start,
                                      const std::string& advice);

// What this machine shows of its GPUs (/dev/nvidia*, /dev/dri/renderD*, glvnd's vendor files,
// NVIDIA_DRIVER_CAPABILITIES).
GpuFacts gpu_facts();

// The backend asked for, over egl_devices(): the device asked (render.device, else
// VIBROBOX_EGL_DEVICE), else the one CUDA_VISIBLE_DEVICES binds first; see backend_plan.
std::unique_ptr<GlContext> make_context(Backend backend = Backend::Auto, const DeviceRequest& device = {});

// The log's lines for a context, on stderr: "vibrobox: rendering in software, no GPU: ..." where
// auto fell back, and "vibrobox: rendering with ...".
void log_context(const GlContext& context);

}  // namespace render
