#include "io/h5md_reader.h"

#include <string>

namespace io {
namespace {

std::unique_ptr<h5::RecordReader> series(hid_t f, const std::string& name) {
  return std::make_unique<h5::RecordReader>(f, name);
}

}  // namespace

H5mdReader::H5mdReader(hid_t f) {
  // The clock: the positions' when the trajectory is stored, else the observables'.
  const bool traj = h5::exists(f, "particles/all/position");
  const std::string clock = traj ? "/particles/all/position" : "/observables/wall_offset";
  const h5::RecordReader time(f, clock + "/time");
  offset_ = series(f, "/observables/wall_offset/value");
  phase_ = series(f, "/observables/drive_phase/value");
  collisions_ = series(f, "/observables/collisions/value");
  wall_events_ = series(f, "/observables/wall_events/value");
  const hsize_t frames = time.size();
  for (const auto* s : {offset_.get(), phase_.get(), collisions_.get(), wall_events_.get()})
    if (s->size() < frames) throw h5::Error("HDF5: an observable has fewer records than " + clock + "/time");
  if (traj) {
    position_ = series(f, "/particles/all/position/value");
    velocity_ = series(f, "/particles/all/velocity/value");
    if (position_->record_size() % 3 || velocity_->record_size() != position_->record_size() ||
        position_->size() < frames || velocity_->size() < frames)
      throw h5::Error("HDF5: the positions and velocities are not [frames][N][3] alike");
    n_ = position_->record_size() / 3;
    r_.resize(n_), v_.resize(n_);
  }
  if (traj && h5::exists(f, "particles/all/orientation")) {
    spin_ = series(f, "/particles/all/angular_velocity/value");
    orientation_ = series(f, "/particles/all/orientation/value");
    if (spin_->record_size() != 3 * n_ || orientation_->record_size() != 4 * n_ || spin_->size() < frames ||
        orientation_->size() < frames)
      throw h5::Error("HDF5: the spins or orientations are not [frames][N][3] and [frames][N][4]");
    w_.resize(n_), q_.resize(4 * n_), turned_.resize(n_);
  }
  times_.resize(frames);
  for (hsize_t i = 0; i < frames; ++i) time.read(i, H5T_NATIVE_DOUBLE, &times_[i]);
}

H5mdReader::~H5mdReader() = default;

std::vector<double> H5mdReader::phases() const {
  std::vector<double> out(times_.size());
  for (size_t i = 0; i < out.size(); ++i) phase_->read(i, H5T_NATIVE_DOUBLE, &out[i]);
  return out;
}

const sim::Frame& H5mdReader::read(size_t i) {
  sim::Frame& f = frame_;
  int64_t c = 0, w = 0;
  f.time = times_.at(i);
  offset_->read(i, H5T_NATIVE_DOUBLE, &f.wall_offset);
  phase_->read(i, H5T_NATIVE_DOUBLE, &f.phase);
  collisions_->read(i, H5T_NATIVE_INT64, &c);
  wall_events_->read(i, H5T_NATIVE_INT64, &w);
  f.collisions = static_cast<uint64_t>(c), f.wall_events = static_cast<uint64_t>(w);
  if (position_) {
    position_->read(i, H5T_NATIVE_DOUBLE, r_.data());
    velocity_->read(i, H5T_NATIVE_DOUBLE, v_.data());
    f.positions = r_, f.velocities = v_;
  }
  if (spin_) {
    spin_->read(i, H5T_NATIVE_DOUBLE, w_.data());
    orientation_->read(i, H5T_NATIVE_DOUBLE, q_.data());
    for (size_t k = 0; k < n_; ++k) turned_[k] = Eigen::Quaterniond(q_[4 * k], q_[4 * k + 1], q_[4 * k + 2], q_[4 * k + 3]);
    f.angular_velocities = w_, f.orientations = turned_;
  }
  return f;
}

}  // namespace io
