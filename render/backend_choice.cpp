#include "render/backend_choice.h"

#include <algorithm>
#include <cctype>

namespace render {
namespace {

// Whether a space-separated extension list names ext.
bool has_word(const std::string& list, const std::string& ext) {
  return (" " + list + " ").find(" " + ext + " ") != std::string::npos;
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() < 9 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The device a request names, or -1.
int requested_device(const std::vector<EglDeviceInfo>& devices, const DeviceRequest& r) {
  for (size_t i = 0; i < devices.size(); ++i)
    if (r.index == static_cast<int>(i) || (!r.node.empty() && (r.node == devices[i].drm_file || r.node == devices[i].render_node)))
      return static_cast<int>(i);
  return -1;
}

// "0 [NVIDIA, ..., /dev/dri/renderD128], 1 [Mesa's software device]", or "none".
std::string device_list(const std::vector<EglDeviceInfo>& devices) {
  std::string out;
  for (size_t i = 0; i < devices.size(); ++i)
    out += (i ? ", " : "") + std::to_string(i) + " [" + device_name(devices[i]) + "]";
  return out.empty() ? "none" : out;
}

std::string device_label(const std::vector<EglDeviceInfo>& devices, int i) {
  return platform_name(Platform::EglDevice, i, static_cast<int>(devices.size()), device_name(devices[i]));
}

// The first device that is Mesa's software device (llvmpipe through EGL), or -1.
int software_device(const std::vector<EglDeviceInfo>& devices) {
  for (size_t i = 0; i < devices.size(); ++i)
    if (has_word(devices[i].extensions, "EGL_MESA_device_software")) return static_cast<int>(i);
  return -1;
}

// The software tries after the GPUs of auto: Mesa's software device where the GPU was asked by
// name (EGL surfaceless could take another GPU), else EGL surfaceless; then OSMesa.
void add_software(BackendPlan& plan, const std::vector<EglDeviceInfo>& devices, bool device_asked) {
  const int soft = software_device(devices);
  if (!device_asked) plan.tries.push_back({Platform::EglSurfaceless});
  else if (soft >= 0) plan.tries.push_back({Platform::EglDevice, soft});
  plan.tries.push_back({Platform::Osmesa});
}

}  // namespace

std::string software_rasterizer(const std::string& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (renderer.find(name) != std::string::npos) return name;
  return renderer.find("Software Rasterizer") != std::string::npos ? "swrast" : "";  // Mesa's classic one
}

bool is_software_device(const EglDeviceInfo& d) {
  if (has_word(d.extensions, "EGL_MESA_device_software")) return true;
  return !software_rasterizer(d.renderer).empty();
}

std::string device_name(const EglDeviceInfo& d) {
  std::string out;
  const std::string& node = d.render_node.empty() ? d.drm_file : d.render_node;
  for (const std::string* part : {&d.vendor, &d.renderer, &node})
    if (!part->empty()) out += (out.empty() ? "" : ", ") + *part;
  if (out.empty() && has_word(d.extensions, "EGL_MESA_device_software")) return "Mesa's software device";
  return out.empty() ? "no name given" : out;
}

std::optional<DeviceRequest> parse_device_request(const std::string& text) {
  if (all_digits(text)) return DeviceRequest{std::stoi(text), ""};
  if (text.rfind("/dev/dri/", 0) == 0 && text.size() > 9) return DeviceRequest{-1, text};
  return std::nullopt;
}

std::string request_text(const DeviceRequest& r) { return r.node.empty() ? std::to_string(r.index) : r.node; }

int first_cuda_index(const char* cuda_visible_devices) {
  if (!cuda_visible_devices) return -1;
  const std::string s(cuda_visible_devices);
  const std::string first = s.substr(0, s.find(','));
  return all_digits(first) ? std::stoi(first) : -1;
}

BackendPlan backend_plan(Backend asked, const std::vector<EglDeviceInfo>& devices, const DeviceRequest& request,
                         int cuda) {
  BackendPlan plan;
  if (asked == Backend::Osmesa) return plan.tries.push_back({Platform::Osmesa}), plan;
  if (asked == Backend::Llvmpipe) {
    const int soft = software_device(devices);
    if (soft >= 0) plan.tries.push_back({Platform::EglDevice, soft});
    else plan.skipped.push_back("EGL lists no Mesa software device (devices: " + device_list(devices) + ")");
    return plan;
  }
  // The GPUs the request allows, in the order they are tried.
  std::vector<int> gpus;
  if (request.asked()) {
    const int k = requested_device(devices, request);
    if (k < 0) plan.skipped.push_back("render.device = " + request_text(request) + ": EGL lists no such device (devices: " +
                                      device_list(devices) + ")");
    else if (is_software_device(devices[k])) plan.skipped.push_back(device_label(devices, k) + ": asked, but not a GPU");
    else gpus.push_back(k);
  } else {
    for (size_t i = 0; i < devices.size(); ++i) {
      if (!is_software_device(devices[i])) gpus.push_back(static_cast<int>(i));
      else plan.skipped.push_back(device_label(devices, static_cast<int>(i)) + ": not a GPU");
    }
    // The device CUDA_VISIBLE_DEVICES binds first, the others after it in EGL's order.
    std::stable_partition(gpus.begin(), gpus.end(), [&](int i) { return cuda >= 0 && devices[i].cuda == cuda; });
  }
  for (int i : gpus) plan.tries.push_back({Platform::EglDevice, i, true});
  if (asked == Backend::Egl) {
    if (!request.asked()) plan.tries.push_back({Platform::EglSurfaceless, -1, true});
    return plan;
  }
  add_software(plan, devices, request.asked());
  return plan;
}

std::string platform_name(Platform platform, int device, int devices, const std::string& name) {
  if (platform == Platform::Osmesa) return "OSMesa";
  if (platform == Platform::EglSurfaceless) return "EGL surfaceless";
  return "EGL device " + std::to_string(device) + " of " + std::to_string(devices) + " [" + name + "]";
}

std::string renderer_kind(const std::string& gl_renderer) {
  const std::string soft = software_rasterizer(gl_renderer);
  return soft.empty() ? "GPU" : "software renderer (" + soft + ")";
}

std::string gpu_advice(const GpuFacts& f) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  const bool graphics = f.driver_capabilities.find("graphics") != std::string::npos ||
                        f.driver_capabilities.find("all") != std::string::npos;
  if (f.nvidia_device && f.in_container && !graphics)
    add("NVIDIA_DRIVER_CAPABILITIES=" + (f.driver_capabilities.empty() ? std::string("(unset)") : f.driver_capabilities) +
        " gives the container no OpenGL: start it with NVIDIA_DRIVER_CAPABILITIES=graphics,compute,utility (or all)");
  if (f.nvidia_device && !f.nvidia_egl_vendor)
    add("an NVIDIA GPU without NVIDIA's EGL: install the driver's libEGL_nvidia.so.0 and its vendor file "
        "/usr/share/glvnd/egl_vendor.d/10_nvidia.json (Debian: libegl-nvidia0)");
  for (const std::string& node : f.unreadable_nodes)
    add("no read-write access to " + node + ": add the user to its group (render or video)");
  if (!f.nvidia_device && f.render_nodes.empty())
    add("no GPU on this machine (no /dev/nvidia*, no /dev/dri/renderD*). For NVIDIA: the driver with libegl-nvidia0, "
        "and NVIDIA_DRIVER_CAPABILITIES=graphics in a container; for AMD and Intel: libegl-mesa0 libgl1-mesa-dri "
        "and access to /dev/dri/renderD*");
  else if (out.empty())
    add("for NVIDIA: libegl-nvidia0 and its vendor file in /usr/share/glvnd/egl_vendor.d; for AMD and Intel: "
        "libegl-mesa0 libgl1-mesa-dri");
  out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out + ". To draw in software instead: render.backend = \"auto\" or \"llvmpipe\"";
}

}  // namespace render
