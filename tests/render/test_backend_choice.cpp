// Which backend and which device draw, told apart (README, "Rendering backends"), on faked lists
// of EGL devices and faked contexts, without a GPU: auto and egl take a hardware device and never
// Mesa's software one; the device CUDA_VISIBLE_DEVICES binds first comes first; render.device
// picks one by index or DRM node; egl never falls back to software, and its error names each try
// and what to install; auto's fall back says why. (test_renderer.cpp checks this machine's own
// context against the plan over its devices.)
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/backend_choice.h"
#include "render/gl_context.h"
#include "render/render_error.h"

namespace {

using render::Backend;
using render::BackendTry;
using render::DeviceRequest;
using render::EglDeviceInfo;
using render::Platform;

// What Mesa 22 says of its software device (this machine's only one): no name, no DRM file.
const EglDeviceInfo kMesaSoftware = {"EGL_MESA_device_software EGL_EXT_device_drm_render_node", "", "", "", "", -1};
// What NVIDIA's driver says of two GPUs, CUDA 0 and 1.
EglDeviceInfo nvidia(int cuda, int node) {
  return {"EGL_NV_device_cuda EGL_EXT_device_drm EGL_EXT_device_drm_render_node EGL_EXT_device_query_name",
          "NVIDIA", "NVIDIA H100 80GB HBM3", "/dev/dri/card" + std::to_string(node + 1),
          "/dev/dri/renderD" + std::to_string(128 + node), cuda};
}
const EglDeviceInfo kNvidia = nvidia(0, 0);

std::vector<BackendTry> tries(Backend b, const std::vector<EglDeviceInfo>& d, const DeviceRequest& r = {}, int cuda = -1) {
  return render::backend_plan(b, d, r, cuda).tries;
}

TEST(BackendChoice, AutoTakesTheHardwareDeviceNeverMesasSoftwareOne) {
  const std::vector<EglDeviceInfo> devices = {kMesaSoftware, kNvidia};
  const std::vector<BackendTry> autos = {{Platform::EglDevice, 1, true}, {Platform::EglSurfaceless}, {Platform::Osmesa}};
  EXPECT_EQ(tries(Backend::Auto, devices), autos);
  const std::vector<BackendTry> egl = {{Platform::EglDevice, 1, true}, {Platform::EglSurfaceless, -1, true}};
  EXPECT_EQ(tries(Backend::Egl, devices), egl);
  EXPECT_EQ(tries(Backend::Osmesa, devices), (std::vector<BackendTry>{{Platform::Osmesa}}));
  // llvmpipe: Mesa's software device, never the GPU.
  EXPECT_EQ(tries(Backend::Llvmpipe, devices), (std::vector<BackendTry>{{Platform::EglDevice, 0}}));
  // Listed the other way round, the GPU is device 0.
  EXPECT_EQ(tries(Backend::Auto, {kNvidia, kMesaSoftware}).at(0), (BackendTry{Platform::EglDevice, 0, true}));
  // The software device passed over is said.
  EXPECT_EQ(render::backend_plan(Backend::Auto, devices).skipped,
            std::vector<std::string>{"EGL device 0 of 2 [Mesa's software device]: not a GPU"});
}

TEST(BackendChoice, WithOnlySoftwareDevicesAutoTakesEglSurfacelessAndEglRefusesSoftware) {
  const std::vector<BackendTry> autos = {{Platform::EglSurfaceless}, {Platform::Osmesa}};
  EXPECT_EQ(tries(Backend::Auto, {kMesaSoftware}), autos);
  EXPECT_EQ(tries(Backend::Auto, {kMesaSoftware, kMesaSoftware}), autos);
  EXPECT_EQ(tries(Backend::Auto, {}), autos);  // no device listed at all
  // egl: surfaceless only if it gives a GPU (a Mesa hardware driver), never OSMesa.
  EXPECT_EQ(tries(Backend::Egl, {kMesaSoftware}), (std::vector<BackendTry>{{Platform::EglSurfaceless, -1, true}}));
  // A device without Mesa's extension whose renderer is a software rasteriser is no GPU either.
  for (const char* renderer : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "swrast", "Software Rasterizer"}) {
    const EglDeviceInfo d = {"EGL_EXT_device_query_name", "Mesa", renderer, "", "", -1};
    EXPECT_TRUE(render::is_software_device(d)) << renderer;
    EXPECT_EQ(tries(Backend::Egl, {d}).at(0).platform, Platform::EglSurfaceless) << renderer;
  }
  EXPECT_FALSE(render::is_software_device(kNvidia));
  // llvmpipe with no software device listed: nothing to try, and why.
  const auto none = render::backend_plan(Backend::Llvmpipe, {kNvidia});
  EXPECT_TRUE(none.tries.empty());
  EXPECT_EQ(none.skipped.at(0),
            "EGL lists no Mesa software device (devices: 0 [NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/renderD128])");
}

TEST(BackendChoice, TheGpuCudaVisibleDevicesBindsComesFirst) {
  // EGL lists the GPUs 0, 1, 2 with CUDA indices 2, 0, 1 (EGL's order need not be CUDA's).
  const std::vector<EglDeviceInfo> devices = {nvidia(2, 0), nvidia(0, 1), kMesaSoftware, nvidia(1, 2)};
  auto first = [&](const char* cvd) {
    return tries(Backend::Egl, devices, {}, render::first_cuda_index(cvd)).at(0).device;
  };
  EXPECT_EQ(first("0"), 1);
  EXPECT_EQ(first("1,2"), 3);
  EXPECT_EQ(first("2"), 0);
  EXPECT_EQ(first(nullptr), 0);  // unset: EGL's order
  EXPECT_EQ(first("7"), 0);      // no such CUDA index listed: EGL's order
  // The others follow in EGL's order, and the software device is never among them.
  const std::vector<BackendTry> egl = {{Platform::EglDevice, 3, true}, {Platform::EglDevice, 0, true},
                                       {Platform::EglDevice, 1, true}, {Platform::EglSurfaceless, -1, true}};
  EXPECT_EQ(tries(Backend::Egl, devices, {}, 1), egl);
  EXPECT_EQ(render::first_cuda_index("3,1"), 3);
  EXPECT_EQ(render::first_cuda_index(""), -1);
  EXPECT_EQ(render::first_cuda_index("GPU-8f6c1e2a-0000-1111-2222-333344445555"), -1);  // a UUID: not mapped
  EXPECT_EQ(render::first_cuda_index("MIG-GPU-1/0/0"), -1);
}

TEST(BackendChoice, ADeviceAskedByIndexOrNodeIsTheOnlyGpuTried) {
  const std::vector<EglDeviceInfo> devices = {nvidia(0, 0), nvidia(1, 1), kMesaSoftware};
  const DeviceRequest by_index = *render::parse_device_request("1");
  const DeviceRequest by_node = *render::parse_device_request("/dev/dri/renderD128");
  const DeviceRequest by_card = *render::parse_device_request("/dev/dri/card2");
  EXPECT_EQ(by_index, (DeviceRequest{1, ""}));
  EXPECT_EQ(tries(Backend::Egl, devices, by_index), (std::vector<BackendTry>{{Platform::EglDevice, 1, true}}));
  EXPECT_EQ(tries(Backend::Egl, devices, by_node), (std::vector<BackendTry>{{Platform::EglDevice, 0, true}}));
  EXPECT_EQ(tries(Backend::Egl, devices, by_card), (std::vector<BackendTry>{{Platform::EglDevice, 1, true}}));
  // The asked device wins over CUDA_VISIBLE_DEVICES.
  EXPECT_EQ(tries(Backend::Egl, devices, by_node, 1).at(0).device, 0);
  // auto: then software, on Mesa's software device (surfaceless could take another GPU).
  const std::vector<BackendTry> autos = {{Platform::EglDevice, 1, true}, {Platform::EglDevice, 2}, {Platform::Osmesa}};
  EXPECT_EQ(tries(Backend::Auto, devices, by_index), autos);
  // Not listed, or not a GPU: nothing for egl, and why, naming the devices there are.
  const auto missing = render::backend_plan(Backend::Egl, devices, *render::parse_device_request("/dev/dri/renderD140"));
  EXPECT_TRUE(missing.tries.empty());
  EXPECT_EQ(missing.skipped.at(0).rfind("render.device = /dev/dri/renderD140: EGL lists no such device (devices: 0 [NVIDIA, "
                                        "NVIDIA H100 80GB HBM3, /dev/dri/renderD128], 1 [",
                                        0),
            0u)
      << missing.skipped.at(0);
  EXPECT_NE(missing.skipped.at(0).find("2 [Mesa's software device])"), std::string::npos);
  const auto soft = render::backend_plan(Backend::Egl, devices, {2, ""});
  EXPECT_TRUE(soft.tries.empty());
  EXPECT_EQ(soft.skipped.at(0), "EGL device 2 of 3 [Mesa's software device]: asked, but not a GPU");
  EXPECT_TRUE(tries(Backend::Egl, devices, {3, ""}).empty());
  // What parses: an index or a /dev/dri node, nothing else.
  for (const char* bad : {"", "-1", "gpu0", "/dev/nvidia0", "1.5", "/dev/dri/"})
    EXPECT_FALSE(render::parse_device_request(bad).has_value()) << bad;
  EXPECT_EQ(render::request_text(by_node), "/dev/dri/renderD128");
  EXPECT_EQ(render::request_text(by_index), "1");
}

TEST(BackendChoice, TheLogNamesThePlatformTheDeviceItsDrmNodeAndWhetherTheRendererIsSoftware) {
  EXPECT_EQ(render::platform_name(Platform::EglDevice, 1, 2, render::device_name(kNvidia)),
            "EGL device 1 of 2 [NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/renderD128]");
  EglDeviceInfo card_only = kNvidia;
  card_only.render_node.clear();
  EXPECT_EQ(render::device_name(card_only), "NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/card1");
  EXPECT_EQ(render::device_name(kMesaSoftware), "Mesa's software device");
  EXPECT_EQ(render::device_name({"EGL_EXT_device_drm", "", "", "", "", -1}), "no name given");
  EXPECT_EQ(render::platform_name(Platform::EglSurfaceless), "EGL surfaceless");
  EXPECT_EQ(render::platform_name(Platform::Osmesa), "OSMesa");
  EXPECT_EQ(render::renderer_kind("llvmpipe (LLVM 15.0.6, 256 bits)"), "software renderer (llvmpipe)");
  EXPECT_EQ(render::renderer_kind("softpipe"), "software renderer (softpipe)");
  EXPECT_EQ(render::renderer_kind("NVIDIA H100 80GB HBM3/PCIe/SSE2"), "GPU");
}

// A context that starts nothing: its name and GL renderer, as a faked device would give them.
class FakeContext final : public render::GlContext {
 public:
  FakeContext(std::string name, std::string renderer) : name_(std::move(name)), renderer_(std::move(renderer)) {}
  const render::GlFunctions& gl() const override { return gl_; }
  std::string description() const override { return name_ + ": " + renderer_; }
  Platform platform() const override { return Platform::EglDevice; }
  std::string name() const override { return name_; }
  std::string renderer() const override { return renderer_; }
  void make_current() const override {}

 private:
  std::string name_, renderer_;
  render::GlFunctions gl_;
};

// Starts each try as the faked machine would: renderers by try, or a failure to initialise.
struct FakeMachine {
  std::map<int, std::string> device_renderer;  // device index -> GL renderer; absent: fails
  std::string surfaceless = "llvmpipe (LLVM 15.0.6, 256 bits)";
  bool osmesa = true;
  std::vector<BackendTry> started;
  render::StartTry start() {
    return [this](const BackendTry& t) -> std::unique_ptr<render::GlContext> {
      started.push_back(t);
      if (t.platform == Platform::EglDevice) {
        const std::string name = "EGL device " + std::to_string(t.device);
        if (!device_renderer.count(t.device)) throw render::RenderError(name + ": no display (0x3001)");
        return std::make_unique<FakeContext>(name, device_renderer[t.device]);
      }
      if (t.platform == Platform::EglSurfaceless) return std::make_unique<FakeContext>("EGL surfaceless", surfaceless);
      if (!osmesa) throw render::RenderError("OSMesa: cannot open libOSMesa.so.8 (Debian: apt-get install libosmesa6)");
      return std::make_unique<FakeContext>("OSMesa", "llvmpipe (LLVM 15.0.6, 256 bits)");
    };
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const render::RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(BackendChoice, EglWithNoGpuIsOneErrorNamingEachTryAndWhatToInstall) {
  FakeMachine m;  // Mesa's software device only, surfaceless on llvmpipe
  const auto plan = render::backend_plan(Backend::Egl, {kMesaSoftware});
  const std::string e = error_of([&] { render::start_plan(Backend::Egl, plan, m.start(), "ADVICE"); });
  EXPECT_EQ(e, "render.backend = \"egl\" cannot start: EGL device 0 of 1 [Mesa's software device]: not a GPU; "
               "EGL surfaceless: renders with llvmpipe, in software: not a GPU. ADVICE");
  EXPECT_EQ(m.started, plan.tries);  // surfaceless was tried, OSMesa never
  // No device listed at all, no surfaceless either.
  const render::StartTry none = [](const BackendTry&) -> std::unique_ptr<render::GlContext> {
    throw render::RenderError("EGL surfaceless: this libEGL has no EGL_MESA_platform_surfaceless (Debian: libegl-mesa0)");
  };
  EXPECT_EQ(error_of([&] { render::start_plan(Backend::Egl, render::backend_plan(Backend::Egl, {}), none, "ADVICE"); }),
            "render.backend = \"egl\" cannot start: EGL surfaceless: this libEGL has no EGL_MESA_platform_surfaceless "
            "(Debian: libegl-mesa0). ADVICE");
}

TEST(BackendChoice, ADeviceThatFailsToInitialiseIsPassedForTheNextAndNamedWhenNoneStarts) {
  const std::vector<EglDeviceInfo> devices = {nvidia(0, 0), nvidia(1, 1)};
  FakeMachine m;
  m.device_renderer[1] = "NVIDIA H100 80GB HBM3/PCIe/SSE2";  // device 0 fails
  auto c = render::start_plan(Backend::Egl, render::backend_plan(Backend::Egl, devices), m.start(), "");
  EXPECT_EQ(c->name(), "EGL device 1");
  EXPECT_TRUE(c->fallback.empty());  // a GPU drew: nothing to say
  // egl, both failing: each named, then the advice.
  FakeMachine broken;
  broken.surfaceless = "llvmpipe (LLVM 15.0.6, 256 bits)";
  const std::string e =
      error_of([&] { render::start_plan(Backend::Egl, render::backend_plan(Backend::Egl, devices), broken.start(), "ADVICE"); });
  EXPECT_EQ(e, "render.backend = \"egl\" cannot start: EGL device 0: no display (0x3001); EGL device 1: no display "
               "(0x3001); EGL surfaceless: renders with llvmpipe, in software: not a GPU. ADVICE");
  // A device whose context renders in software is refused under egl, whatever it was listed as.
  FakeMachine soft;
  soft.device_renderer[0] = "llvmpipe (LLVM 15.0.6, 256 bits)";
  soft.surfaceless = "AMD Radeon Pro W6800 (radeonsi, navi21, LLVM 15.0.6, DRM 3.49)";
  auto s = render::start_plan(Backend::Egl, render::backend_plan(Backend::Egl, {nvidia(0, 0)}), soft.start(), "");
  EXPECT_EQ(s->name(), "EGL surfaceless");  // a Mesa GPU through surfaceless is a GPU
}

TEST(BackendChoice, AutoFallsBackToSoftwareSayingWhy) {
  FakeMachine m;  // the GPU fails to initialise; surfaceless is llvmpipe
  auto c = render::start_plan(Backend::Auto, render::backend_plan(Backend::Auto, {kMesaSoftware, kNvidia}), m.start(), "");
  EXPECT_EQ(c->name(), "EGL surfaceless");
  EXPECT_EQ(c->fallback, "EGL device 0 of 2 [Mesa's software device]: not a GPU; EGL device 1: no display (0x3001); "
                         "EGL surfaceless renders with llvmpipe");
  // Software asked: no fall back to tell.
  FakeMachine l;
  l.device_renderer[0] = "llvmpipe";
  auto soft = render::start_plan(Backend::Llvmpipe, render::backend_plan(Backend::Llvmpipe, {kMesaSoftware}), l.start(), "");
  EXPECT_TRUE(soft->fallback.empty());
  // Nothing starts under auto: the error names the tries, without the GPU advice.
  FakeMachine dead;
  dead.osmesa = false;
  const render::StartTry fails = [](const BackendTry& t) -> std::unique_ptr<render::GlContext> {
    throw render::RenderError(t.platform == Platform::Osmesa ? "OSMesa: cannot open libOSMesa.so.8" : "EGL: cannot open libEGL.so.1");
  };
  EXPECT_EQ(error_of([&] { render::start_plan(Backend::Auto, render::backend_plan(Backend::Auto, {}), fails, "ADVICE"); }),
            "no OpenGL backend cannot start: EGL: cannot open libEGL.so.1; OSMesa: cannot open libOSMesa.so.8");
}

TEST(BackendChoice, TheAdviceNamesWhatThisMachinesCaseNeeds) {
  render::GpuFacts none;  // no GPU at all
  EXPECT_NE(render::gpu_advice(none).find("No GPU on this machine"), std::string::npos);
  render::GpuFacts container;  // an NVIDIA GPU in a container started without graphics
  container.nvidia_device = true, container.in_container = true, container.driver_capabilities = "compute,utility";
  const std::string c = render::gpu_advice(container);
  EXPECT_NE(c.find("NVIDIA_DRIVER_CAPABILITIES=compute,utility gives the container no OpenGL"), std::string::npos) << c;
  EXPECT_NE(c.find("10_nvidia.json"), std::string::npos) << c;  // no vendor file either
  container.driver_capabilities = "all", container.nvidia_egl_vendor = true;
  EXPECT_EQ(render::gpu_advice(container).find("NVIDIA_DRIVER_CAPABILITIES"), std::string::npos);
  render::GpuFacts mesa;  // an AMD GPU this user may not open
  mesa.render_nodes = {"/dev/dri/renderD128"}, mesa.unreadable_nodes = {"/dev/dri/renderD128"};
  EXPECT_NE(render::gpu_advice(mesa).find("No read-write access to /dev/dri/renderD128: add the user to its group"),
            std::string::npos);
  for (const render::GpuFacts& f : {none, container, mesa})
    EXPECT_NE(render::gpu_advice(f).find("render.backend = \"auto\" or \"llvmpipe\""), std::string::npos);
}

}  // namespace
