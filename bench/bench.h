// `vibrobox bench X`: benchmark figures as `name: value unit` lines, each the median of runs.
#pragma once

#include <ostream>
#include <string>

namespace bench {

// Returns the exit code; unknown names are refused by the command line before this.
int run(const std::string& what, std::ostream& out);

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
