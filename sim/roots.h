// Exact collision times as pure functions: ball-ball (a quadratic in time) and a ball against a
// wall whose gap to the ball is a quadratic on one piece of the drive law. All roots use the
// cancellation-free form; an approaching, slightly overlapping pair collides now (time 0).
#pragma once

#include <algorithm>
#include <cmath>

#include "sim/types.h"

namespace sim {

// Time until two unit-diameter spheres with relative position dr and relative velocity dv touch
// while approaching, or kInf.
inline double pair_collision_time(const Vec3& dr, const Vec3& dv) {
  const double b = dr.dot(dv);  // approach rate (negative when approaching)
  if (b >= 0.0) return kInf;
  const double c = dr.squaredNorm() - 1.0;  // squared gap
  if (c <= 0.0) return 0.0;                 // overlapping and approaching: collide now
  // b^2 - |dv|^2 c written as |dv|^2 - |dr x dv|^2: no cancellation for head-on pairs.
  const double a = dv.squaredNorm();
  const double disc = a - dr.cross(dv).squaredNorm();
  if (disc <= 0.0) return kInf;  // the pair misses
  return c / (-b + std::sqrt(disc));
}

// sqrt(b^2 - 4ac), or -1 where b^2 - 4ac < 0, kept exact to rounding where the products would
// under- or overflow (a = 1e-300 against c = 1e-15).
inline double discriminant_root(double c, double b, double a) {
  const double bb = b * b, ac4 = 4.0 * a * c;
  const double big = std::max(bb, std::abs(ac4));
  if (big > 1e-290 && big < 1e290) {
    // The larger product is normal, the smaller one's underflow far below its rounding.
    const double d = bb - ac4;
    return d < 0.0 ? -1.0 : std::sqrt(d);
  }
  // Out of range: the same without forming a product of two coefficients.
  const double q = 2.0 * std::sqrt(std::abs(a)) * std::sqrt(std::abs(c));  // q = sqrt|4ac|
  if ((a < 0.0) != (c < 0.0)) return std::hypot(b, q);  // -4ac > 0: b^2 + q^2, no cancellation
  const double d = std::abs(b) - q;                     // b^2 - 4ac = (|b| - q)(|b| + q)
  return d < 0.0 ? -1.0 : std::sqrt(d) * std::sqrt(std::abs(b) + q);
}

// First u in [0, u_max] at which the gap g(u) = c + b u + a u^2 closes while decreasing, or kInf.
// g(0) <= 0 with g decreasing (or about to, a < 0) counts as contact now. g(0) <= 0 with g rising
// first (b > 0) and concave (a < 0): contact where g is back at 0 while falling, or, where its
// maximum stays below 0 (an overlap at rounding level), at the maximum, where g starts falling.
inline double first_contact(double c, double b, double a, double u_max) {
  if (c <= 0.0) {
    if (b < 0.0 || (b == 0.0 && a < 0.0)) return 0.0;  // touching and closing: now
    if (a >= 0.0) return kInf;                         // leaving, and the gap only grows
    // Concave, leaving now: the larger root; a negative discriminant (the gap never opens)
    // counts as a double root, which puts the contact at the vertex -b / 2a.
    const double root = std::max(discriminant_root(c, b, a), 0.0);
    const double u = (b + root) / (-2.0 * a);  // b > 0: no cancellation
    return u <= u_max ? u : kInf;
  }
  double u;
  if (a == 0.0) {
    if (b >= 0.0) return kInf;
    u = -c / b;  // linear gap
  } else {
    const double root = discriminant_root(c, b, a);
    if (root < 0.0) return kInf;  // convex gap that never closes (a concave one always does)
    if (a > 0.0) {
      if (b >= 0.0) return kInf;  // both roots negative
      u = 2.0 * c / (-b + root);  // smaller root
    } else {
      // Concave: one positive root, the one where the gap closes.
      u = b < 0.0 ? 2.0 * c / (-b + root) : (b + root) / (-2.0 * a);
    }
  }
  return u <= u_max ? u : kInf;
}

}  // namespace sim
