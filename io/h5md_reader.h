// A trajectory file (io/h5md.h) read back frame by frame: what the writer stored, as the frames
// the kernel streamed (lab-frame positions and velocities, a rough gas's spins and orientations,
// the wall's offset, the drive's phase, the event counts).
#pragma once

#include <memory>
#include <vector>

#include "io/hdf5.h"
#include "sim/frame.h"

namespace io {

class H5mdReader {
 public:
  // The frames of an open data file. Throws h5::Error when its series are missing or do not
  // agree (another number of balls in one of them, or of records).
  explicit H5mdReader(hid_t file);
  ~H5mdReader();

  size_t size() const { return times_.size(); }
  bool trajectory() const { return position_ != nullptr; }  // positions and velocities stored
  bool rough() const { return spin_ != nullptr; }          // spins and orientations stored
  size_t balls() const { return n_; }
  // Every frame's simulated time, in order.
  const std::vector<double>& times() const { return times_; }

  // Every frame's drive phase, read alone.
  std::vector<double> phases() const;

  // Frame i, a view into this reader valid until the next read. Orientations are read as stored
  // (w, x, y, z), not normalised.
  const sim::Frame& read(size_t i);

 private:
  std::unique_ptr<h5::RecordReader> offset_, phase_, collisions_, wall_events_;
  std::unique_ptr<h5::RecordReader> position_, velocity_, spin_, orientation_;
  std::vector<double> times_;
  size_t n_ = 0;
  std::vector<sim::Vec3> r_, v_, w_;
  std::vector<double> q_;
  std::vector<Eigen::Quaterniond> turned_;
  sim::Frame frame_;
};

}  // namespace io
