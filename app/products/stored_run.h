// A stored run opened for drawing: its data files (one per cell drawn), the scene they were
// written for (with the image., movie. and render. keys changed by --set), each cell's wall law,
// and each file's snapshots read back as the frames the kernel streamed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/products/picture.h"
#include "app/scene/scene.h"
#include "io/h5md_reader.h"
#include "sim/drive.h"

namespace app {

class StoredRun {
 public:
  // Throws SceneError for an override that is not an image., movie. or render. key, or a bad
  // one; std::runtime_error for a file without a trajectory or that does not fit its scene.
  // add: "movie" or "image" appends a default entry when the scene has none of that kind.
  StoredRun(const std::vector<std::string>& files, const std::vector<std::string>& overrides, const std::string& add);
  ~StoredRun();

  // The scene as drawn: the first file's, its cells those of the files in order.
  const Scene& scene() const { return scene_; }
  Scene& scene() { return scene_; }
  // Whether the scene had no entry of the added kind (the one drawn is a default).
  bool added() const { return added_; }
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<const sim::WallLaw*>& laws() const { return law_views_; }
  // The first file's snapshot times (every file's agree where a frame is drawn).
  const std::vector<double>& times() const { return readers_[0]->times(); }
  size_t cells() const { return readers_.size(); }
  io::H5mdReader& reader(size_t cell) { return *readers_[cell]; }

  // Snapshot index[c] of each cell c's file (the indices match_times found), as the states a
  // picture draws: views into the readers, valid until the next call. Throws std::runtime_error
  // for positions that are not finite or orientations that are not unit quaternions.
  std::vector<CellState> states(const std::vector<size_t>& index);

 private:
  std::vector<std::string> files_;
  std::vector<h5::Handle> handles_;
  std::vector<std::unique_ptr<io::H5mdReader>> readers_;
  std::vector<std::unique_ptr<sim::WallLaw>> laws_;
  std::vector<const sim::WallLaw*> law_views_;
  Scene scene_;
  bool added_ = false;
};

}  // namespace app
