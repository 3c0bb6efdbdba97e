// The earliest root of a ball-wall gap that has no closed form (the sine wall, any wall under
// g-jitter), by safe steps. With |gap''| <= a between breaks, the parabola
// gap(u) + rate(u) s - a s^2 / 2 bounds the gap from below, so no root lies before its first zero:
// stepping there never skips one. At a break (a kink of the wall's motion, where its speed jumps)
// the bound is taken afresh: no step crosses one. A pure function of the gap, with its own tests.
#pragma once

#include <cmath>

#include "sim/types.h"

namespace sim {

struct SafeStepEnd {
  enum class Kind { Root, Beyond, Unresolvable, Diverged } kind;
  double u;  // the root's offset (Root), or where the steps stopped
};

// gap(u, &rate): the gap (positive: apart) and its rate at offset u from the search's start.
// next_break(u): the first offset after u where the rate may jump (kInf: none). Starts at u with
// gap g and rate `rate`; ends Beyond once past span, Root once the gap is below tol while closing
// (or not above 0), Unresolvable where a step no longer moves the clock and a tick of it is not
// small against `period`.
template <class Gap, class Break>
SafeStepEnd safe_steps(const Gap& gap, const Break& next_break, double u, double g, double rate, double span,
                       double a, double tol, double period) {
  using Kind = SafeStepEnd::Kind;
  for (int step = 0; step < 1000000; ++step) {
    if (g <= tol && rate < 0.0) return {Kind::Root, u};
    // First zero of the lower bound g + rate s - a s^2 / 2. Closing (rate < 0), in the form
    // 2g / (root + |rate|): (rate + root) / a cancels to nothing when rate^2 >> a g (a fast ball:
    // the step came out 0 or huge, and the ball went through the wall).
    const double root = std::sqrt(rate * rate + 2.0 * a * g);
    const double s = rate < 0.0 ? 2.0 * g / (root - rate) : (a > 0.0 ? (rate + root) / a : kInf);
    const double before = u;
    if (!(s > 0.0)) {
      // Touching, not closing (a graze): step over it by the smallest representable amount.
      u = std::nextafter(u, kInf) + 1e-15 * period;
    } else {
      u += s;
    }
    const double brk = next_break(before);  // the bound holds up to the next kink only
    if (u > brk) u = brk;
    if (u > span) return {Kind::Beyond, u};
    if (u == before) {
      // A step below one tick of the clock. So far ahead that a tick is no longer small against
      // the period: the contact time cannot be resolved. Else, closing, the contact is this tick.
      if (std::nextafter(u, kInf) - u > 0x1p-24 * period) return {Kind::Unresolvable, u};
      if (rate < 0.0) return {Kind::Root, u};
      u = std::nextafter(u, kInf);
    }
    g = gap(u, &rate);
    if (g <= 0.0) return {Kind::Root, u};  // the bound is tight here: the root
  }
  return {Kind::Diverged, u};
}

}  // namespace sim
