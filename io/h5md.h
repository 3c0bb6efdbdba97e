// The trajectory file: H5MD 1.1 (see README, "The data file"). A frame subscriber; positions
// and velocities in the lab frame, one value per frame under /observables.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/frame.h"
#include "io/hdf5.h"

namespace io {

using ParamValue = std::variant<bool, int64_t, double, std::string>;

struct H5mdHeader {
  std::string creator_version;
  std::string scene_toml;                                     // the full resolved scene
  std::vector<std::pair<std::string, ParamValue>> parameters;  // the same, flattened: "gas.N"
  sim::Vec3 box{20.0, 20.0, 60.0};
  int n = 0;
  bool trajectory = true;  // positions and velocities; the observables are always written
  bool rough = false;      // with the trajectory: angular velocities (and orientations) too
};

class H5mdWriter {
 public:
  // A new file (crash safe: see h5::create_file).
  H5mdWriter(const std::string& path, const H5mdHeader& header, bool crash_safe = false);
  // An existing file written for the same scene, cut back to its first `frames` frames: a run
  // resumed from a checkpoint. Throws h5::Error when the file is not such a file.
  struct Resume {
    uint64_t frames;
  };
  H5mdWriter(const std::string& path, const H5mdHeader& header, Resume resume);
  ~H5mdWriter();
  void write(const sim::Frame& frame);
  // Appends the first `frames` frames of a file this class wrote (a checkpointed run's partial
  // file), as they were written: the frames of a file without the checkpoints' leftovers.
  void copy_frames(const std::string& path, uint64_t frames);
  hid_t file() const { return file_.id(); }  // for other writers (statistics) to add groups
  uint64_t frames() const { return frames_; }
  void close();

 private:
  struct TimeSeries;  // a step/time/value group
  void write_header();
  void add_series(const std::optional<hsize_t>& resume_rows);
  h5::Handle file_;
  std::vector<std::unique_ptr<TimeSeries>> series_;
  std::vector<double> quaternions_;  // one frame's orientations, w x y z per ball
  H5mdHeader header_;
  uint64_t frames_ = 0;
};

}  // namespace io
