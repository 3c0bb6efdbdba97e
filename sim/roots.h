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

// Time until two unit-diameter spheres whose relative position is dr + dv u + da u^2 / 2 touch
// while approaching, if before u_max, or kInf: one ball in free fall under gravity, the other at
// rest on a floor (da != 0). The squared gap f(u) = |dr + dv u + da u^2/2|^2 - 1 is a quartic with
// a positive leading term: the roots of f'' (a quadratic) split [0, inf) into pieces where f' is
// monotone, the root of f' on each (bisected) splits it into pieces where f is, and the first of
// those on which f falls from above 0 to 0 holds the contact, bisected to the last bit.
inline double pair_collision_time_accelerated(const Vec3& dr, const Vec3& dv, const Vec3& da,
                                              double u_max = kInf) {
  const Vec3 h = 0.5 * da;
  if (h.squaredNorm() == 0.0) return pair_collision_time(dr, dv);
  const double c0 = dr.squaredNorm() - 1.0, c1 = 2.0 * dr.dot(dv);
  if (c0 <= 0.0 && c1 < 0.0) return 0.0;  // overlapping and approaching: collide now
  // Too far to close the gap by u_max: most neighbours end here.
  if (std::sqrt(c0 + 1.0) - 1.0 > (dv.norm() + h.norm() * u_max) * u_max) return kInf;
  auto at = [&](double u) -> Vec3 { return dr + u * (dv + u * h); };
  auto f = [&](double u) { return at(u).squaredNorm() - 1.0; };
  auto df = [&](double u) { return 2.0 * at(u).dot(dv + 2.0 * u * h); };
  // The point in [a, b] where g changes sign (g(a), g(b) of opposite signs), to the last bit.
  auto bisect = [](auto g, double a, double b) {
    const bool rising = g(a) < 0.0;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      if (m <= a || m >= b) break;
      ((g(m) < 0.0) == rising ? a : b) = m;
    }
    return b;
  };
  // f''/2 = 6|h|^2 u^2 + 6 (dv.h) u + (|dv|^2 + 2 dr.h): its roots in (0, inf), where f' turns.
  double split[3] = {0.0, 0.0, 0.0};
  int n_split = 1;
  const double qa = 6.0 * h.squaredNorm(), qb = 6.0 * dv.dot(h), qc = dv.squaredNorm() + 2.0 * dr.dot(h);
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc > 0.0) {
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    double r1 = q / qa, r2 = q != 0.0 ? qc / q : r1;
    if (r1 > r2) std::swap(r1, r2);
    if (r1 > 0.0) split[n_split++] = r1;
    if (r2 > 0.0) split[n_split++] = r2;
  }
  // The zeros of f' (the turns of f), one at most per piece; past the last, f' > 0 for good.
  double turns[4] = {0.0, 0.0, 0.0, 0.0};
  int n_turns = 1;
  for (int k = 0; k < n_split; ++k) {
    const double a = split[k];
    double b = k + 1 < n_split ? split[k + 1] : std::max(1.0, 2.0 * a);
    if (k + 1 == n_split)
      for (int grow = 0; grow < 1000 && df(b) <= 0.0; ++grow) b *= 2.0;  // f' grows to +inf
    if (df(a) != 0.0 && (df(a) < 0.0) != (df(b) < 0.0)) turns[n_turns++] = bisect(df, a, b);
  }
  // Touching (an overlap at rounding level) and leaving, but pulled back before the gap opens:
  // the contact is where the gap starts closing, at its maximum (as first_contact's).
  if (c0 <= 0.0 && n_turns > 1 && f(turns[1]) <= 0.0) return turns[1] <= u_max ? turns[1] : kInf;
  // f rises for good after the last turn: the contact, if any, lies on a falling piece before it.
  for (int k = 0; k + 1 < n_turns; ++k) {
    const double a = turns[k], b = turns[k + 1];
    if (a > u_max) break;
    if (f(a) > 0.0 && f(b) <= 0.0) {
      const double u = bisect(f, a, b);
      return u <= u_max ? u : kInf;
    }
  }
  return kInf;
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
