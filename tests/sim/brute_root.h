// A reference for the wall searches' tests: the first time in [0, span) at which gap(u) falls
// to 0 or below, found by sampling every `step` and bisecting the first sign change (80 halvings);
// kInf if none. Slow and simple: nothing of the kernel's root finders.
#pragma once

#include "sim/types.h"

namespace test {

template <typename Gap>
double first_contact_by_sampling(Gap gap, double span, double step) {
  for (double u = 0.0; u < span; u += step) {
    if (gap(u + step) > 0.0) continue;
    double a = u, b = u + step;
    for (int it = 0; it < 80; ++it) (gap(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
    return b;
  }
  return sim::kInf;
}

}  // namespace test
