// `vibrobox bench X`: benchmark figures as `name: value unit` lines, each the median of runs.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace bench {

// A benchmark by the name `vibrobox bench NAME` gives it: the one list of them.
struct Benchmark {
  const char* name;
  void (*run)(std::ostream& out);
};
const std::vector<Benchmark>& benchmarks();
// Throws std::invalid_argument for a name not in benchmarks().
const Benchmark& find(const std::string& name);

// Milliseconds per figure (fig4a alone, and the figure set of one case).
void plot(std::ostream& out);
// End-to-end frames per second of the movie scene (simulation, rendering, encoding).
void movie(std::ostream& out);

// Speed against accuracy: every knob that buys one with the other, measured.
void tradeoff(std::ostream& out);

// Rendering time per frame, readback included.
void render(std::ostream& out);

// Kernel throughput, single thread, in ball-ball collisions per second.
void kernel(std::ostream& out);

// Checkpoints: write and read times, size; the crash-safe file mode's cost per frame.
void checkpoint(std::ostream& out);

}  // namespace bench
