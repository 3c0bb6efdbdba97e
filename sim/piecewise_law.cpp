#include "sim/piecewise_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/roots.h"

namespace sim {

PiecewiseLaw::PiecewiseLaw(WallContact contact, double period, double e_wall,
                           std::vector<Piece> pieces)
    : WallLaw(contact), period_(period), e_wall_(e_wall), reach_(0.0), pieces_(std::move(pieces)) {
  if (!(period_ > 0.0)) throw std::invalid_argument("drive period must be positive");
  for (const Piece& p : pieces_) {
    // The extreme of s on a piece lies at its ends or where the wall speed vanishes.
    const double len = (p.u1 - p.u0) * period_;
    reach_ = std::max({reach_, std::abs(p.s0), std::abs(p.s0 + p.w0 * len + 0.5 * p.a * len * len)});
    if (p.a != 0.0) {
      const double dt = -p.w0 / p.a;
      if (dt > 0.0 && dt < len) reach_ = std::max(reach_, std::abs(p.s0 + 0.5 * p.w0 * dt));
    }
  }
}

double PiecewiseLaw::phase(double t) const {
  const double x = t / period_;
  const double f = x - std::floor(x);
  return f < 1.0 ? f : 0.0;
}

int PiecewiseLaw::piece_at(double phase) const {
  int k = 0;
  while (k + 1 < static_cast<int>(pieces_.size()) && phase >= pieces_[k].u1) ++k;
  return k;
}

double PiecewiseLaw::offset(double t) const {
  const double f = phase(t);
  const Piece& p = pieces_[piece_at(f)];
  const double dt = (f - p.u0) * period_;
  return p.s0 + p.w0 * dt + 0.5 * p.a * dt * dt;
}

double PiecewiseLaw::speed(double t) const {
  const double f = phase(t);
  const Piece& p = pieces_[piece_at(f)];
  return p.w0 + p.a * (f - p.u0) * period_;
}

double PiecewiseLaw::next_hit(double z, double vz, double t, double horizon, Side side) const {
  // No root lies beyond the time the ball's line leaves the band the wall sweeps.
  const double envelope = envelope_horizon(z, vz, t, side);
  if (envelope == kInf) return kInf;
  horizon = std::min(horizon, envelope);
  const bool lower = side == Side::Lower;
  const int n = static_cast<int>(pieces_.size());
  const double f = phase(t);
  int k = piece_at(f);
  double t_piece = t - (f - pieces_[k].u0) * period_;  // start time of piece k
  double ta = t;
  while (ta <= horizon) {
    const Piece& p = pieces_[k];
    const double t_end = t_piece + (p.u1 - p.u0) * period_;
    const double tb = std::min(t_end, horizon);
    // Wall offset and speed, and the ball's height, at the start of the window.
    const double dt = ta - t_piece;
    const double s = p.s0 + p.w0 * dt + 0.5 * p.a * dt * dt;
    const double w = p.w0 + p.a * dt;
    const double zb = z + vz * (ta - t);
    // Gap g(u) = c + b u + a u^2 for u in [0, tb - ta].
    const double c = lower ? zb - (s + contact_.lo) : (s + contact_.hi) - zb;
    const double b = lower ? vz - w : w - vz;
    const double a = lower ? -0.5 * p.a : 0.5 * p.a;
    const double u = first_contact(c, b, a, tb - ta);
    if (u != kInf) return ta + u;
    if (tb >= horizon) break;
    k = (k + 1) % n;
    t_piece = t_end;
    ta = t_end;
  }
  return kInf;
}

void PiecewiseLaw::apply(Vec3& v, double t, Side, Rng&) const {
  // In the wall's frame the normal component reverses, scaled by e_wall.
  const double w = speed(t);
  v.z() = w - e_wall_ * (v.z() - w);
}

}  // namespace sim
