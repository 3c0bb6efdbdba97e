// Exact collision times as pure functions: ball-ball (a quadratic in time) and a ball against a
// wall whose gap to the ball is a quadratic on one piece of the drive law. All roots use the
// cancellation-free form; an approaching, slightly overlapping pair collides now (time 0).
#pragma once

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

// First u in [0, u_max] at which the gap g(u) = c + b u + a u^2 closes while decreasing, or kInf.
// g(0) <= 0 with g decreasing (or about to, a < 0) counts as contact now.
inline double first_contact(double c, double b, double a, double u_max) {
  if (c <= 0.0) {
    if (b < 0.0 || (b == 0.0 && a < 0.0)) return 0.0;
    if (a >= 0.0) return kInf;  // leaving, and the gap only grows
    // Leaving now, but a concave gap comes back: its larger root.
    const double disc = b * b - 4.0 * a * c;
    const double u = (b + std::sqrt(disc)) / (-2.0 * a);
    return u <= u_max ? u : kInf;
  }
  double u;
  if (a == 0.0) {
    if (b >= 0.0) return kInf;
    u = -c / b;  // linear gap
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return kInf;  // convex gap that never closes
    const double root = std::sqrt(disc);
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
