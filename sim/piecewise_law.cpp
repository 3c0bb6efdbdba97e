#include "sim/piecewise_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/roots.h"

namespace sim {

PiecewiseLaw::PiecewiseLaw(WallContact contact, double period, double e_wall,
                           std::vector<Piece> pieces)
    : WallLaw(contact),
      period_(period),
      e_wall_(e_wall),
      reach_(0.0),
      acceleration_bound_(0.0),
      speed_range_(0.0),
      pieces_(std::move(pieces)) {
  if (!(period_ > 0.0)) throw std::invalid_argument("drive period must be positive");
  double w_min = kInf, w_max = -kInf;
  for (const Piece& p : pieces_) {
    // The extreme of s on a piece lies at its ends or where the wall speed vanishes.
    const double len = (p.u1 - p.u0) * period_;
    acceleration_bound_ = std::max(acceleration_bound_, std::abs(p.a));
    w_min = std::min({w_min, p.w0, p.w0 + p.a * len});
    w_max = std::max({w_max, p.w0, p.w0 + p.a * len});
    reach_ =
        std::max({reach_, std::abs(p.s0), std::abs(p.s0 + p.w0 * len + 0.5 * p.a * len * len)});
    if (p.a != 0.0) {
      const double dt = -p.w0 / p.a;
      if (dt > 0.0 && dt < len) reach_ = std::max(reach_, std::abs(p.s0 + 0.5 * p.w0 * dt));
    }
  }
  if (!pieces_.empty()) speed_range_ = w_max - w_min;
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

double PiecewiseLaw::next_break(double t) const {
  // The end of the piece t lies in; where it rounds to t itself, the kink lies within a tick of
  // the clock after t: the next tick.
  const double f = phase(t);
  const double end = t + (pieces_[piece_at(f)].u1 - f) * period_;
  return end > t ? end : std::nextafter(t, kInf);
}

double PiecewiseLaw::into_piece(double t_hit, int k, double t_piece, double len) const {
  // Step towards the middle of piece k by ulps until the phase says k: apply() then takes the
  // speed of the piece that closed the gap, not that of its neighbour across a kink.
  const double toward = t_hit - t_piece > 0.5 * len ? -kInf : kInf;
  for (int step = 0; step < 64 && piece_at(phase(t_hit)) != k; ++step)
    t_hit = std::nextafter(t_hit, toward);
  return t_hit;
}

double PiecewiseLaw::search(double z, double vz, double gz, double t, double horizon, Side side) const {
  // No root lies beyond the time the ball's line leaves the band the wall sweeps.
  const Envelope band = envelope(z, vz, gz, t, side);
  if (band.search == kInf) return kInf;
  // Past reach_end the ball's line is out of the wall's reach (the slack beyond is for rounding).
  const double reach_end = std::min(horizon, band.reach_end);
  horizon = std::min(horizon, band.search);
  const bool lower = side == Side::Lower;
  const int n = static_cast<int>(pieces_.size());
  // No root before the ball's line enters the band the wall sweeps: the pieces are walked from a
  // period before at most (a contact at the band's edge may be a kink's, found with the piece
  // before it), not period by period across the distance a slow ball has to come.
  const double entry = band_entry(z, vz, gz, t, side);
  if (entry > horizon) return kInf;
  // The wall sweeps the whole band once a period: a ball in it is touched within a period, or
  // gets out of the band first (then the envelope's horizon comes sooner). None found by then
  // with the horizon later: the clock could not resolve the wall's motion there.
  const double last = entry + period_ * (1.0 + 1e-6);
  const bool must = reach_end > last;
  horizon = std::min(horizon, last);
  double ta = std::max(t, entry - period_);
  const double f = phase(ta);
  int k = piece_at(f);
  double t_piece = ta - (f - pieces_[k].u0) * period_;  // start time of piece k
  // The previous window's gap rate at its end, and that window's piece.
  double end_rate = 0.0;
  int k_prev = k;
  double t_prev = t_piece, len_prev = 0.0;
  for (int walked = 0; walked <= 2 * n + 2 && ta <= horizon; ++walked) {
    const Piece& p = pieces_[k];
    const double len = (p.u1 - p.u0) * period_;
    const double t_end = t_piece + len;
    const double tb = std::min(t_end, horizon);
    // Wall offset and speed, and the ball's height and speed, at the start of the window.
    const double dt = ta - t_piece;
    const double s = p.s0 + p.w0 * dt + 0.5 * p.a * dt * dt;
    const double w = p.w0 + p.a * dt;
    const double fly = ta - t;
    const double zb = gz == 0.0 ? z + vz * fly : z + (vz + 0.5 * gz * fly) * fly;
    const double vb = gz == 0.0 ? vz : vz + gz * fly;
    // Gap g(u) = c + b u + a u^2 for u in [0, tb - ta]: a is half the ball's acceleration less
    // the wall's, along the wall's normal.
    const double c = lower ? zb - (s + contact_.lo) : (s + contact_.hi) - zb;
    const double b = lower ? vb - w : w - vb;
    const double a = gz == 0.0 ? (lower ? -0.5 * p.a : 0.5 * p.a) : (lower ? 0.5 * (gz - p.a) : 0.5 * (p.a - gz));
    // Closing into a boundary where this piece opens (a saw-tooth's kink) with the gap there
    // within the heights' resolution: the contact is at the boundary, with the piece that closed
    // it. (Its root may round to just past the boundary, and this piece, opening, has none.)
    const double resolution =
        8.0 * std::numeric_limits<double>::epsilon() *
        (std::abs(zb) + std::abs(s) + std::abs(lower ? contact_.lo : contact_.hi));
    if (end_rate < 0.0 && b >= 0.0 && c <= resolution)
      return std::max(t, into_piece(ta, k_prev, t_prev, len_prev));
    const double u = first_contact(c, b, a, tb - ta);
    if (u != kInf) return std::max(t, into_piece(ta + u, k, t_piece, len));
    if (tb >= horizon) break;
    // The gap's rate at the end of the window, on this piece's law.
    end_rate = b + 2.0 * a * (tb - ta);
    k_prev = k;
    t_prev = t_piece;
    len_prev = len;
    k = (k + 1) % n;
    t_piece = t_end;
    ta = t_end;
  }
  if (must) unresolvable(ta, ta - t);
  return kInf;
}

void PiecewiseLaw::apply(Vec3& v, double t, Side, Rng&) const {
  // In the wall's frame the normal component reverses, scaled by e_wall.
  const double w = speed(t);
  v.z() = w - e_wall_ * (v.z() - w);
}

}  // namespace sim
