#include "io/checkpoint_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "io/hdf5.h"

namespace io {
namespace {

template <class T>
void write_array(hid_t group, const std::string& key, const std::vector<T>& values, hid_t file_type, hid_t memory_type) {
  const hsize_t n = values.size();
  h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), "create space for " + key),
                   H5Sclose);
  h5::Handle set(h5::check(H5Dcreate2(group, key.c_str(), file_type, space.id(), H5P_DEFAULT,
                                      h5::untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
                           "create checkpoint dataset " + key),
                 H5Dclose);
  if (n > 0)
    h5::check(H5Dwrite(set.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "write " + key);
}

struct Arrays {
  sim::Checkpoint* out;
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
    std::vector<double> v(n);
    if (n)
      h5::check(H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                name);
    out->out->put(name, std::move(v));
  } else if (cls == H5T_INTEGER) {
    std::vector<int64_t> v(n);
    if (n)
      h5::check(H5Dread(set.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
    out->out->put(name, std::move(v));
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

void write_checkpoint(hid_t loc, const std::string& group, const sim::Checkpoint& c) {
  h5::Handle g = h5::create_group(loc, group);
  for (const auto& [key, v] : c.real_arrays()) write_array(g.id(), key, v, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE);
  // Integers stored in 32 bits where every value fits (the pdf entries: half the bytes); HDF5
  // converts them back to 64 bits, exactly, as they are read.
  for (const auto& [key, v] : c.int_arrays()) {
    const bool narrow = std::all_of(v.begin(), v.end(), [](int64_t x) { return x >= INT32_MIN && x <= INT32_MAX; });
    write_array(g.id(), key, v, narrow ? H5T_STD_I32LE : H5T_STD_I64LE, H5T_NATIVE_INT64);
  }
}

sim::Checkpoint read_checkpoint(hid_t loc, const std::string& group) {
  h5::Handle g = h5::open_group(loc, group);
  sim::Checkpoint c;
  Arrays out{&c, {}};
  const herr_t status = H5Literate(g.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, visit, &out);
  if (!out.error.empty()) throw h5::Error(out.error);
  h5::check(status, "read checkpoint " + group);
  return c;
}

}  // namespace io
