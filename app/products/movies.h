// The movies a scene asks for ([[movie]]): frames streamed from the kernels (every cell advanced
// to each frame's time in turn) through the renderer into the H.264 encoder, which runs on a
// second thread with a short queue, so rendering and encoding overlap. No image files, bounded
// memory however long the movie.
//
// In a checkpointed run a movie is made in segments: at each checkpoint every movie closes its
// segment (<movie>.partial-<k>.mp4, a valid MP4) and opens the next; a resumed run keeps the
// segments its checkpoint counts and continues at the next frame; the finished segments are
// joined into <movie>.mp4 without decoding.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "io/output_file.h"
#include "app/scene/scene.h"
#include "sim/checkpoint.h"
#include "sim/kernel.h"

namespace app {

// The simulated times of a movie's frames from its `from` (default t0): every time_per_second /
// fps, or, stroboscopic, one a period at the movie's phase, the first at or after the start; as
// many as its duration holds, or every one up to its `to`.
std::vector<double> frame_times(const MovieSpec& m, const sim::WallLaw& law, double t0);

class Movies {
 public:
  // Plans the frames (counted from t0, the end of the warm-ups) and checks the outputs.
  Movies(const Scene& scene, const std::vector<sim::Kernel*>& kernels, double t0,
         const std::filesystem::path& dir, bool force, bool segmented);
  ~Movies();

  // Renders and encodes the frames still to do, advancing the kernels. Between frames, calls
  // checkpoint_due(); when it says yes, closes the segments and calls write_checkpoint(). Returns
  // false when interrupted: a segmented movie then closes its segment (the run can be resumed),
  // a single one is finished as a valid MP4 with the frames encoded so far. A stall of a kernel
  // (sim::StallError) does the same, then goes on up.
  bool make(const std::atomic<bool>& interrupted, bool quiet, const std::function<bool()>& checkpoint_due,
            const std::function<void()>& write_checkpoint);

  // The frames done and each movie's closed segments, into and out of a checkpoint.
  void save(sim::Checkpoint& c) const;
  void restore(const sim::Checkpoint& c);
  // A fresh start removes the segments of an earlier run; once the movies are in place and the
  // run's next checkpoint is written, their segments go.
  void start_afresh();
  void remove_segments();

 private:
  struct Movie;
  void open_segment(Movie& m);
  void close_segments();
  void finish(bool quiet);
  void stop(bool quiet, const char* why);  // interrupted or stalled: keep what was made

  const Scene& scene_;
  std::vector<sim::Kernel*> kernels_;
  std::filesystem::path dir_;
  bool segmented_;
  std::vector<std::unique_ptr<Movie>> movies_;
  std::vector<std::pair<double, size_t>> schedule_;  // every frame of every movie, in time order
  size_t done_ = 0;                                  // frames of the schedule made
};

}  // namespace app
