#include "io/hdf5.h"

#include <algorithm>

namespace h5 {
namespace {

// Silences HDF5's automatic error stack printing once: our exceptions carry the message.
struct Quiet {
  Quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Quiet quiet;

Handle string_type(size_t length) {
  Handle t(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  check(H5Tset_size(t.id(), length == 0 ? 1 : length), "set string size");
  check(H5Tset_cset(t.id(), H5T_CSET_UTF8), "set string charset");
  return t;
}

void write_attr_raw(hid_t loc, const std::string& name, hid_t type, hid_t space, const void* d) {
  Handle a(check(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a.id(), type, d), "write attribute " + name);
}

}  // namespace

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: cannot " + what);
  return id;
}

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

namespace {

// File access properties; crash safe: the metadata cache neither evicts nor writes entries
// except on an explicit flush (and it grows as needed meanwhile).
Handle file_access(bool crash_safe) {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "create file access properties"), H5Pclose);
  if (!crash_safe) return fapl;
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Pget_mdc_config(fapl.id(), &config), "get metadata cache configuration");
  config.evictions_enabled = false;
  config.incr_mode = H5C_incr__off;
  config.flash_incr_mode = H5C_flash_incr__off;
  config.decr_mode = H5C_decr__off;
  check(H5Pset_mdc_config(fapl.id(), &config), "set metadata cache configuration");
  return fapl;
}

}  // namespace

Handle create_file(const std::string& path, bool crash_safe) {
  const Handle fapl = file_access(crash_safe);
  return {check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), "create " + path),
          H5Fclose};
}

Handle open_file(const std::string& path) {
  return {check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path + " (truncated or damaged?)"),
          H5Fclose};
}

Handle open_file_rw(const std::string& path, bool crash_safe) {
  const Handle fapl = file_access(crash_safe);
  return {check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id()), "open " + path + " for writing"), H5Fclose};
}

void flush(hid_t file) { check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush the file"); }

void delete_link(hid_t loc, const std::string& name) {
  check(H5Ldelete(loc, name.c_str(), H5P_DEFAULT), "delete " + name);
}

void move_link(hid_t loc, const std::string& from, const std::string& to) {
  check(H5Lmove(loc, from.c_str(), loc, to.c_str(), H5P_DEFAULT, H5P_DEFAULT), "move " + from + " to " + to);
}

Handle untimed(hid_t kind) {
  Handle p(check(H5Pcreate(kind), "create properties"), H5Pclose);
  check(H5Pset_obj_track_times(p.id(), false), "set track times");
  return p;
}

Handle create_group(hid_t loc, const std::string& name) {
  const Handle gcpl = untimed(H5P_GROUP_CREATE);
  return {check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT),
                "create group " + name),
          H5Gclose};
}

Handle open_group(hid_t loc, const std::string& name) {
  return {check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), "open group " + name), H5Gclose};
}

// A variable-length UTF-8 string: h5py reads it as str, not bytes (the scene's TOML, versions, names).
void write_attribute(hid_t loc, const std::string& name, const std::string& value) {
  Handle type(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  check(H5Tset_size(type.id(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "set string charset");
  Handle space(check(H5Screate(H5S_SCALAR), "create scalar space"), H5Sclose);
  const char* text = value.c_str();
  write_attr_raw(loc, name, type.id(), space.id(), &text);
}

void write_attribute(hid_t loc, const std::string& name, double value) {
  Handle space(check(H5Screate(H5S_SCALAR), "create scalar space"), H5Sclose);
  write_attr_raw(loc, name, H5T_NATIVE_DOUBLE, space.id(), &value);
}

void write_attribute(hid_t loc, const std::string& name, int64_t value) {
  Handle space(check(H5Screate(H5S_SCALAR), "create scalar space"), H5Sclose);
  write_attr_raw(loc, name, H5T_NATIVE_INT64, space.id(), &value);
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<int32_t>& values) {
  const hsize_t n = values.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), "create space"), H5Sclose);
  write_attr_raw(loc, name, H5T_NATIVE_INT32, space.id(), values.data());
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values) {
  size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (size_t i = 0; i < values.size(); ++i) packed.replace(i * width, values[i].size(), values[i]);
  Handle type = string_type(width);
  check(H5Tset_strpad(type.id(), H5T_STR_NULLPAD), "set string padding");
  const hsize_t n = values.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), "create space"), H5Sclose);
  write_attr_raw(loc, name, type.id(), space.id(), packed.data());
}

void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                   const double* data) {
  Handle space(check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                     "create space for " + name),
               H5Sclose);
  const Handle dcpl = untimed(H5P_DATASET_CREATE);
  Handle set(check(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                              dcpl.id(), H5P_DEFAULT),
                   "create dataset " + name),
             H5Dclose);
  check(H5Dwrite(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "write dataset " + name);
}

void hard_link(hid_t loc, const std::string& target, const std::string& link) {
  check(H5Lcreate_hard(loc, target.c_str(), loc, link.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "link " + link + " to " + target);
}

bool exists(hid_t loc, const std::string& path) {
  // Check each component: H5Lexists fails on a path through a missing group.
  std::string prefix;
  size_t start = path[0] == '/' ? 1 : 0;
  if (start) prefix = "/";
  while (start <= path.size()) {
    const size_t slash = path.find('/', start);
    prefix += path.substr(start, slash - start);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    prefix += "/";
    start = slash + 1;
  }
  return true;
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, std::vector<hsize_t>* shape) {
  if (!exists(loc, name)) throw Error("HDF5: missing dataset " + name);
  Handle set(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(check(H5Dget_space(set.id()), "get space of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw Error("HDF5: cannot read the shape of " + name);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  Handle type(check(H5Dget_type(set.id()), "get type of " + name), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_FLOAT && H5Tget_class(type.id()) != H5T_INTEGER)
    throw Error("HDF5: " + name + " is not numeric");
  std::vector<double> out(total);
  if (total > 0)
    check(H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "read " + name);
  if (shape) *shape = dims;
  return out;
}

std::vector<double> read_record(hid_t loc, const std::string& name, long index, std::vector<hsize_t>* shape) {
  const RecordReader reader(loc, name);
  if (reader.size() == 0) throw Error("HDF5: " + name + " is empty");
  const hsize_t row = index < 0 ? reader.size() - 1 : static_cast<hsize_t>(index);
  if (row >= reader.size()) throw Error("HDF5: " + name + " has no record " + std::to_string(index));
  std::vector<double> out(reader.record_size());
  reader.read(row, H5T_NATIVE_DOUBLE, out.data());
  if (shape) *shape = reader.record_shape();
  return out;
}

bool has_attribute(hid_t loc, const std::string& name) {
  return H5Aexists(loc, name.c_str()) > 0;
}

double read_double_attribute(hid_t loc, const std::string& name) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw Error("HDF5: missing attribute " + name);
  Handle a(check(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  Handle space(check(H5Aget_space(a.id()), "get space of attribute " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) throw Error("HDF5: attribute " + name + " is not a scalar");
  double x = 0;
  check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &x), "read attribute " + name);
  return x;
}

std::string read_string_attribute(hid_t loc, const std::string& name) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw Error("HDF5: missing attribute " + name);
  Handle a(check(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  Handle type(check(H5Aget_type(a.id()), "get type of attribute " + name), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_STRING) throw Error("HDF5: attribute " + name + " is not a string");
  Handle space(check(H5Aget_space(a.id()), "get space of attribute " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) throw Error("HDF5: attribute " + name + " is not one string");
  if (H5Tis_variable_str(type.id()) > 0) {  // this version's files
    Handle mem(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
    check(H5Tset_size(mem.id(), H5T_VARIABLE), "set string size");
    check(H5Tset_cset(mem.id(), H5Tget_cset(type.id())), "set string charset");
    char* text = nullptr;
    check(H5Aread(a.id(), mem.id(), &text), "read attribute " + name);
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  const size_t size = H5Tget_size(type.id());  // fixed length: files of earlier versions
  std::string out(size, '\0');
  check(H5Aread(a.id(), type.id(), out.data()), "read attribute " + name);
  out.resize(out.find('\0') == std::string::npos ? out.size() : out.find('\0'));
  return out;
}

RecordReader::RecordReader(hid_t loc, const std::string& name) : name_(name) {
  if (!exists(loc, name)) throw Error("HDF5: missing dataset " + name);
  set_ = Handle(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(check(H5Dget_space(set_.id()), "get space of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 1) throw Error("HDF5: " + name + " has no records");
  dims_.resize(rank);
  H5Sget_simple_extent_dims(space.id(), dims_.data(), nullptr);
}

hsize_t RecordReader::record_size() const {
  hsize_t n = 1;
  for (size_t k = 1; k < dims_.size(); ++k) n *= dims_[k];
  return n;
}

void RecordReader::read(hsize_t index, hid_t memory_type, void* out) const {
  if (index >= size()) throw Error("HDF5: " + name_ + " has no record " + std::to_string(index));
  Handle space(check(H5Dget_space(set_.id()), "get space of " + name_), H5Sclose);
  std::vector<hsize_t> start(dims_.size(), 0), count = dims_;
  start[0] = index, count[0] = 1;
  check(H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "select a record of " + name_);
  Handle mem(check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "create record space"),
             H5Sclose);
  check(H5Dread(set_.id(), memory_type, mem.id(), space.id(), H5P_DEFAULT, out), "read " + name_);
}

Series::Series(hid_t loc, const std::string& name, hid_t type, std::vector<hsize_t> record_shape)
    : type_(type), record_(std::move(record_shape)) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
  hsize_t record_size = 1;
  for (hsize_t d : record_) {
    dims.push_back(d);
    max.push_back(d);
    chunk.push_back(d);
    record_size *= d;
  }
  // Scalar series get chunks of many records; array records one record per chunk.
  if (record_.empty()) chunk[0] = 1024;
  else if (record_size < 4096) chunk[0] = std::max<hsize_t>(1, 4096 / record_size);
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()),
                     "create space for " + name),
               H5Sclose);
  Handle props = untimed(H5P_DATASET_CREATE);
  check(H5Pset_chunk(props.id(), static_cast<int>(chunk.size()), chunk.data()), "set chunk");
  set_ = Handle(check(H5Dcreate2(loc, name.c_str(), type, space.id(), H5P_DEFAULT, props.id(),
                                 H5P_DEFAULT),
                      "create dataset " + name),
                H5Dclose);
}

Series Series::open(hid_t loc, const std::string& name, hid_t type, std::vector<hsize_t> record_shape,
                    hsize_t rows) {
  if (!exists(loc, name)) throw Error("HDF5: missing dataset " + name);
  Series s;
  s.type_ = type;
  s.record_ = std::move(record_shape);
  s.set_ = Handle(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle file_type(check(H5Dget_type(s.set_.id()), "get type of " + name), H5Tclose);
  if (H5Tequal(file_type.id(), type) <= 0) throw Error("HDF5: " + name + " is not of the type written");
  Handle space(check(H5Dget_space(s.set_.id()), "get space of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank != static_cast<int>(s.record_.size()) + 1) throw Error("HDF5: " + name + " has another shape");
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  if (!std::equal(s.record_.begin(), s.record_.end(), dims.begin() + 1))
    throw Error("HDF5: " + name + " has another record shape");
  if (dims[0] < rows)
    throw Error("HDF5: " + name + " holds " + std::to_string(dims[0]) + " records, fewer than the checkpoint's " +
                std::to_string(rows));
  // Records past the checkpoint's were written after it: drop them.
  dims[0] = rows;
  check(H5Dset_extent(s.set_.id(), dims.data()), "cut back " + name);
  s.rows_ = rows;
  return s;
}

void Series::append(const void* record) {
  std::vector<hsize_t> dims{rows_ + 1}, start{rows_}, count{1};
  for (hsize_t d : record_) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  check(H5Dset_extent(set_.id(), dims.data()), "extend dataset");
  Handle file_space(check(H5Dget_space(set_.id()), "get dataset space"), H5Sclose);
  check(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr),
        "select record");
  Handle mem(check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                   "create record space"),
             H5Sclose);
  check(H5Dwrite(set_.id(), type_, mem.id(), file_space.id(), H5P_DEFAULT, record),
        "write record");
  ++rows_;
}

}  // namespace h5
