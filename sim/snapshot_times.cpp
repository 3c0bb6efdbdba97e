#include "sim/snapshot_times.h"

#include <cmath>

namespace sim {

std::optional<Fraction> locked_fraction(double dt, double period, int64_t max_q, double drift) {
  const double x = dt / period;
  if (!(std::isfinite(x) && x > 0.0)) return std::nullopt;
  // Convergents p_k/q_k of x from its continued fraction; |q_k x - p_k| decreases with k, and
  // no q below q_(k+1) comes closer than q_k does: the first within the drift is the smallest q.
  int64_t p0 = 1, q0 = 0, p1 = static_cast<int64_t>(std::floor(x)), q1 = 1;
  double rest = x - std::floor(x);
  while (q1 <= max_q) {
    if (std::abs(static_cast<double>(q1) * x - static_cast<double>(p1)) < drift)
      return Fraction{p1, q1};
    if (rest <= 0.0) break;
    const double inverse = 1.0 / rest;
    const double a = std::floor(inverse);
    rest = inverse - a;
    if (a > static_cast<double>(max_q)) break;  // the next convergent is beyond max_q
    const int64_t ai = static_cast<int64_t>(a);
    const int64_t p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
  }
  return std::nullopt;
}

}  // namespace sim
