// The kernel's watchdog: a run that can no longer make progress is stopped with a Stall, which
// says what happened and where, instead of spinning forever. Two ways to stall:
// - a Zeno cascade: events pile up in a vanishing span of simulated time (a ball bouncing ever
//   lower on a wall, a rough ball caught in a corner between a z wall and a side wall, or a
//   cluster collapsing inelastically), so the clock stops advancing;
// - no collisions: a run whose goal is a number of ball-ball collisions makes none for a long
//   stretch of events (a single ball, a gas whose balls no longer meet, a gas at rest).
// - a ride too fine to get through: a ball resting on an accelerating wall, kept hopping by the
//   resting-contact guard, makes about (change of the wall's speed) / (2 guard speed) hops in a
//   row, some thousands with the default guard, millions with a small one; a ride that goes on
//   well past what the wall's whole speed range allows cannot end, and is stopped;
// A wall law raises a fourth: a contact so far ahead (a ball too slow for the drive, 1e14 periods
// from the wall's reach) that the clock cannot resolve the wall's motion there.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace sim {

// Consecutive events each closer than the stall spacing to the one before: a Zeno cascade.
inline constexpr uint64_t kZenoEvents = uint64_t{1} << 20;
// Guard-set hops of one ball on one wall, nothing but that wall changing its velocity: a ride.
// Each hop leaves the wall at the guard speed and is met again at about that speed the other
// way, so the wall gains about twice the guard speed a hop: a ride is at most
// ride_hops(ΔW, guard) = ΔW / (2 guard) hops, ΔW the range of the wall's speed over a period
// (WallLaw::speed_range). The watchdog stops a ride at ride_cap(ΔW, guard) hops: kRideMargin
// times that (a hop rounded to the gap's vertex gains only one guard speed), at least
// kRideHopsMin, at most kRideHopsMax = 2^23: about ten seconds of hops, so that every run ends
// in a bounded time (a ball at 1e-9 V_e made 1.4e9 hops, 6 minutes, from perigee to the peak;
// a soak scene of a guard of 4.7e-8 V_e on a bi-parabola of 94 000 V_e, 2e12 hops a ride, ran
// past its 2 minutes). A guard so small that the clamp applies (below kRideMargin ΔW /
// (2 kRideHopsMax): 9.5e-7 V_e on the bi-parabola, 7.5e-7 V_e on the sine, with b = 1 and T = 4)
// makes rides that may be finite but are stopped there, the message naming the hops they need;
// one whose hops fall below the clock's resolution (1e-300 V_e) stops the clock: the Zeno
// watchdog's 2^20 events stop it first.
inline constexpr uint32_t kRideHopsMin = uint32_t{1} << 18;
inline constexpr uint32_t kRideHopsMax = uint32_t{1} << 23;
inline constexpr double kRideMargin = 4.0;
// ΔW / (2 guard): the hops a ride needs at most (infinite for a guard of 0 on a moving wall).
double ride_hops(double speed_range, double guard);
// The watchdog's cap on a ride: kRideMargin ride_hops rounded up, within [kRideHopsMin,
// kRideHopsMax].
uint32_t ride_cap(double speed_range, double guard);
// A flight longer than this (in periods) ends a ride: the default guard's hops last < 1e-3 period.
inline constexpr double kRideFlight = 1e-2;
// Events without a ball-ball collision, while a collision count is the goal.
inline constexpr uint64_t kNoCollisionEvents = uint64_t{1} << 24;

struct Stall {
  enum class Kind { Zeno, NoCollisions, Resolution, Ride };
  Kind kind = Kind::Zeno;
  int ball = -1;             // the ball of the event where the stall was seen
  int partner = -1;          // its partner ball at that event, or -1
  int wall = -1;             // the z wall (0 lower, 1 upper) at that event, or -1
  double time = 0.0;  // absolute simulated time (Resolution: the wall law's time of the contact)
  double span = 0.0;  // simulated time the stalled events spanned (Resolution: how far ahead)
  double period = 0.0;  // the drive's period (Ride)
  double hop = 0.0;     // the ball's last hop (Ride)
  double ride_hops = 0.0;  // the most hops a ride needs at this guard, ride_hops (Ride)
  uint64_t events = 0;       // events in the stall (Ride: the hops, the cap)
  uint64_t collisions = 0;   // of which ball-ball collisions
  uint64_t wall_hits = 0;    // of which z-wall events
  uint64_t side_hits = 0;    // of which side-wall events
  // A ball caught between a z wall and a side wall: each bounce off one sends it back into the
  // other (rough walls turn a bounce's tangential part into the other wall's normal one).
  bool cornered() const { return side_hits * 4 >= wall_hits && wall_hits * 4 >= side_hits && wall_hits > collisions; }
  uint64_t total_collisions = 0;  // ball-ball collisions of the whole run so far
};

// What happened, in the words of the physics (the scene keys that change it are the caller's).
std::string describe(const Stall& s);

class StallError : public std::runtime_error {
 public:
  explicit StallError(const Stall& s) : std::runtime_error(describe(s)), stall_(s) {}
  const Stall& stall() const { return stall_; }

 private:
  Stall stall_;
};

}  // namespace sim
