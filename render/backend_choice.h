// Which OpenGL backend draws, decided from what EGL says of its devices, without EGL: pure
// functions, so that a test can hand them a faked list of devices (a GPU, Mesa's software
// device) and see which backend auto takes. gl_context.cpp asks EGL and follows the plan.
#pragma once

#include <string>
#include <vector>

namespace render {

// Which backend draws: auto (a GPU through EGL, else EGL surfaceless, else OSMesa), or one forced.
enum class Backend { Auto, Egl, Osmesa };

// What eglQueryDeviceStringEXT says of a device: its extensions and, where the driver offers
// them (EGL_EXT_device_query_name, EGL_EXT_device_drm), its vendor, renderer and DRM file.
struct EglDeviceInfo {
  std::string extensions, vendor, renderer, drm_file;
};

// The software rasteriser a renderer string names ("llvmpipe", "softpipe", "swrast"), or "".
std::string software_rasterizer(const std::string& renderer);

// Mesa's software device (EGL_MESA_device_software), or any device whose renderer is a software
// rasteriser: never a GPU.
bool is_software_device(const EglDeviceInfo& device);

// How a device is named in the log: its vendor and renderer and DRM file where EGL gives them
// ("NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/renderD128"), else "no name given".
std::string device_name(const EglDeviceInfo& device);

enum class Platform { EglDevice, EglSurfaceless, Osmesa };

// One backend to try: a platform and, for EglDevice, the device's index in the list.
struct BackendTry {
  Platform platform;
  int device = -1;
  bool operator==(const BackendTry&) const = default;
};

// The tries, in order, for the backend asked: auto and egl try every device that is a GPU
// (never a software one), then EGL surfaceless; auto and osmesa then OSMesa.
std::vector<BackendTry> backend_plan(Backend asked, const std::vector<EglDeviceInfo>& devices);

// The log's words for what drew: "EGL device 1 of 2 [NVIDIA, NVIDIA H100 80GB HBM3]", "EGL
// surfaceless", "OSMesa".
std::string platform_name(Platform platform, int device = -1, int devices = 0, const std::string& name = "");

// The end of the log line: "software renderer (llvmpipe)" when the GL renderer is a software
// rasteriser, else "GPU".
std::string renderer_kind(const std::string& gl_renderer);

}  // namespace render
