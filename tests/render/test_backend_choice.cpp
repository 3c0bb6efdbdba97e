// Which backend draws, told apart (README, "Rendering backends"): on faked lists of EGL devices,
// auto and egl take a hardware device and never Mesa's software one (which goes by its extension,
// or by a renderer named llvmpipe, softpipe or swrast); with only software devices, EGL
// surfaceless; the log line names the platform, the device and whether the renderer is software.
// (test_renderer.cpp checks this machine's own context against the plan over its devices.)
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/backend_choice.h"

namespace {

using render::Backend;
using render::BackendTry;
using render::EglDeviceInfo;
using render::Platform;

// What Mesa 22 says of its software device (this machine's only one): no name, no DRM file.
const EglDeviceInfo kMesaSoftware = {"EGL_MESA_device_software EGL_EXT_device_drm_render_node", "", "", ""};
// What NVIDIA's driver says of a GPU.
const EglDeviceInfo kNvidia = {"EGL_NV_device_cuda EGL_EXT_device_drm EGL_EXT_device_drm_render_node "
                               "EGL_EXT_device_query_name EGL_EXT_device_persistent_id",
                               "NVIDIA", "NVIDIA H100 80GB HBM3", "/dev/dri/card1"};

TEST(BackendChoice, AutoTakesTheHardwareDeviceNeverMesasSoftwareOne) {
  const std::vector<EglDeviceInfo> devices = {kMesaSoftware, kNvidia};
  const std::vector<BackendTry> autos = {{Platform::EglDevice, 1}, {Platform::EglSurfaceless}, {Platform::Osmesa}};
  EXPECT_EQ(render::backend_plan(Backend::Auto, devices), autos);
  const std::vector<BackendTry> egl = {{Platform::EglDevice, 1}, {Platform::EglSurfaceless}};
  EXPECT_EQ(render::backend_plan(Backend::Egl, devices), egl);
  const std::vector<BackendTry> osmesa = {{Platform::Osmesa}};
  EXPECT_EQ(render::backend_plan(Backend::Osmesa, devices), osmesa);
  // Listed the other way round, the GPU is device 0.
  EXPECT_EQ(render::backend_plan(Backend::Auto, {kNvidia, kMesaSoftware}).at(0), (BackendTry{Platform::EglDevice, 0}));
}

TEST(BackendChoice, WithOnlySoftwareDevicesAutoTakesEglSurfaceless) {
  const std::vector<BackendTry> autos = {{Platform::EglSurfaceless}, {Platform::Osmesa}};
  EXPECT_EQ(render::backend_plan(Backend::Auto, {kMesaSoftware}), autos);
  EXPECT_EQ(render::backend_plan(Backend::Auto, {kMesaSoftware, kMesaSoftware}), autos);
  EXPECT_EQ(render::backend_plan(Backend::Auto, {}), autos);  // no device listed at all
  // A device without Mesa's extension whose renderer is a software rasteriser is no GPU either.
  for (const char* renderer : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "swrast", "Software Rasterizer"}) {
    const EglDeviceInfo d = {"EGL_EXT_device_query_name", "Mesa", renderer, ""};
    EXPECT_TRUE(render::is_software_device(d)) << renderer;
    EXPECT_EQ(render::backend_plan(Backend::Egl, {d}).at(0).platform, Platform::EglSurfaceless) << renderer;
  }
  EXPECT_FALSE(render::is_software_device(kNvidia));
}

TEST(BackendChoice, TheLogNamesThePlatformTheDeviceAndWhetherTheRendererIsSoftware) {
  EXPECT_EQ(render::platform_name(Platform::EglDevice, 1, 2, render::device_name(kNvidia)),
            "EGL device 1 of 2 [NVIDIA, NVIDIA H100 80GB HBM3, /dev/dri/card1]");
  EXPECT_EQ(render::device_name(kMesaSoftware), "no name given");
  EXPECT_EQ(render::platform_name(Platform::EglSurfaceless), "EGL surfaceless");
  EXPECT_EQ(render::platform_name(Platform::Osmesa), "OSMesa");
  EXPECT_EQ(render::renderer_kind("llvmpipe (LLVM 15.0.6, 256 bits)"), "software renderer (llvmpipe)");
  EXPECT_EQ(render::renderer_kind("softpipe"), "software renderer (softpipe)");
  EXPECT_EQ(render::renderer_kind("NVIDIA H100 80GB HBM3/PCIe/SSE2"), "GPU");
}

}  // namespace
