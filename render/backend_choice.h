// Which OpenGL backend draws, decided from what EGL says of its devices, without EGL: pure
// functions, so that a test can hand them a faked list of devices (GPUs with their CUDA indices,
// Mesa's software device) and see which backend and device each request takes, and what the
// error says when none starts. gl_context.cpp asks EGL and follows the plan.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace render {

// Which backend draws: auto (a GPU through EGL, else software: EGL surfaceless, then OSMesa), egl
// (a GPU through EGL, or an error), llvmpipe (Mesa's software device through EGL) or osmesa.
enum class Backend { Auto, Egl, Llvmpipe, Osmesa };

// What eglQueryDeviceStringEXT says of a device: its extensions and, where the driver offers
// them (EGL_EXT_device_query_name, EGL_EXT_device_drm, EGL_EXT_device_drm_render_node,
// EGL_NV_device_cuda), its vendor, renderer, DRM files and CUDA index (-1: none).
struct EglDeviceInfo {
  std::string extensions, vendor, renderer, drm_file, render_node;
  int cuda = -1;
};

// The software rasteriser a renderer string names ("llvmpipe", "softpipe", "swrast"), or "".
std::string software_rasterizer(const std::string& renderer);

// Mesa's software device (EGL_MESA_device_software), or any device whose renderer is a software
// rasteriser: never a GPU.
bool is_software_device(const EglDeviceInfo& device);

// How a device is named in the log: its vendor, renderer and DRM node where EGL gives them
// ("NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/renderD128"), "Mesa's software device", else "no
// name given". The render node is named where there is one, else the card.
std::string device_name(const EglDeviceInfo& device);

// A device asked for (render.device, VIBROBOX_EGL_DEVICE): its index in EGL's list, or a DRM
// node (/dev/dri/renderD128 or /dev/dri/card1). Nothing asked: the default order (below).
struct DeviceRequest {
  int index = -1;
  std::string node;
  bool asked() const { return index >= 0 || !node.empty(); }
  bool operator==(const DeviceRequest&) const = default;
};
// "2" -> index 2, "/dev/dri/renderD129" -> that node; nullopt for anything else.
std::optional<DeviceRequest> parse_device_request(const std::string& text);
std::string request_text(const DeviceRequest& r);  // "2", "/dev/dri/renderD129"

// The first entry of CUDA_VISIBLE_DEVICES when it is a CUDA index ("2,3" -> 2), else -1 (unset,
// empty, a GPU UUID, a MIG name).
int first_cuda_index(const char* cuda_visible_devices);

enum class Platform { EglDevice, EglSurfaceless, Osmesa };

// One backend to try: a platform and, for EglDevice, the device's index in the list; gpu_only:
// a context there that renders in software is refused (egl asked).
struct BackendTry {
  Platform platform;
  int device = -1;
  bool gpu_only = false;
  bool operator==(const BackendTry&) const = default;
};

// The tries, in order, and the reasons the GPUs a request passes over are passed over.
struct BackendPlan {
  std::vector<BackendTry> tries;
  std::vector<std::string> skipped;  // "EGL device 0 of 1 [Mesa's software device]: not a GPU"
};

// The plan for the backend asked. auto and egl: the GPUs (never a software device), the one
// whose CUDA index is `cuda` first (Slurm's binding), then EGL surfaceless (refused in software
// for egl); auto then OSMesa. A device asked: that device only, and for auto then software
// (llvmpipe, OSMesa). llvmpipe: Mesa's software device; osmesa: OSMesa.
BackendPlan backend_plan(Backend asked, const std::vector<EglDeviceInfo>& devices, const DeviceRequest& request = {},
                         int cuda = -1);

// The log's words for what drew: "EGL device 1 of 2 [NVIDIA, NVIDIA H100 80GB HBM3,
// /dev/dri/renderD128]", "EGL surfaceless", "OSMesa".
std::string platform_name(Platform platform, int device = -1, int devices = 0, const std::string& name = "");

// The end of the log line: "software renderer (llvmpipe)" when the GL renderer is a software
// rasteriser, else "GPU".
std::string renderer_kind(const std::string& gl_renderer);

// What the machine shows of its GPUs, for the advice when none starts (gpu_advice).
struct GpuFacts {
  bool nvidia_device = false;        // /dev/nvidia0 or /dev/nvidiactl exists
  bool nvidia_egl_vendor = false;    // a glvnd EGL vendor file names libEGL_nvidia
  std::string driver_capabilities;   // NVIDIA_DRIVER_CAPABILITIES, "" when unset
  bool in_container = false;         // /.dockerenv, /run/.containerenv or NVIDIA_VISIBLE_DEVICES
  std::vector<std::string> render_nodes, unreadable_nodes;  // /dev/dri/renderD*, and those not rw
};
// What to install or set, for the case the facts show (NVIDIA's, Mesa's), else both.
std::string gpu_advice(const GpuFacts& facts);

}  // namespace render
