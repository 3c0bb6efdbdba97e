// `vibrobox thumbs INPUT...` and `vibrobox stats FILE`.
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/products/summary.h"
#include "app/products/thumbs.h"
#include "app/scene/param_reader.h"
#include "cli/commands.h"

namespace cli {
namespace {

struct ThumbArgs {
  std::vector<std::string> inputs;
  std::string size = "320x180", out_dir, phase, backend = "auto", camera = "auto", sheet, device;
  app::ThumbOptions options;
};

// --size WxH, each side in [16, 16384].
void parse_size(const std::string& size, app::ThumbOptions& o) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 || w > 16384 ||
      h > 16384)
    throw app::SceneError("--size " + size + ": expected WxH, each in [16, 16384], e.g. 320x180");
  o.width = w, o.height = h;
}

int thumbs(const ThumbArgs& a) {
  app::ThumbOptions o = a.options;
  check_out_folder("--out", a.out_dir);
  parse_size(a.size, o);
  if (!a.phase.empty()) o.phase = app::moment_names().value(a.phase);
  o.backend = app::backend_names().value(a.backend);
  if (!a.device.empty()) {
    const auto d = render::parse_device_request(a.device);
    if (!d) throw app::SceneError("--device " + a.device + ": expected an EGL device's index (0, 1, ...) or its DRM node (/dev/dri/renderD128)");
    if (o.backend == render::Backend::Osmesa || o.backend == render::Backend::Llvmpipe)
      throw app::SceneError("--device chooses a GPU, and --backend " + a.backend + " draws in software");
    o.device = *d;
  }
  o.camera = app::camera_names().value(a.camera);
  o.sheet = a.sheet;
  if (!a.out_dir.empty()) o.out_dir = a.out_dir;
  return app::make_thumbnails(a.inputs, o);
}

}  // namespace

Command add_thumbs(CLI::App& root) {
  auto a = std::make_shared<ThumbArgs>();
  CLI::App* c = root.add_subcommand("thumbs", "batch thumbnails of scenes or data files");
  c->add_option("inputs", a->inputs, "scenes (.toml) or data files (.h5)")->required();
  c->add_option("--size", a->size, "WxH (default 320x180)");
  c->add_option("--out", a->out_dir, "output folder (default out/thumbs)");
  c->add_option("--phase", a->phase,
                "perigee or apogee: scenes run on to it (default perigee); data files drawn at their snapshot "
                "nearest it (default: their last snapshot)")
      ->check(CLI::IsMember(app::moment_names().names()));
  c->add_option("--set", a->options.overrides,
                "override a key of every scene input, as `run --set` does: KEY=VALUE (repeatable)");
  c->add_option("--backend", a->backend,
                "OpenGL: auto (a GPU through EGL, else software), egl (a GPU, or an error), llvmpipe, osmesa")
      ->check(CLI::IsMember(app::backend_names().names()));
  c->add_option("--device", a->device, "the GPU: an EGL device's index or its DRM node (default: VIBROBOX_EGL_DEVICE, "
                "else the first of CUDA_VISIBLE_DEVICES)");
  c->add_option("--camera", a->camera, "auto (as images: lying in a wide thumbnail, standing in a tall one), front, side, oblique")
      ->check(CLI::IsMember({"auto", "front", "side", "oblique"}));
  c->add_option("--sheet", a->sheet, "also a contact sheet of them all with captions: FILE.png, and FILE.html beside it");
  c->add_flag("--force", a->options.force, "overwrite existing thumbnails");
  c->add_flag("--quiet", a->options.quiet, "no summary on stderr");
  return {c, [a] { return thumbs(*a); }};
}

Command add_stats(CLI::App& root) {
  auto path = std::make_shared<std::string>();
  CLI::App* c = root.add_subcommand("stats", "summarise the statistics of a data file");
  c->add_option("file", *path, "data file (.h5)")->required();
  return {c, [path] {
            check_data_input(*path);
            app::print_stats_summary(*path, std::cout);
            return 0;
          }};
}

}  // namespace cli
