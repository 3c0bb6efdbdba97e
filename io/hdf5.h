// A small RAII layer over the HDF5 C API: every id is owned by a Handle, every failure becomes an
// h5::Error at the edge (check()), and the library's own error printing is off.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace h5 {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Error("what") when an HDF5 call returned a negative value.
hid_t check(hid_t id, const std::string& what);

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t id() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Object creation properties (H5P_GROUP_CREATE, H5P_DATASET_CREATE) without time stamps: the
// same run gives the same bytes.
Handle untimed(hid_t kind);

// Crash-safe files (checkpointed runs) keep all metadata in memory between flushes: killed at
// any moment outside H5Fflush, the file on disk is the one of the last flush (raw data written
// since lies past its end or in records beyond the flushed extents).
Handle create_file(const std::string& path, bool crash_safe = false);  // truncates
Handle open_file(const std::string& path);                             // read-only
Handle open_file_rw(const std::string& path, bool crash_safe = false);
void flush(hid_t file);
void delete_link(hid_t loc, const std::string& name);
void move_link(hid_t loc, const std::string& from, const std::string& to);
Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);

void write_attribute(hid_t loc, const std::string& name, const std::string& value);
void write_attribute(hid_t loc, const std::string& name, double value);
void write_attribute(hid_t loc, const std::string& name, int64_t value);
void write_attribute(hid_t loc, const std::string& name, const std::vector<int32_t>& values);
void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values);

// A fixed dataset of doubles with the given shape.
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                   const double* data);
void hard_link(hid_t loc, const std::string& target, const std::string& link);

// Reading. Each throws Error naming the path when it is missing or of the wrong kind.
bool exists(hid_t loc, const std::string& path);
bool has_attribute(hid_t loc, const std::string& name);
std::vector<double> read_doubles(hid_t loc, const std::string& name, std::vector<hsize_t>* shape);
// One record (index along the first axis; -1: the last) of a dataset; shape: of the record.
std::vector<double> read_record(hid_t loc, const std::string& name, long index, std::vector<hsize_t>* shape);
double read_double_attribute(hid_t loc, const std::string& name);
std::string read_string_attribute(hid_t loc, const std::string& name);

// Reads a dataset one record (index along its first axis) at a time, opened once.
class RecordReader {
 public:
  RecordReader(hid_t loc, const std::string& name);  // throws Error when missing
  hsize_t size() const { return dims_.empty() ? 0 : dims_[0]; }
  hsize_t record_size() const;  // values per record
  std::vector<hsize_t> record_shape() const { return {dims_.begin() + 1, dims_.end()}; }
  void read(hsize_t index, hid_t memory_type, void* out) const;

 private:
  std::string name_;
  Handle set_;
  std::vector<hsize_t> dims_;
};

// A dataset that grows along its first axis, one record of the given shape at a time.
class Series {
 public:
  Series(hid_t loc, const std::string& name, hid_t type, std::vector<hsize_t> record_shape);
  // An existing series, cut back to its first `rows` records (those of a checkpoint). Throws
  // Error when it is missing, of another type or record shape, or shorter than that.
  static Series open(hid_t loc, const std::string& name, hid_t type, std::vector<hsize_t> record_shape,
                     hsize_t rows);
  void append(const void* record);
  hsize_t size() const { return rows_; }

 private:
  Handle set_;
  hid_t type_;
  std::vector<hsize_t> record_;
  hsize_t rows_ = 0;
  Series() = default;
};

}  // namespace h5
