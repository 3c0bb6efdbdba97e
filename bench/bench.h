// `vibrobox bench X`: benchmark figures as `name: value unit` lines, each the median of runs.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// What the command line passes on: a case filter (kernel), the program itself (study spawns it).
struct Options {
  std::string only;  // the case of this name, else those whose name holds it (empty: all)
  std::string self;  // path of the vibrobox executable
};

// A benchmark by the name `vibrobox bench NAME` gives it: the one list of them.
struct Benchmark {
  const char* name;
  void (*run)(std::ostream& out, const Options& options);
  bool filters = false;  // whether it takes Options::only
};
const std::vector<Benchmark>& benchmarks();
// Throws std::invalid_argument for a name not in benchmarks().
const Benchmark& find(const std::string& name);

// Milliseconds per figure (fig4a alone, and the figure set of one case).
void plot(std::ostream& out, const Options& options);
// End-to-end frames per second of the movie scene (simulation, rendering, encoding).
void movie(std::ostream& out, const Options& options);

// Speed against accuracy: every knob that buys one with the other, measured.
void tradeoff(std::ostream& out, const Options& options);

// Rendering time per frame, readback included.
void render(std::ostream& out, const Options& options);

// Kernel throughput, single thread, in ball-ball collisions per second.
void kernel(std::ostream& out, const Options& options);

// Checkpoints: write and read times, size; the crash-safe file mode's cost per frame.
void checkpoint(std::ostream& out, const Options& options);

// The paper's 144-case study at 1000 collisions per ball through `vibrobox sweep`: wall time,
// peak memory, and how many cases converged.
void study(std::ostream& out, const Options& options);
// The shipped study as shipped: each case after its automatic warm-up and until steady, at most
// its cap (scenes/paper-study.toml): wall time, steady count, the others named with their need.
void study_steady(std::ostream& out, const Options& options);
// Writes the study's sweep file (at this many collisions per ball; 0: as shipped, until steady)
// and its base scene into dir;
// returns the sweep file's path.
std::filesystem::path write_study(const std::filesystem::path& dir, int collisions_per_ball);

}  // namespace bench
