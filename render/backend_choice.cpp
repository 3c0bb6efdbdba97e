#include "render/backend_choice.h"

namespace render {
namespace {

// Whether a space-separated extension list names ext.
bool has_word(const std::string& list, const std::string& ext) {
  return (" " + list + " ").find(" " + ext + " ") != std::string::npos;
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
  for (const std::string* part : {&d.vendor, &d.renderer, &d.drm_file})
    if (!part->empty()) out += (out.empty() ? "" : ", ") + *part;
  return out.empty() ? "no name given" : out;
}

std::vector<BackendTry> backend_plan(Backend asked, const std::vector<EglDeviceInfo>& devices) {
  std::vector<BackendTry> plan;
  if (asked != Backend::Osmesa) {
    for (size_t i = 0; i < devices.size(); ++i)
      if (!is_software_device(devices[i])) plan.push_back({Platform::EglDevice, static_cast<int>(i)});
    plan.push_back({Platform::EglSurfaceless});
  }
  if (asked != Backend::Egl) plan.push_back({Platform::Osmesa});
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

}  // namespace render
