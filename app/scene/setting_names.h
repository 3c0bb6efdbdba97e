// The names scenes give their settings, each list said once: the reader accepts these names, the
// resolved scene writes them, and everything after parsing holds the enum.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/renderer.h"

namespace app {

enum class Sampling { Collisions, Time };        // run.sampling: snapshots every k collisions or every dt
enum class VelocityFrame { Lab, Cell };          // stats.frame: velocities in the lab or the cell's frame
enum class MovieFrames { Time, Stroboscopic };   // movie.frames: uniform in time, or one per period
enum class Moment { Perigee, Apogee };           // image.phases, thumbs --phase

template <class E>
class NameTable {
 public:
  NameTable(std::vector<std::pair<E, std::string>> entries) : entries_(std::move(entries)) {}
  const std::string& name(E value) const {
    for (const auto& [v, n] : entries_)
      if (v == value) return n;
    throw std::logic_error("a setting without a name");
  }
  // Throws std::invalid_argument for a name not in the table.
  E value(const std::string& name) const {
    for (const auto& [v, n] : entries_)
      if (n == name) return v;
    throw std::invalid_argument("unknown setting " + name);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [v, n] : entries_) out.push_back(n);
    return out;
  }

 private:
  std::vector<std::pair<E, std::string>> entries_;
};

const NameTable<Sampling>& sampling_names();            // "collisions", "time"
const NameTable<VelocityFrame>& frame_names();          // "lab", "cell"
const NameTable<MovieFrames>& movie_frames_names();     // "time", "stroboscopic"
const NameTable<Moment>& moment_names();                // "perigee", "apogee"
const NameTable<render::ColorBy>& color_names();        // "vz", "speed", "uniform"
const NameTable<render::CameraPreset>& camera_names();  // "front", "side", "oblique", "explicit"
const NameTable<render::Backend>& backend_names();      // "auto", "egl", "osmesa"

}  // namespace app
