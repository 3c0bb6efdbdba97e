// `vibrobox thumbs INPUT...`: thumbnails in a batch, with one GL context for all. A scene is
// simulated just far enough (its warm-up, then to the asked phase); a data file is drawn from its
// last stored snapshot. Each is named from its whole path (thumb_sheet.h) and captioned; with a
// sheet, all of them on one contact sheet. A broken input is reported and skipped; the exit code
// says so.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/scene/setting_names.h"

namespace app {

struct ThumbOptions {
  int width = 320, height = 180;
  std::filesystem::path out_dir = "out/thumbs";
  Moment phase = Moment::Perigee;  // for scenes
  render::CameraPreset camera = render::CameraPreset::Auto;
  std::filesystem::path sheet;  // a contact sheet FILE.png (and FILE.html); empty: none
  render::Backend backend = render::Backend::Auto;
  bool force = false, quiet = false;
};

// Returns 0, or 1 when some input could not be drawn.
int make_thumbnails(const std::vector<std::string>& inputs, const ThumbOptions& options);

}  // namespace app
