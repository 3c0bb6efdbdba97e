// A checkpoint in the data file: a group of one-dimensional datasets, one per key, doubles or
// 64-bit integers as the checkpoint holds them, read back bit for bit.
#pragma once

#include <hdf5.h>

#include <string>

#include "sim/checkpoint.h"

namespace io {

// Into a new group `group` under loc. Throws h5::Error.
void write_checkpoint(hid_t loc, const std::string& group, const sim::Checkpoint& c);
// From the group; throws h5::Error naming a missing, non-numeric or multi-dimensional dataset.
sim::Checkpoint read_checkpoint(hid_t loc, const std::string& group);

}  // namespace io
