// The kernel's watchdog: a run that can no longer make progress is stopped with a Stall, which
// says what happened and where, instead of spinning forever. Two ways to stall:
// - a Zeno cascade: events pile up in a vanishing span of simulated time (a ball bouncing ever
//   lower on a wall, a rough ball caught in a corner between a z wall and a side wall, or a
//   cluster collapsing inelastically), so the clock stops advancing;
// - no collisions: a run whose goal is a number of ball-ball collisions makes none for a long
//   stretch of events (a single ball, a gas whose balls no longer meet, a gas at rest).
// - a ride too fine to get through: a ball resting on an accelerating wall, kept hopping by the
//   resting-contact guard, makes about (change of the wall's speed) / (2 guard speed) hops in a
//   row, some thousands with the default guard; a guard far too small makes it millions or more;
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
inline constexpr uint32_t kRideHops = uint32_t{1} << 18;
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
  uint64_t events = 0;       // events in the stall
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
