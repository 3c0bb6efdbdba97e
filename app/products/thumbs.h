// `vibrobox thumbs INPUT...`: thumbnails in a batch, with one GL context for all. A scene (with
// the --set overrides, validated as `run` validates them) is simulated just far enough: its
// warm-up, then to the asked phase. A data file is drawn from one stored snapshot: its last, or,
// with a phase asked, the one nearest that phase (pick_snapshot). Each is named from its whole
// path (thumb_sheet.h) and captioned with the moment drawn (its phase and time); with a sheet,
// all of them on one contact sheet. A broken input is reported and skipped; the exit code says so.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/setting_names.h"

namespace app {

struct ThumbOptions {
  int width = 320, height = 180;
  std::filesystem::path out_dir = "out/thumbs";
  // Asked (--phase): scenes are run on to it, data files drawn at their snapshot nearest it. Not
  // asked: scenes at perigee, data files at their last snapshot.
  std::optional<Moment> phase;
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied to every scene input
  render::CameraPreset camera = render::CameraPreset::Auto;
  std::filesystem::path sheet;  // a contact sheet FILE.png (and FILE.html); empty: none
  render::Backend backend = render::Backend::Auto;
  render::DeviceRequest device;  // --device: an EGL device's index or DRM node
  bool force = false, quiet = false;
};

// A data file's snapshot for a phase: the one nearest it (circular distance, in periods), the
// latest of those within kSnapshotBand of the nearest (so the settled gas, late in the run);
// none when the nearest is farther than kSnapshotTolerance. Non-finite phases are never picked.
inline constexpr double kSnapshotTolerance = 0.05;
inline constexpr double kSnapshotBand = 0.01;
struct SnapshotPick {
  std::optional<size_t> index;     // the snapshot to draw; none: nothing within the tolerance
  std::optional<size_t> nearest;   // the nearest snapshot, within the tolerance or not
  double distance = 0;             // the nearest's distance from the phase, in periods
};
SnapshotPick pick_snapshot(const std::vector<double>& phases, double phase);
// |a - b| on the circle of one period: in [0, 1/2].
double phase_distance(double a, double b);

// Returns 0, or 1 when some input could not be drawn. Throws SceneError (before drawing
// anything) when a --set is refused by a scene input that reads well without it.
int make_thumbnails(const std::vector<std::string>& inputs, const ThumbOptions& options);

}  // namespace app
