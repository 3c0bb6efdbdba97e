// Axis ticks as pure functions: "nice" linear ticks (1, 2, 5 times a power of ten) and decade
// ticks for log axes, each with minor ticks and labels. Degenerate ranges are widened.
#pragma once

#include <string>
#include <vector>

namespace render {

struct Ticks {
  double lo, hi;                 // the axis range after widening to include the data
  std::vector<double> major, minor;
  std::vector<std::string> labels;  // one per major tick; "10^{k}" markup on log axes
};

// About `target` major ticks over [lo, hi]; the range snaps outward to the nearest minor ticks
// (the axis ends where the data do, within a fifth or a quarter of a step).
Ticks linear_ticks(double lo, double hi, int target = 6);
// Decades over [lo, hi] (lo > 0), the ends at 1, 2 or 5 times a power of ten just outside the
// data (decades if that would label fewer than two); minor ticks at 2..9 times each decade when
// few decades.
Ticks log_ticks(double lo, double hi);

}  // namespace render
