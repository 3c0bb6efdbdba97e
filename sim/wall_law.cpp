#include "sim/wall_law.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/roots.h"
#include "sim/stall.h"

namespace sim {

double WallLaw::resolution(double z) const {
  // A few ulps of the heights a gap is computed from.
  return 8.0 * std::numeric_limits<double>::epsilon() *
         (std::abs(z) + reach() + std::max(std::abs(contact_.lo), std::abs(contact_.hi)));
}

WallLaw::Envelope WallLaw::envelope(double z, double vz, double gz, double t, Side side) const {
  // The band is widened by the heights' resolution: a graze on its edge (a slow ball overtaken
  // at the wall's turning point) may round to just beyond it. The search's also by kBandSlack: a
  // ball left just beyond the wall by the clock's rounding (a contact 1e8 periods ahead, where a
  // tick moves a fast wall by 1e-9) is still met, at once, where the wall comes back at it.
  const double rounding = resolution(z);
  const double tight = reach() + rounding, wide = reach() + std::max(rounding, kBandSlack);
  // Work along the outward normal of the wall: positive d means into the cell.
  const bool lower = side == Side::Lower;
  const double plane = lower ? contact_.lo : contact_.hi;
  const double d = lower ? z - plane : plane - z;  // distance to the rest plane
  const double u = lower ? vz : -vz;               // speed away from the wall
  const double margin = 1e-9 * period();
  // When the line leaves the band of half-width r around the rest plane.
  auto leaves = [&](double r) {
    if (u > 0.0) return d > r ? kInf : t + (r - d) / u + margin;  // beyond the reach, moving away: never
    if (u < 0.0) return t + (d + r) / -u + margin;
    return d > r ? kInf : t + period() + margin;
  };
  if (gz == 0.0) return {leaves(wide), leaves(tight)};
  // A parabola: d(s) = d + u s + k s^2 / 2, k the acceleration away from the wall. It enters the
  // band (at once if it is in it), then leaves it through its far side (beyond the wall's reach:
  // it would have met the wall) or back through its near side, whichever comes first.
  const double k = lower ? gz : -gz;
  auto leaves_parabola = [&](double r) {
    const double in = d <= r ? 0.0 : first_contact(d - r, u, 0.5 * k, kInf);
    if (in == kInf) return kInf;  // beyond the band and never closing in
    const double d_in = d + (u + 0.5 * k * in) * in, u_in = u + k * in;
    const double far = first_contact(d_in + r, u_in, 0.5 * k, kInf);
    const double near = first_contact(r - d_in, -u_in, -0.5 * k, kInf);
    const double out = std::min(far, near);
    return out == kInf ? t + period() + margin : t + in + out + margin;
  };
  return {leaves_parabola(wide), leaves_parabola(tight)};
}

double WallLaw::search_on_return(double z, double vz, double gz, double t, double horizon, Side side) const {
  if (reach() == 0.0) return kInf;  // fixed walls: their one search covers the whole flight
  const Return back = band_return(z, vz, gz, t, side);
  if (!(back.t <= horizon)) return kInf;
  return search(back.z, back.vz, gz, back.t, horizon, side);
}

WallLaw::Return WallLaw::band_return(double z, double vz, double gz, double t, Side side) const {
  const bool lower = side == Side::Lower;
  const double k = lower ? gz : -gz;  // acceleration away from the wall
  const double d = lower ? z - contact_.lo : contact_.hi - z, u = lower ? vz : -vz;
  const double r = reach() + std::max(resolution(z), kBandSlack);  // the search's band
  if (!(k < 0.0) || d > r || u <= 0.0) return {};  // not pulled back, or not leaving it now
  // The first time its distance to the band's edge closes again: after the top of its flight.
  const double s = first_contact(d - r, u, 0.5 * k, kInf);
  if (s == kInf) return {};
  return {t + s, z + (vz + 0.5 * gz * s) * s, vz + gz * s};
}

void WallLaw::unresolvable(double t, double ahead) const {
  Stall s;
  s.kind = Stall::Kind::Resolution;
  s.time = t;
  s.span = ahead;
  throw StallError(s);
}

double WallLaw::band_entry(double z, double vz, double gz, double t, Side side) const {
  const bool lower = side == Side::Lower;
  // Along the outward normal of the wall, as above: d into the cell, u away from the wall.
  const double d = lower ? z - contact_.lo : contact_.hi - z;
  const double u = lower ? vz : -vz;
  const double beyond = d - reach();  // distance to the band's edge
  if (beyond <= 0.0) return t;
  if (gz != 0.0) {
    // A parabola: the first time its distance to the band's edge closes.
    const double s = first_contact(beyond, u, 0.5 * (lower ? gz : -gz), kInf);
    return s == kInf ? kInf : t + s;
  }
  if (!(u < 0.0)) return kInf;
  return t + beyond / -u;
}

}  // namespace sim
