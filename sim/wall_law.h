// The interface every drive law implements: where the two z walls are, when a ball next meets
// one of them, and what the meeting does to the ball. One file per law under sim/.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sim/rng.h"
#include "sim/types.h"

namespace sim {

// How far beyond the band a wall sweeps a ball may be left by rounding and still be sought and met
// (the kernel's inside check allows the same, kInsideTol).
inline constexpr double kBandSlack = 1e-6;

// The part of the cell geometry a wall law needs: ball centres touch the lower wall at
// z = s(t) + lo and the upper wall at z = s(t) + hi.
struct WallContact {
  double lo = 0.5;
  double hi = 59.5;
};

class WallLaw {
 public:
  virtual ~WallLaw() = default;

  virtual std::string_view name() const = 0;

  // Wall offset s(t) and wall speed ds/dt at local time t (both walls share them: rigid cell).
  virtual double offset(double t) const = 0;
  virtual double speed(double t) const = 0;
  // Drive phase in [0, 1) at local time t; 0 is perigee.
  virtual double phase(double t) const = 0;
  // The largest |s(t)|: how far the walls reach beyond their rest positions.
  virtual double reach() const = 0;
  // The range of the wall speed over a period, max ds/dt − min ds/dt (0 for fixed walls): the most
  // the wall's speed changes while a ball rides it (the ride watchdog's cap, sim/stall.h).
  virtual double speed_range() const = 0;
  // Phase of apogee (s maximal); perigee is phase 0.
  virtual double apogee_phase() const { return 0.5; }
  // The drive's period (a nominal 1 for laws without one), used to keep times relative.
  virtual double period() const = 0;
  // The largest |d^2 s / dt^2| between breaks (0 for fixed walls): the bound safe steps take.
  virtual double acceleration_bound() const = 0;
  // The first local time after t at which the wall's acceleration may change or its speed jump
  // (a piece's end); kInf for a smooth law.
  virtual double next_break(double) const { return kInf; }

  // A law whose motion depends on absolute time and not only on the phase (g-jitter) is told the
  // absolute time of local time 0 whenever the kernel shifts its clock.
  virtual void set_epoch(double) {}
  // The kernel may work in a frame moved along z from the cell's (under g-jitter, the frame that
  // falls with the residual acceleration): a height z there is z + lab_shift(t) in the cell's
  // frame, a vertical speed v is v + lab_shift_rate(t). 0 for every law of the drive itself.
  virtual double lab_shift(double) const { return 0.0; }
  virtual double lab_shift_rate(double) const { return 0.0; }
  // How far ahead of now the kernel lets one search for a contact go before it looks again (a
  // recheck event): kInf for laws whose search ends by itself (each law of the drive: the band the
  // wall sweeps is swept each period); one period under jitter, which sweeps it at no fixed pace.
  virtual double search_span() const { return kInf; }
  // The drive's own law, in the cell's frame: this one, unless it wraps one (g-jitter).
  virtual const WallLaw& drive() const { return *this; }

  // Earliest time in [t, horizon] at which a ball at height z with vertical speed vz (at time t)
  // and vertical acceleration gz (gravity: its flight a parabola) meets the given wall while
  // approaching it, or kInf. The law's search, and under gravity the search again where a flight
  // that left the band the wall sweeps, away from it, falls back into it.
  double hit_time(double z, double vz, double gz, double t, double horizon, Side side) const {
    const double first = search(z, vz, gz, t, horizon, side);
    return first != kInf || gz == 0.0 ? first : search_on_return(z, vz, gz, t, horizon, side);
  }
  // The same for a free flight on a straight line (no gravity).
  double next_hit(double z, double vz, double t, double horizon, Side side) const {
    return hit_time(z, vz, 0.0, t, horizon, side);
  }

  // The velocity of a ball after it meets the wall at time t.
  virtual void apply(Vec3& v, double t, Side side, Rng& rng) const = 0;

  // Invariant: a ball at height z at time t lies inside the cell, within tol.
  bool contains(double z, double t, double tol) const {
    const double s = offset(t);
    return z >= s + contact_.lo - tol && z <= s + contact_.hi + tol;
  }

  const WallContact& contact() const { return contact_; }

 protected:
  // The law's own search for the contact: over the flight's first visit to the band the wall
  // sweeps (envelope), from its entry (band_entry).
  virtual double search(double z, double vz, double gz, double t, double horizon, Side side) const = 0;
  explicit WallLaw(WallContact contact) : contact_(contact) {}

  // The resolution of the heights near the walls for a ball at z: a gap below it is rounding.
  double resolution(double z) const;
  // Latest time after t by which a ball in free flight (a line, or a parabola under gravity gz)
  // must have met the given wall if it meets it at all: when its flight leaves the band the wall's
  // contact plane sweeps (to the heights' resolution), reach_end. kInf if it never meets it;
  // t + one period if it stays in the band. search: the same for the band widened by kBandSlack,
  // the search's horizon. (A parabola that leaves the band away from the wall may come back: it
  // is searched again when it does, at the crossing into the wall's layer of cells.)
  struct Envelope {
    double search, reach_end;
  };
  Envelope envelope(double z, double vz, double gz, double t, Side side) const;
  // Earliest time at or after t at which the ball's flight enters that band (t if it is inside):
  // no contact comes before. kInf if it is beyond the band and never closes in. A search for the
  // root starts there, not period by period across the distance a slow ball has to come.
  double band_entry(double z, double vz, double gz, double t, Side side) const;
  // Under gravity towards the wall, a ball in the band leaving it away from the wall comes back:
  // when it enters the band again, and its height and speed then. t = kInf if it does not.
  struct Return {
    double t = kInf, z = 0.0, vz = 0.0;
  };
  Return band_return(double z, double vz, double gz, double t, Side side) const;
  // The search again from where the flight falls back into the band (kInf if it does not).
  double search_on_return(double z, double vz, double gz, double t, double horizon, Side side) const;
  // A contact sought at local time t, `ahead` after the call's time, where the clock no longer
  // moves by a step of the search: stops the run (sim::StallError, Stall::Kind::Resolution).
  [[noreturn]] void unresolvable(double t, double ahead) const;

  WallContact contact_;
};

}  // namespace sim
