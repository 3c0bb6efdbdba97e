// End-to-end movie throughput (simulation, rendering, encoding) of the movie scene: 1280x720 with
// N = 1200 (draft) and 1920x1080 with N = 4500 (paper), frames per second of wall time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/products/stored_render.h"
#include "app/run/pipeline.h"
#include "io/data_file.h"
#include "io/h5md_reader.h"
#include "bench/bench.h"

namespace bench {

// The paper movie (1080p, N = 4500, 5 s) drawn again from a stored run (`vibrobox render`): its
// snapshots taken at the movie's frame times, then read, drawn and encoded; no simulation.
void stored_movie(std::ostream& out, const std::filesystem::path& dir) {
  const std::string text =
      "name = \"stored\"\n[gas]\nN = 4500\n[run]\nquality = \"paper\"\nwarmup = 90000\nsampling = \"time\"\n"
      "snapshot_dt = 0.13333333333333333\ntime = 21.0\n[data]\nstats = false\ntrajectory = true\n"
      "[[movie]]\nduration = 5.0\nfps = 30\ntime_per_second = 4.0\ncamera = \"side\"\n";
  app::Scene scene = app::parse_scene(text, "stored.toml");
  scene.movies.clear();  // the run keeps the snapshots only
  const auto run_dir = dir / "stored";
  app::run_scene(scene, {run_dir, true, true});
  app::RenderRequest r;
  r.files = {(run_dir / "stored.h5").string()};
  r.snapshots = true;  // a frame per snapshot, every T / 30: the paper movie's pace
  r.overrides = {"movie.1.camera=\"side\""};  // the scene's quality gives 1080p, crf 18, "slow"
  r.out_dir = dir / "render";
  r.force = r.quiet = true;
  const h5::Handle file = io::open_data_file(r.files[0]);
  const double frames = static_cast<double>(io::H5mdReader(file.id()).size());
  std::vector<double> fps;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    app::render_stored(r);
    fps.push_back(frames / std::max(1e-9, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  }
  std::sort(fps.begin(), fps.end());
  char line[128];
  std::snprintf(line, sizeof line, "movie.1080p_N4500_stored: %.3g frames/s\n", fps[1]);
  out << line << std::flush;
}

void movie(std::ostream& out, const Options&) {
  struct Case {
    const char* name;
    const char* quality;
    int n;
  };
  const Case cases[] = {{"movie.720p_N1200", "draft", 1200}, {"movie.1080p_N4500", "paper", 4500}};
  const auto dir = std::filesystem::temp_directory_path() / "vibrobox_bench_movie";
  for (const Case& c : cases) {
    const std::string text = std::string("name = \"bench\"\n[gas]\nN = ") + std::to_string(c.n) +
                             "\n[run]\nquality = \"" + c.quality + "\"\ncollisions = 1\nwarmup = " +
                             std::to_string(20 * c.n) +
                             "\n[data]\ntrajectory = false\nstats = false\n[[movie]]\nduration = 5.0\ncamera = \"side\"\n";
    const app::Scene scene = app::parse_scene(text, "bench.toml");
    std::vector<double> fps;
    for (int r = 0; r < 3; ++r) {
      // The movie's share: the whole run, less the same run without the movie (the warm-up).
      app::Scene no_movie = scene;
      no_movie.movies.clear();
      auto t0 = std::chrono::steady_clock::now();
      app::run_scene(no_movie, {dir, true, true});
      const double base = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      t0 = std::chrono::steady_clock::now();
      app::run_scene(scene, {dir, true, true});
      const double with = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fps.push_back(scene.movies[0].frame_count() / std::max(1e-9, with - base));
    }
    std::sort(fps.begin(), fps.end());
    char line[128];
    std::snprintf(line, sizeof line, "%s: %.3g frames/s\n", c.name, fps[fps.size() / 2]);
    out << line << std::flush;
  }
  stored_movie(out, dir);
  std::filesystem::remove_all(dir);
}

}  // namespace bench
