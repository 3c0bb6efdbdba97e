#include "app/products/stored_run.h"

#include <cmath>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "app/scene/param_reader.h"
#include "io/data_file.h"

namespace app {
namespace {

// A stored run is drawn as it was simulated: only what draws it can change.
void check_overrides(const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides)
    if (o.rfind("image.", 0) && o.rfind("movie.", 0) && o.rfind("render.", 0))
      throw SceneError("--set " + o + ": a stored run is drawn as it was simulated; --set takes the image., movie. "
                       "and render. keys here");
}

// Which of its scene's cells a file holds: the only one, or k of a "<name>-cell<k>" stem.
size_t cell_of(const std::string& path, const Scene& s) {
  if (s.cells.size() == 1) return 0;
  const std::string stem = std::filesystem::path(path).stem().string();
  std::smatch m;
  if (std::regex_search(stem, m, std::regex("-cell([0-9]+)$"))) {
    const size_t k = std::stoul(m[1].str());
    if (k >= 1 && k <= s.cells.size()) return k - 1;
  }
  throw std::runtime_error(path + ": its scene has " + std::to_string(s.cells.size()) +
                           " cells, and the file's name does not say which it holds (<name>-cell<k>.h5)");
}

}  // namespace

StoredRun::StoredRun(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
                     const std::string& add)
    : files_(files) {
  check_overrides(overrides);
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& path = files[i];
    handles_.push_back(io::open_data_file(path));
    const hid_t f = handles_.back().id();
    if (!h5::exists(f, "particles/all/position"))
      throw std::runtime_error(path + ": no trajectory in this file (its scene had data.trajectory = false): nothing "
                               "to draw; run the scene again with data.trajectory = true");
    const std::string text = h5::read_string_attribute(h5::open_group(f, "parameters").id(), "scene");
    const Scene own = parse_scene(text, path);
    if (i == 0) {
      // The first file's scene gives the pictures; a default entry where it has none of the kind.
      added_ = add == "movie" ? own.movies.empty() : add == "image" && own.images.empty();
      scene_ = parse_scene(text + (added_ ? "\n[[" + add + "]]\n" : ""), path, overrides);
      scene_.cells.clear();
    }
    const CellScene& cell = own.cells[cell_of(path, own)];
    readers_.push_back(std::make_unique<io::H5mdReader>(f));
    if (readers_.back()->balls() != static_cast<size_t>(cell.gas.n))
      throw std::runtime_error(path + ": holds " + std::to_string(readers_.back()->balls()) + " balls, its scene " +
                               std::to_string(cell.gas.n));
    if (readers_.back()->size() == 0) throw std::runtime_error(path + ": no snapshot stored");
    scene_.cells.push_back(cell);
    laws_.push_back(sim::make_wall_law(cell.drive, cell.gas.box.z()));
    law_views_.push_back(laws_.back().get());
  }
  scene_.multi_cell = scene_.cells.size() > 1;
}

StoredRun::~StoredRun() = default;

std::vector<CellState> StoredRun::states(const std::vector<size_t>& index) {
  std::vector<CellState> out;
  for (size_t c = 0; c < readers_.size(); ++c) {
    const sim::Frame& f = readers_[c]->read(index.at(c));
    const std::string at = files_[c] + ": snapshot " + std::to_string(index[c] + 1);
    for (const sim::Vec3& r : f.positions)
      if (!r.allFinite()) throw std::runtime_error(at + ": positions hold NaN or infinite values");
    for (const Eigen::Quaterniond& q : f.orientations)
      if (!(std::abs(q.norm() - 1.0) < 1e-6)) throw std::runtime_error(at + ": an orientation is not a unit quaternion");
    out.push_back(state_of(f, *laws_[c]));
  }
  return out;
}

}  // namespace app
