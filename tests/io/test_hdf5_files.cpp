// The HDF5 edge (io/hdf5.h): a crash-safe file is opened with a metadata cache that neither
// evicts nor resizes, so that nothing reaches the disk between two explicit flushes (a run killed
// between checkpoints leaves the file as the last checkpoint's flush wrote it); any other file
// keeps the library's default cache.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io/hdf5.h"

namespace {

H5AC_cache_config_t cache_of(hid_t file) {
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  EXPECT_GE(H5Fget_mdc_config(file, &config), 0);
  return config;
}

void expect_frozen(const H5AC_cache_config_t& c, const std::string& what) {
  EXPECT_FALSE(c.evictions_enabled) << what;
  EXPECT_EQ(c.incr_mode, H5C_incr__off) << what;
  EXPECT_EQ(c.flash_incr_mode, H5C_flash_incr__off) << what;
  EXPECT_EQ(c.decr_mode, H5C_decr__off) << what;
}

TEST(Hdf5Files, ACrashSafeFileHasAFrozenMetadataCacheAndAnyOtherTheDefault) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("vb-hdf5-cache-" + std::to_string(getpid()) + ".h5")).string();
  {
    h5::Handle f = h5::create_file(path, true);
    expect_frozen(cache_of(f.id()), "created crash safe");
  }
  {
    h5::Handle f = h5::open_file_rw(path, true);
    expect_frozen(cache_of(f.id()), "reopened crash safe");
  }
  for (bool rw : {false, true}) {
    h5::Handle f = rw ? h5::open_file_rw(path, false) : h5::open_file(path);
    const H5AC_cache_config_t c = cache_of(f.id());
    EXPECT_TRUE(c.evictions_enabled) << (rw ? "read-write" : "read-only");
    EXPECT_NE(c.incr_mode, H5C_incr__off);
  }
  {
    h5::Handle f = h5::create_file(path, false);
    EXPECT_TRUE(cache_of(f.id()).evictions_enabled) << "created";
  }
  std::filesystem::remove(path);
}

}  // namespace
