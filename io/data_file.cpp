#include "io/data_file.h"

#include "vibrobox/version.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace io {
namespace {

// "1.2.3" -> {1, 2, 3}; missing parts are 0.
std::vector<int> parse_version(const std::string& s) {
  std::vector<int> v(3, 0);
  std::sscanf(s.c_str(), "%d.%d.%d", &v[0], &v[1], &v[2]);
  return v;
}

}  // namespace

h5::Handle open_data_file(const std::string& path) {

  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error(path + ": not an HDF5 file");
  try {
    h5::Handle f = h5::open_file(path);
    if (!h5::exists(f.id(), "h5md")) throw std::runtime_error("not an H5MD file (no /h5md)");
    h5::Handle meta = h5::open_group(f.id(), "h5md");
    std::vector<hsize_t> shape;
    if (H5Aexists(meta.id(), "version") <= 0) throw std::runtime_error("no H5MD version");
    h5::Handle creator = h5::open_group(meta.id(), "creator");
    const std::string name = h5::read_string_attribute(creator.id(), "name");
    if (name == "vibrobox") {
      const std::string version = h5::read_string_attribute(creator.id(), "version");
      if (parse_version(version) > parse_version(vibrobox::kVersion))
        throw std::runtime_error("written by vibrobox " + version + ", newer than this one (" + vibrobox::kVersion + ")");
    }
    return f;
  } catch (const h5::Error& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw std::runtime_error(path + ": " + what);
  }
}

}  // namespace io
