// The images a scene asks for ([[image]]): each is captured from every cell's kernel at one
// moment (the first perigee or apogee after the warm-ups, or with after = "run" after the runs,
// or a given time), then rendered off screen and written as PNG. No GL context exists unless a scene has images.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/output_file.h"
#include "app/scene/scene.h"
#include "sim/checkpoint.h"
#include "sim/kernel.h"

namespace app {

class ImageJobs {
 public:
  // Schedules the captures on the kernels (one per cell), the phases counted from t0 (the end
  // of the warm-ups); checks the outputs.
  ImageJobs(const Scene& scene, const std::vector<sim::Kernel*>& kernels, double t0,
            const std::filesystem::path& dir, bool force);
  ~ImageJobs();
  // Runs on the kernels whose captures are still due, then renders and writes every image;
  // false when interrupted on the way (the captures so far are in the next checkpoint).
  bool finish(const std::vector<sim::Kernel*>& kernels, bool quiet, const std::atomic<bool>& interrupted);
  // The captures of one cell, into and out of its checkpoint.
  void save(sim::Checkpoint& c, size_t cell) const;
  void restore(const sim::Checkpoint& c, size_t cell);

 private:
  struct Capture {
    bool taken = false;
    double time = 0, phase = 0, offset = 0, direction = 0;
    std::vector<sim::Vec3> r, v;
    std::vector<sim::Vec3> w;                // rough gases: angular velocities
    std::vector<Eigen::Quaterniond> q;       // and orientations
  };
  struct Job {
    const ImageSpec* spec;
    std::string moment;  // "perigee", "apogee" or "t<time>"
    double time;
    std::vector<Capture> cells;
    std::unique_ptr<io::OutputFile> file;
    bool after_run = false;  // a phase after the runs: time is NaN until they have ended
  };
  static double phase_of(const sim::WallLaw& law, Moment m);
  void schedule(Job& job, const std::vector<sim::Kernel*>& kernels);

  const Scene& scene_;
  std::vector<std::unique_ptr<Job>> jobs_;
};

}  // namespace app
