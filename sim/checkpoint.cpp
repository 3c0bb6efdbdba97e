#include "sim/checkpoint.h"

#include <stdexcept>

#include "sim/hdf5.h"

namespace sim {
namespace {

template <class T>
const std::vector<T>& lookup(const std::map<std::string, std::vector<T>>& m, const std::string& key,
                             long size) {
  auto it = m.find(key);
  if (it == m.end()) throw std::runtime_error("checkpoint: missing " + key);
  if (size >= 0 && it->second.size() != static_cast<size_t>(size))
    throw std::runtime_error("checkpoint: " + key + " has " + std::to_string(it->second.size()) +
                             " values, expected " + std::to_string(size));
  return it->second;
}

template <class T>
void write_array(hid_t group, const std::string& key, const std::vector<T>& values, hid_t type) {
  const hsize_t n = values.size();
  h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), "create space for " + key),
                   H5Sclose);
  h5::Handle set(h5::check(H5Dcreate2(group, key.c_str(), type, space.id(), H5P_DEFAULT,
                                      h5::untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
                           "create checkpoint dataset " + key),
                 H5Dclose);
  if (n > 0)
    h5::check(H5Dwrite(set.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "write " + key);
}

struct Arrays {
  std::map<std::string, std::vector<double>>* reals;
  std::map<std::string, std::vector<int64_t>>* ints;
  std::string error;  // exceptions must not cross the C library: kept here, rethrown after
};

// Reads one dataset of the group as doubles or 64-bit integers, by its stored class.
void read_one(hid_t group, const char* name, Arrays* out) {
  h5::Handle set(
      h5::check(H5Dopen2(group, name, H5P_DEFAULT), std::string("open checkpoint ") + name),
      H5Dclose);
  h5::Handle space(h5::check(H5Dget_space(set.id()), "get space"), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.id()) != 1)
    throw h5::Error(std::string("HDF5: checkpoint dataset ") + name + " is not one-dimensional");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.id(), &n, nullptr);
  h5::Handle type(h5::check(H5Dget_type(set.id()), "get type"), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls == H5T_FLOAT) {
    auto& v = (*out->reals)[name];
    v.resize(n);
    if (n)
      h5::check(H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                name);
  } else if (cls == H5T_INTEGER) {
    auto& v = (*out->ints)[name];
    v.resize(n);
    if (n)
      h5::check(H5Dread(set.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  } else {
    throw h5::Error(std::string("HDF5: checkpoint dataset ") + name + " is not numeric");
  }
}

herr_t visit(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto* out = static_cast<Arrays*>(data);
  try {
    read_one(group, name, out);
    return 0;
  } catch (const std::exception& e) {
    out->error = e.what();
    return -1;
  }
}

}  // namespace

void Checkpoint::put(const std::string& key, std::span<const double> values) {
  reals_[key].assign(values.begin(), values.end());
}

void Checkpoint::put(const std::string& key, std::span<const int64_t> values) {
  ints_[key].assign(values.begin(), values.end());
}

const std::vector<double>& Checkpoint::reals(const std::string& key, size_t size) const {
  return lookup(reals_, key, static_cast<long>(size));
}
const std::vector<int64_t>& Checkpoint::ints(const std::string& key, size_t size) const {
  return lookup(ints_, key, static_cast<long>(size));
}
const std::vector<double>& Checkpoint::reals(const std::string& key) const {
  return lookup(reals_, key, -1);
}
const std::vector<int64_t>& Checkpoint::ints(const std::string& key) const {
  return lookup(ints_, key, -1);
}

void Checkpoint::write(hid_t loc, const std::string& group) const {
  h5::Handle g = h5::create_group(loc, group);
  for (const auto& [key, v] : reals_) write_array(g.id(), key, v, H5T_NATIVE_DOUBLE);
  for (const auto& [key, v] : ints_) write_array(g.id(), key, v, H5T_NATIVE_INT64);
}

Checkpoint Checkpoint::read(hid_t loc, const std::string& group) {
  h5::Handle g = h5::open_group(loc, group);
  Checkpoint c;
  Arrays out{&c.reals_, &c.ints_, {}};
  const herr_t status = H5Literate(g.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, visit, &out);
  if (!out.error.empty()) throw h5::Error(out.error);
  h5::check(status, "read checkpoint " + group);
  return c;
}

}  // namespace sim
