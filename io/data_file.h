// Opening a data file someone hands us: it must exist, be HDF5, be H5MD 1.x, and not come from a
// newer vibrobox than this one. Every reading command goes through here, so that a broken or
// foreign file gives one clear message, never a crash.
#pragma once

#include <string>

#include "io/hdf5.h"

namespace io {

// Throws std::runtime_error("path: what is wrong").
h5::Handle open_data_file(const std::string& path);

}  // namespace io
