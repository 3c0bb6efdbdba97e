// End-to-end movie throughput (simulation, rendering, encoding) of the movie scene: 1280x720 with
// N = 1200 (draft) and 1920x1080 with N = 4500 (paper), frames per second of wall time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/run/pipeline.h"
#include "bench/bench.h"

namespace bench {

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
  std::filesystem::remove_all(dir);
}

}  // namespace bench
