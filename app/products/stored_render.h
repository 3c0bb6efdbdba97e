// Pictures and movies of a stored run (`vibrobox render DATA.h5`): the snapshots a data file
// holds, drawn with the keys of [[image]] and [[movie]] (its scene's, changed by --set) exactly as
// the simulated run draws the same states. Nothing is simulated and no frame is invented: a frame
// is drawn only where the file holds a snapshot at its time, else the command says which key
// makes them meet. Several files are the cells of one scene, drawn in one picture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace app {

struct RenderRequest {
  std::vector<std::string> files;
  bool images = false;                  // the [[image]]s (--image); else the [[movie]]s
  std::optional<std::string> from, to;  // every movie's range: a time, or periods ("12T")
  std::optional<int64_t> preview;       // frame K (from 1) of each movie, as a PNG, no movie
  bool snapshots = false;               // every movie a frame per stored snapshot (--snapshots)
  std::vector<std::string> overrides;   // --set KEY=VALUE
  std::filesystem::path out_dir;        // default: render/ beside the first file
  bool force = false, quiet = false;
};

// Renders what the request asks; returns the exit code (0). Throws SceneError for a bad --set or
// option (exit 2), std::runtime_error for a file that cannot give what is asked (exit 1).
int render_stored(const RenderRequest& request);

// For each asked time, the stored snapshot at it: the index of the stored time (sorted) within
// tol of it, or nullopt.
std::vector<std::optional<size_t>> match_times(const std::vector<double>& stored, const std::vector<double>& asked,
                                               double tol);

// The spacing of stored times: their median step (0 for fewer than two).
double stored_spacing(const std::vector<double>& stored);

}  // namespace app
