#include "io/h5md.h"

#include "io/h5md_reader.h"

#include <optional>


namespace io {

using sim::Frame;
using sim::Vec3;

// One H5MD time-dependent element: value[T][...], step[T], time[T]; step and time either own or
// hard links to those of another element.
struct H5mdWriter::TimeSeries {
  h5::Handle group;
  std::unique_ptr<h5::Series> value, step, time;

  // A new element, or (resume) the existing one cut back to `rows` records.
  TimeSeries(hid_t file, const std::string& path, hid_t type, std::vector<hsize_t> shape,
             const std::string& clock_of, const std::optional<hsize_t>& resume_rows) {
    auto series = [&](const char* name, hid_t t, std::vector<hsize_t> record) {
      if (!resume_rows) return std::make_unique<h5::Series>(group.id(), name, t, record);
      try {
        return std::make_unique<h5::Series>(h5::Series::open(group.id(), name, t, record, *resume_rows));
      } catch (const h5::Error& e) {
        throw h5::Error(path + "/" + name + ": " + e.what());
      }
    };
    if (resume_rows && !h5::exists(file, path)) throw h5::Error("HDF5: missing group " + path);
    group = resume_rows ? h5::open_group(file, path) : h5::create_group(file, path);
    value = series("value", type, std::move(shape));
    if (clock_of.empty()) {
      step = series("step", H5T_NATIVE_INT64, {});
      time = series("time", H5T_NATIVE_DOUBLE, {});
    } else if (!resume_rows) {
      h5::hard_link(file, clock_of + "/step", path + "/step");
      h5::hard_link(file, clock_of + "/time", path + "/time");
    }
  }
};

namespace {

void write_parameter(hid_t loc, const std::string& key, const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) h5::write_attribute(loc, key, static_cast<int64_t>(*b));
  else if (auto* i = std::get_if<int64_t>(&v)) h5::write_attribute(loc, key, *i);
  else if (auto* d = std::get_if<double>(&v)) h5::write_attribute(loc, key, *d);
  else h5::write_attribute(loc, key, std::get<std::string>(v));
}

}  // namespace

H5mdWriter::H5mdWriter(const std::string& path, const H5mdHeader& header, bool crash_safe)
    : header_(header) {
  file_ = h5::create_file(path, crash_safe);
  write_header();
  add_series({});
}

H5mdWriter::H5mdWriter(const std::string& path, const H5mdHeader& header, Resume resume)
    : header_(header), frames_(resume.frames) {
  file_ = h5::open_file_rw(path, true);
  if (!h5::exists(file_.id(), "/h5md")) throw h5::Error(path + " is not a data file of vibrobox (no /h5md)");
  const std::string scene = h5::read_string_attribute(h5::open_group(file_.id(), "/parameters").id(), "scene");
  if (scene != header.scene_toml) throw h5::Error(path + " was written for another scene");
  add_series(static_cast<hsize_t>(resume.frames));
}

void H5mdWriter::write_header() {
  const hid_t f = file_.id();
  {
    h5::Handle h5md = h5::create_group(f, "h5md");
    h5::write_attribute(h5md.id(), "version", std::vector<int32_t>{1, 1});
    h5::Handle author = h5::create_group(h5md.id(), "author");
    h5::write_attribute(author.id(), "name", std::string("vibrobox"));
    h5::Handle creator = h5::create_group(h5md.id(), "creator");
    h5::write_attribute(creator.id(), "name", std::string("vibrobox"));
    h5::write_attribute(creator.id(), "version", header_.creator_version);
  }
  {
    h5::Handle params = h5::create_group(f, "parameters");
    h5::write_attribute(params.id(), "scene", header_.scene_toml);
    for (const auto& [key, value] : header_.parameters) write_parameter(params.id(), key, value);
  }
  h5::Handle particles = h5::create_group(f, "particles");
  h5::Handle all = h5::create_group(particles.id(), "all");
  h5::Handle box = h5::create_group(all.id(), "box");
  h5::write_attribute(box.id(), "dimension", static_cast<int64_t>(3));
  h5::write_attribute(box.id(), "boundary", std::vector<std::string>{"none", "none", "none"});
  h5::create_group(f, "observables");
}

void H5mdWriter::add_series(const std::optional<hsize_t>& resume_rows) {
  const hid_t f = file_.id();
  const hsize_t n = static_cast<hsize_t>(header_.n);
  std::string clock = "/observables/wall_offset";
  auto add = [&](const std::string& path, hid_t type, std::vector<hsize_t> shape, const std::string& clock_of) {
    series_.push_back(std::make_unique<TimeSeries>(f, path, type, std::move(shape), clock_of, resume_rows));
  };
  if (header_.trajectory) {
    clock = "/particles/all/position";
    add(clock, H5T_NATIVE_DOUBLE, {n, 3}, "");
    add("/particles/all/velocity", H5T_NATIVE_DOUBLE, {n, 3}, clock);
    if (header_.rough) {
      // Rough spheres: the angular velocity as the velocity is stored, and the orientation as a
      // unit quaternion (w, x, y, z) rotating the ball's body frame into the lab's.
      add("/particles/all/angular_velocity", H5T_NATIVE_DOUBLE, {n, 3}, clock);
      add("/particles/all/orientation", H5T_NATIVE_DOUBLE, {n, 4}, clock);
    }
  }
  add("/observables/wall_offset", H5T_NATIVE_DOUBLE, {}, header_.trajectory ? clock : "");
  add("/particles/all/box/edges", H5T_NATIVE_DOUBLE, {3}, clock);
  add("/observables/drive_phase", H5T_NATIVE_DOUBLE, {}, clock);
  add("/observables/collisions", H5T_NATIVE_INT64, {}, clock);
  add("/observables/wall_events", H5T_NATIVE_INT64, {}, clock);
}

void H5mdWriter::write(const Frame& frame) {
  const int64_t step = static_cast<int64_t>(frame.collisions);
  const int64_t collisions = static_cast<int64_t>(frame.collisions);
  const int64_t wall_events = static_cast<int64_t>(frame.wall_events);
  size_t k = 0;
  auto next = [&]() -> TimeSeries& { return *series_[k++]; };
  if (header_.trajectory) {
    TimeSeries& pos = next();
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    pos.value->append(frame.positions.data());
    pos.step->append(&step);
    pos.time->append(&frame.time);
    next().value->append(frame.velocities.data());
    if (header_.rough) {
      if (frame.angular_velocities.size() != frame.positions.size())
        throw std::logic_error("a rough gas's frame without its angular velocities");
      next().value->append(frame.angular_velocities.data());
      quaternions_.resize(4 * frame.orientations.size());
      for (size_t i = 0; i < frame.orientations.size(); ++i) {
        const auto& q = frame.orientations[i];
        quaternions_[4 * i] = q.w(), quaternions_[4 * i + 1] = q.x(), quaternions_[4 * i + 2] = q.y(),
                         quaternions_[4 * i + 3] = q.z();
      }
      next().value->append(quaternions_.data());
    }
  }
  TimeSeries& offset = next();
  offset.value->append(&frame.wall_offset);
  if (offset.step) {
    offset.step->append(&step);
    offset.time->append(&frame.time);
  }
  next().value->append(header_.box.data());
  next().value->append(&frame.phase);
  next().value->append(&collisions);
  next().value->append(&wall_events);
  ++frames_;
}

void H5mdWriter::copy_frames(const std::string& path, uint64_t frames) {
  const h5::Handle from = h5::open_file(path);
  H5mdReader in(from.id());
  if (header_.trajectory && in.balls() != static_cast<size_t>(header_.n))
    throw h5::Error("HDF5: " + path + " holds another number of balls");
  if (in.size() < frames) throw h5::Error("HDF5: " + path + " holds fewer frames than its checkpoint counts");
  for (uint64_t i = 0; i < frames; ++i) write(in.read(i));
}

H5mdWriter::~H5mdWriter() = default;

void H5mdWriter::close() {
  series_.clear();
  if (file_) {
    H5Fflush(file_.id(), H5F_SCOPE_GLOBAL);
    file_.reset();
  }
}

}  // namespace io
